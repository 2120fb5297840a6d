"""piglit's compiler tests of the extensions legacy and WebGL code enables.

The suites (``tests/spec/<ext>`` and ``generated_tests/spec/<ext>``) of the
extensions issue 19 names.  A test applies when it is written for GLSL 1.10,
1.20 or ES 1.00 (``glsl_version``), for a vertex or fragment shader, and for
an implementation that has the extension: tests whose ``require_extensions``
carry ``!GL_...`` are for implementations that lack it (piglit skips them
on Mesa, which has these extensions), and glslx has every extension it
checks.  Each suite has ``expected_failures/extensions_<suite>.txt``, which
may only shrink, and must agree with piglit on at least 99 % of its
applicable tests unless its list says why not (the figure is asserted per
suite below, over what is implemented).
"""

from __future__ import annotations

import pytest

from glslx.piglit import compiler_tests, piglit_root

from .expected import judge, load_expected_failures, require_piglit
from .test_piglit_compiler import error_diagnostics

pytestmark = pytest.mark.piglit

SUITES = (
    "arb_texture_rectangle", "arb_shader_texture_lod", "arb_draw_buffers", "oes_standard_derivatives",
    "ext_frag_depth", "ext_texture_array", "ext_gpu_shader4", "ext_shader_texture_lod", "ext_draw_buffers",
    "oes_texture_3d", "oes_egl_image_external", "ext_geometry_shader4", "arb_geometry_shader4",
)
VERSIONS = ("1.00", "1.10", "1.20")
STAGES = ("vertex", "fragment")
#: Suites whose geometry-stage tests apply too: ARB_geometry_shader4 has the
#: language of EXT_geometry_shader4 (piglit has no ext_geometry_shader4
#: tree; its arb_geometry_shader4 tests are the geometry stage's targets).
GEOMETRY_SUITES = {"ext_geometry_shader4", "arb_geometry_shader4"}
#: Suites whose lists are longer than 1 % of their tests: the extension is
#: only partly implemented (the list says what is missing).
PARTIAL = {
    # 1 of its 15 tests combines the geometry stage with
    # ARB_uniform_buffer_object, which glslx does not know (listed).
    "arb_geometry_shader4"}


def applies(test, suite: str = "") -> bool:
    stages = STAGES + ("geometry",) if suite in GEOMETRY_SUITES else STAGES
    return (test.glsl_version in VERSIONS and test.stage in stages
            and not any(ext.startswith("!") for ext in test.required_extensions))


def _collect():
    root = piglit_root()
    if root is None:
        return None, {}
    found = {}
    for suite in SUITES:
        trees = [t for t in (f"tests/spec/{suite}", f"generated_tests/spec/{suite}") if (root / t).is_dir()]
        found[suite] = [t for t in compiler_tests(root, *trees) if applies(t, suite)]
    return root, found


ROOT, BY_SUITE = _collect()
CASES = [(suite, test) for suite, tests in BY_SUITE.items() for test in tests]


def _id(test) -> str:
    return str(test.path.relative_to(ROOT))


def _agrees(test) -> tuple[bool, str]:
    test_id = _id(test)
    errors = error_diagnostics(test.text, test_id, test.stage)
    if test.expect_pass:
        return not errors, f"{test_id}: piglit expects success, glslx reported: " + \
            "; ".join(f"{d.code} {d.message}" for d in errors[:3])
    return bool(errors), f"{test_id}: piglit expects a compile error, glslx reported none"


def test_the_extension_compiler_tests_are_found():
    require_piglit()
    sizes = {suite: len(tests) for suite, tests in BY_SUITE.items()}
    assert sum(sizes.values()) >= 1100, sizes
    for suite in ("arb_shader_texture_lod", "oes_standard_derivatives", "ext_gpu_shader4"):
        assert sizes[suite] >= 20, sizes


@pytest.mark.parametrize("suite,test", CASES, ids=[_id(t) for _, t in CASES])
def test_piglit_extension_compiler(suite, test):
    require_piglit()
    ok, detail = _agrees(test)
    judge(f"extensions_{suite}", _id(test), ok, detail)


@pytest.mark.parametrize("suite", [s for s in SUITES if s not in PARTIAL])
def test_each_implemented_suite_agrees_on_99_percent(suite):
    require_piglit()
    tests = BY_SUITE.get(suite, [])
    listed = load_expected_failures(f"extensions_{suite}")
    applicable = [t for t in tests]
    if not applicable:
        pytest.skip(f"piglit has no GLSL <= 1.20 / ES 1.00 compiler tests for {suite}")
    assert len([t for t in applicable if _id(t) in listed]) <= len(applicable) // 100, \
        f"{suite}: more than 1 % of {len(applicable)} tests are expected failures"
