"""piglit's arb_geometry_shader4 linker tests, run through glslx's linker.

ARB_geometry_shader4 has the language of EXT_geometry_shader4 (glslx reads
both the same way); piglit has no ext_geometry_shader4 tree, so these are
the geometry stage's link targets.  Each test's ``[geometry layout]``
section (the ``glProgramParameteriEXT`` values) becomes the program's
:class:`~glslx.geometry_layout.GeometryLayout`.  ``link error`` must give an
error, ``link success`` or draws and probes none.  Tests for implementations
that lack an extension (``!GL_...`` in ``[require]``) do not apply, as in
the extension compiler suites: glslx checks for an implementation that has
the extensions it knows (EXT_separate_shader_objects' geometry-only
programs included, which L060 reports as a warning).
``expected_failures/geometry_linker.txt`` may only shrink.
"""

from __future__ import annotations

import pytest

from glslx.geometry_layout import from_piglit_section
from glslx.piglit import piglit_root, shader_tests

from .expected import judge, require_piglit
from .test_piglit_linker import _show, all_errors, expects_link_error, program_of

pytestmark = pytest.mark.piglit

TREES = ("tests/spec/arb_geometry_shader4/linker",)
VERSIONS = ("1.10", "1.20")


def _applies(test) -> bool:
    require = " ".join(test.requirements).split()
    versions = [require[i + 2] for i, word in enumerate(require[:-2]) if word == "GLSL" and require[i + 1] == ">="]
    lacking = any(word.startswith("!") for word in require)
    return bool(versions) and versions[0] in VERSIONS and not lacking


def _collect():
    root = piglit_root()
    if root is None:
        return None, []
    return root, [t for t in shader_tests(root, *TREES) if _applies(t)]


ROOT, TESTS = _collect()


def _id(test) -> str:
    return str(test.path.relative_to(ROOT))


def test_the_geometry_linker_tests_are_found():
    require_piglit()
    assert len(TESTS) >= 10, [_id(t) for t in TESTS]


@pytest.mark.parametrize("test", TESTS, ids=[_id(t) for t in TESTS])
def test_piglit_geometry_linker(test):
    require_piglit()
    test_id = _id(test)
    program = program_of(test, test_id)
    if "geometry layout" in test.sections:
        program.geometry_layout = from_piglit_section(test.sections["geometry layout"])
    errors = all_errors(program)
    if expects_link_error(test):
        ok, detail = bool(errors), f"{test_id}: piglit expects a link error, glslx reported none"
    else:
        ok, detail = not errors, f"{test_id}: piglit expects the program to link, glslx reported: {_show(errors)}"
    judge("geometry_linker", test_id, ok, detail)
