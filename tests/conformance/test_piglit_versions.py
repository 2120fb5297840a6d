"""piglit's GLSL 1.20 and GLSL ES 1.00 compiler and linker tests.

The 1.10 suites live in ``test_piglit_compiler.py`` and
``test_piglit_linker.py``; these are the same judgements on the next two
languages glslx claims:

* compiler tests (``expect_result``) of ``glsl-1.20``, its generated tests,
  and ``glsl-es-1.00``: some error exactly when piglit expects failure
  (``expected_failures/compiler_versions.txt``);
* ``tests/spec/glsl-1.20/linker`` and ``glsl-es-1.00/linker``: a link error
  exactly when the ``[test]`` section says ``link error``
  (``expected_failures/linker_versions.txt``).  As shader_runner does, a
  shader without ``#version`` gets the version of the ``[require]`` line
  (``#version 120``; ``#version 100`` for ``GLSL ES >= 1.00``).
"""

from __future__ import annotations

import re

import pytest

from glslx.frontend import run_front_end
from glslx.piglit import compiler_tests, piglit_root, shader_tests
from glslx.program import Program
from glslx.source import SourceFile

from .expected import judge, require_piglit
from .test_piglit_compiler import error_diagnostics
from .test_piglit_linker import PASSTHROUGH_VERTEX, _show, all_errors, expects_link_error

pytestmark = pytest.mark.piglit

COMPILER_TREES = ("tests/spec/glsl-1.20/compiler", "generated_tests/spec/glsl-1.20",
                  "tests/spec/glsl-es-1.00/compiler")
LINKER_TREES = ("tests/spec/glsl-1.20/linker", "tests/spec/glsl-es-1.00/linker")


def _collect():
    root = piglit_root()
    if root is None:
        return None, [], []
    return root, compiler_tests(root, *COMPILER_TREES), shader_tests(root, *LINKER_TREES)


ROOT, COMPILER_TESTS, LINKER_TESTS = _collect()


def _id(test) -> str:
    return str(test.path.relative_to(ROOT))


def required_version(test) -> str | None:
    """The ``#version`` line shader_runner puts on a shader without one."""
    for raw in test.sections.get("require", []):
        words = raw.split("#", 1)[0].split()
        if words[:1] == ["GLSL"]:
            number = words[-1].replace(".", "")
            if "ES" in words:
                return "#version 100" if number == "100" else f"#version {number} es"
            return None if number == "110" else f"#version {number}"
    return None


def versioned(text: str, version: str | None) -> str:
    if version is None or re.search(r"^\s*#\s*version", text, re.M):
        return text
    return f"{version}\n#line 1\n{text}"


def program_of(test, test_id: str) -> Program:
    version = required_version(test)
    shaders = []
    if test.passthrough_vertex:
        passthrough = PASSTHROUGH_VERTEX if version != "#version 100" else \
            "attribute vec4 piglit_vertex;\nvoid main() { gl_Position = piglit_vertex; }\n"
        shaders.append(run_front_end(SourceFile(f"{test_id}[vertex shader passthrough]",
                                                versioned(passthrough, version)), "vertex"))
    counts: dict[str, int] = {}
    for section in test.shaders:
        counts[section.stage] = counts.get(section.stage, 0) + 1
        number = "" if counts[section.stage] == 1 else f" {counts[section.stage]}"
        source = SourceFile(f"{test_id}[{section.stage} shader{number}]", versioned(section.text, version))
        shaders.append(run_front_end(source, section.stage))
    return Program(shaders, name=test_id)


def test_the_piglit_version_suites_are_found():
    require_piglit()
    assert len(COMPILER_TESTS) >= 1000, f"only {len(COMPILER_TESTS)} compiler tests under {COMPILER_TREES}"
    assert len(LINKER_TESTS) >= 20, f"only {len(LINKER_TESTS)} linker tests under {LINKER_TREES}"


@pytest.mark.parametrize("test", COMPILER_TESTS, ids=[_id(t) for t in COMPILER_TESTS])
def test_piglit_compiler_120_es100(test):
    require_piglit()
    test_id = _id(test)
    errors = error_diagnostics(test.text, test_id, test.stage)
    if test.expect_pass:
        ok, detail = not errors, f"{test_id}: piglit expects success, glslx reported: " + \
            "; ".join(f"{d.code} {d.message}" for d in errors[:3])
    else:
        ok, detail = bool(errors), f"{test_id}: piglit expects a compile error, glslx reported none"
    judge("compiler_versions", test_id, ok, detail)


@pytest.mark.parametrize("test", LINKER_TESTS, ids=[_id(t) for t in LINKER_TESTS])
def test_piglit_linker_120_es100(test):
    require_piglit()
    test_id = _id(test)
    errors = all_errors(program_of(test, test_id))
    if expects_link_error(test):
        ok, detail = bool(errors), f"{test_id}: piglit expects a link error, glslx reported none"
    else:
        ok, detail = not errors, f"{test_id}: piglit expects a clean link, glslx reported: {_show(errors)}"
    judge("linker_versions", test_id, ok, detail)
