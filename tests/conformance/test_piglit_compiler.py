"""piglit's GLSL 1.10 compiler tests: glslx must accept exactly the shaders
piglit expects to compile and reject the ones it expects to fail.

A test passes when "some error diagnostic from preprocess + parse + analyze"
equals "``expect_result: fail``".  Tests with ``check_link: true`` also need
the linker; until it exists the compile-only outcome is judged and the
link-only disagreements are listed in ``expected_failures/compiler.txt``.
"""

from __future__ import annotations

import pytest

from glslx.frontend import run_front_end
from glslx.piglit import compiler_tests, piglit_root
from glslx.semantic import analyze
from glslx.source import SourceFile

from .expected import judge, require_piglit

TREES = ("tests/spec/glsl-1.10/compiler", "generated_tests/spec/glsl-1.10")

pytestmark = pytest.mark.piglit

def parse_only(text: str, path: str = "<test>", stage: str = "fragment"):
    """Preprocess and parse without the semantic pass (the tests run it themselves)."""
    return run_front_end(SourceFile(path, text), stage, semantic=False)



def _collect():
    root = piglit_root()
    if root is None:
        return root, []
    return root, compiler_tests(root, *TREES)


ROOT, TESTS = _collect()


def error_diagnostics(text: str, path: str, stage: str) -> list:
    front = parse_only(text, path=path, stage=stage)
    errors = [d for d in front.diagnostics if d.is_error]
    if front.unit is not None and front.version is not None:
        analysis = analyze(front.unit, stage, front.version, front.source,
                           extensions=front.preprocessed.extensions)
        errors += [d for d in analysis.diagnostics if d.is_error]
    return errors


def test_at_least_300_compiler_tests_are_found():
    require_piglit()
    assert len(TESTS) >= 300, f"only {len(TESTS)} piglit compiler tests found under {TREES}"


@pytest.mark.parametrize("test", TESTS, ids=[str(t.path.relative_to(ROOT)) for t in TESTS])
def test_piglit_compiler(test):
    require_piglit()
    test_id = str(test.path.relative_to(ROOT))
    errors = error_diagnostics(test.text, test_id, test.stage)
    expect_fail = not test.expect_pass
    ok = bool(errors) == expect_fail
    if expect_fail:
        detail = f"{test_id}: piglit expects a compile error, glslx reported none"
    else:
        shown = "; ".join(f"{d.code} {d.message}" for d in errors[:3])
        detail = f"{test_id}: piglit expects success, glslx reported: {shown}"
    judge("compiler", test_id, ok, detail)
