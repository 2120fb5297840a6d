"""piglit's GLSL ES 1.00 execution tests on both back ends.

``glslx shader-test`` runs ``[require] GLSL ES >= 1.00`` tests (no blanket
skip): the interpreter runs the ES 1.00 program itself, the GL back end its
translation (3.30 core on the desktop context).  Each back end has an
expected-failures list (``es100_interp.txt``, ``es100_gl.txt``) that may
only shrink, and must pass at least 97 % of what Mesa passes natively
(``mesa_es100_execution_results.json``: ``shader_runner_gles2`` on an ES 2.0
context, written by ``benchmarks/mesa_execution_baseline.py --es``).
"""

from __future__ import annotations

import pytest

from .execution_suite import BACK_ENDS, ExecutionSuite

pytestmark = pytest.mark.piglit

TREES = ("tests/spec/glsl-es-1.00/execution",)
SUITE = ExecutionSuite("es100", TREES, "mesa_es100_execution_results.json")


def test_the_es_execution_tests_are_found():
    SUITE.require_found(4)


@pytest.mark.parametrize("back_end", BACK_ENDS)
@pytest.mark.parametrize("test_id", SUITE.test_ids)
def test_piglit_es100_execution(test_id, back_end):
    SUITE.check(test_id, back_end)


@pytest.mark.parametrize("back_end", BACK_ENDS)
def test_each_back_end_passes_97_percent_of_what_mesa_passes(back_end):
    SUITE.check_mesa_share(back_end)
