"""GLSL 1.20 and ES 1.00 execution features on both back ends.

Each ``tests/shader_tests/glsl-1.20/*.shader_test`` exercises one feature
(uniform initializers, non-square matrix uniforms, matrix indexing and
``outerProduct``, arrays of matrices and structs, ``out``/``inout``
conversions, array constructors) with probes of exact values, and
``tests/shader_tests/glsl-es-1.00`` ES 1.00 behaviour (points sized by
gl_PointSize); each passes on Mesa's own shader_runner (``shader_runner``,
``shader_runner_gles2`` for the ES ones).  The interpreter runs the original program,
the GL back end its translation for 3.30 core and for ES 3.00.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from glslx.shader_test.gl_backend import run_shader_test as run_on_gl
from glslx.shader_test.runner import run_shader_test as run_on_interpreter

TESTS = sorted((Path(__file__).parent / "shader_tests").glob("*/*.shader_test"))


def test_the_execution_feature_tests_are_found():
    assert len([p for p in TESTS if p.parent.name == "glsl-1.20"]) >= 6
    assert [p for p in TESTS if p.parent.name == "glsl-es-1.00"]


@pytest.mark.parametrize("path", TESTS, ids=[p.stem for p in TESTS])
def test_the_interpreter_runs_the_original(path):
    outcome = run_on_interpreter(path)
    assert outcome.result == "pass", outcome.reason


#: Translations known not to run yet, with the reason; strict, so a fix
#: fails the run until the entry is removed (the list may only shrink).
EXPECTED_FAILURES = {
    ("out-inout-conversions", "300 es"): "an out argument converted on return (int parameter, float "
                                          "variable) has no ES 3.00 expression: the translation reports M018",
}


def _cases():
    for path in TESTS:
        for target in ("330 core", "300 es"):
            reason = EXPECTED_FAILURES.get((path.stem, target))
            marks = [pytest.mark.xfail(reason=reason, strict=True)] if reason else []
            yield pytest.param(path, target, marks=marks, id=f"{path.stem}-{target}")


@pytest.mark.parametrize("path, target", list(_cases()))
def test_gl_runs_the_translation(path, target):
    outcome = run_on_gl(path, target=target)
    assert outcome.result == "pass", outcome.reason
