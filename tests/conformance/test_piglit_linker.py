"""piglit's GLSL 1.10 linker tests, run through glslx's linker.

* ``tests/spec/glsl-1.10/linker/*.shader_test``: the shaders of a test are
  one program (several sections of one stage link together; ``[vertex
  shader passthrough]`` is shader_runner's generated vertex shader).  A
  ``[test]`` section saying ``link error`` must give an error; ``link
  success``, or draws and probes, must give none.
* compiler tests with ``check_link: true``: the one shader is a program of
  its own stage, and ``expect_result`` covers compiling and linking.
* every execution ``.shader_test`` of GLSL 1.10 links on Mesa, so glslx
  must report no link error on it (``expected_failures/link_false_errors.txt``).
"""

from __future__ import annotations

import pytest

from glslx.frontend import run_front_end
from glslx.link import link
from glslx.piglit import compiler_tests, piglit_root, shader_tests
from glslx.program import Program
from glslx.source import SourceFile

from .expected import judge, require_piglit

pytestmark = pytest.mark.piglit

LINKER_TREE = "tests/spec/glsl-1.10/linker"
COMPILER_TREES = ("tests/spec/glsl-1.10", "generated_tests/spec/glsl-1.10")
EXECUTION_TREES = ("tests/spec/glsl-1.10/execution", "generated_tests/spec/glsl-1.10/execution")

#: shader_runner's generated vertex shader for ``[vertex shader passthrough]``
#: (below GLSL 1.30 it declares an ``attribute``).
PASSTHROUGH_VERTEX = "attribute vec4 piglit_vertex;\nvoid main() { gl_Position = piglit_vertex; }\n"


def program_of(test, test_id: str) -> Program:
    """The program of a ``.shader_test``: one front end per shader section."""
    shaders = []
    counts: dict[str, int] = {}
    if test.passthrough_vertex:
        source = SourceFile(f"{test_id}[vertex shader passthrough]", PASSTHROUGH_VERTEX)
        shaders.append(run_front_end(source, "vertex"))
    for section in test.shaders:
        counts[section.stage] = counts.get(section.stage, 0) + 1
        number = "" if counts[section.stage] == 1 else f" {counts[section.stage]}"
        source = SourceFile(f"{test_id}[{section.stage} shader{number}]", section.text)
        shaders.append(run_front_end(source, section.stage))
    return Program(shaders, name=test_id)


def all_errors(program: Program) -> list:
    """Compile errors of every shader, then (if none) link errors."""
    errors = [d for s in program.shaders for d in s.diagnostics if d.is_error]
    return errors or [d for d in link(program) if d.is_error]


def expects_link_error(test) -> bool:
    lines = [line.strip().lower() for line in test.sections.get("test", [])]
    return "link error" in lines


def _show(errors) -> str:
    return "; ".join(f"{d.code} {d.message} ({d.source.path if d.source else '?'})" for d in errors[:3])


def _collect():
    root = piglit_root()
    if root is None:
        return None, [], [], []
    linker = shader_tests(root, LINKER_TREE)
    compiler = [t for t in compiler_tests(root, *COMPILER_TREES) if t.check_link]
    execution = shader_tests(root, *EXECUTION_TREES)
    return root, linker, compiler, execution


ROOT, LINKER_TESTS, LINK_COMPILER_TESTS, EXECUTION_TESTS = _collect()


def _id(test) -> str:
    return str(test.path.relative_to(ROOT))


def test_the_piglit_linker_tests_are_found():
    require_piglit()
    assert len(LINKER_TESTS) >= 40, f"only {len(LINKER_TESTS)} linker tests under {LINKER_TREE}"
    assert len(LINK_COMPILER_TESTS) >= 3, f"only {len(LINK_COMPILER_TESTS)} compiler tests with check_link"
    assert len(EXECUTION_TESTS) >= 500, f"only {len(EXECUTION_TESTS)} execution tests"


@pytest.mark.parametrize("test", LINKER_TESTS, ids=[_id(t) for t in LINKER_TESTS])
def test_piglit_linker(test):
    require_piglit()
    test_id = _id(test)
    errors = all_errors(program_of(test, test_id))
    if expects_link_error(test):
        ok, detail = bool(errors), f"{test_id}: piglit expects a link error, glslx reported none"
    else:
        ok, detail = not errors, f"{test_id}: piglit expects a clean link, glslx reported: {_show(errors)}"
    judge("linker", test_id, ok, detail)


@pytest.mark.parametrize("test", LINK_COMPILER_TESTS, ids=[_id(t) for t in LINK_COMPILER_TESTS])
def test_piglit_compiler_test_with_link(test):
    require_piglit()
    test_id = _id(test)
    shader = run_front_end(SourceFile(test_id, test.text), test.stage)
    errors = all_errors(Program([shader], name=test_id))
    if test.expect_pass:
        ok, detail = not errors, f"{test_id}: piglit expects compile + link success, glslx reported: {_show(errors)}"
    else:
        ok, detail = bool(errors), f"{test_id}: piglit expects a compile or link error, glslx reported none"
    judge("linker", test_id, ok, detail)


@pytest.mark.parametrize("test", EXECUTION_TESTS, ids=[_id(t) for t in EXECUTION_TESTS])
def test_piglit_execution_test_links_without_error(test):
    require_piglit()
    test_id = _id(test)
    program = program_of(test, test_id)
    if any(s.has_errors for s in program.shaders):
        pytest.xfail("a shader does not compile in glslx (listed in expected_failures/no_false_errors.txt)")
    errors = [d for d in link(program) if d.is_error]
    judge("link_false_errors", test_id, not errors, f"{test_id}: Mesa links it, glslx reported: {_show(errors)}")
