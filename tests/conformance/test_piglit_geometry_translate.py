"""piglit's arb_geometry_shader4 compiler tests that must compile (GLSL
1.10/1.20 geometry shaders) translate to 330 core and 450 core, and
glslangValidator compiles each translation in the target version.

ARB_geometry_shader4 has EXT_geometry_shader4's language.  The input
primitive is the translation's default (triangles; the compiler tests name
none).  Known failures are listed with a reason in
``expected_failures/geometry_translate.txt``, which may only shrink.
"""

from __future__ import annotations

import pytest

from glslx.piglit import compiler_tests, piglit_root
from glslx.translate import translate
from glslx.translate.validate import glslang, validate

from .expected import judge, require_piglit

pytestmark = pytest.mark.piglit

TREES = ("tests/spec/arb_geometry_shader4", "generated_tests/spec/arb_geometry_shader4")
TARGETS = ("330 core", "450 core")
ROOT = piglit_root()
TESTS = ([t for t in compiler_tests(ROOT, *TREES)
          if t.glsl_version in ("1.10", "1.20") and t.stage == "geometry" and t.expect_pass]
         if ROOT is not None else [])
CASES = [(t, target) for t in TESTS for target in TARGETS]


def _id(test, target) -> str:
    return f"{test.path.relative_to(ROOT)}@{target.replace(' ', '-')}"


def test_the_geometry_compiler_tests_are_found():
    require_piglit()
    assert len(TESTS) >= 8, [str(t.path) for t in TESTS]


@pytest.mark.skipif(glslang() is None, reason="glslangValidator missing")
@pytest.mark.parametrize("test,target", CASES, ids=[_id(t, target) for t, target in CASES])
def test_piglit_geometry_translation_compiles_in_glslang(test, target):
    require_piglit()
    result = translate([("a.geom", test.text, "geometry")], target)
    if not result.ok:
        errors = "; ".join(f"{d.code} {d.message}" for d in result.diagnostics if d.is_error)
        judge("geometry_translate", _id(test, target), False, f"not translated: {errors}")
        return
    verdict = validate([("geometry", result.sources["a.geom"])])
    judge("geometry_translate", _id(test, target), verdict.ok, f"glslangValidator rejects it: {verdict.detail}")
