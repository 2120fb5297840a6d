"""piglit's GLSL 1.20 execution tests on both back ends.

``tests/spec/glsl-1.20/execution`` and the generated 1.20 execution tests
(uniform initializers, non-square matrices, array constructors, ...): the
interpreter runs the program, the GL back end its 3.30 core translation.
Each back end has an expected-failures list (``glsl120_interp.txt``,
``glsl120_gl.txt``) that may only shrink, and must pass at least 97 % of
what Mesa passes natively (``mesa_120_execution_results.json``, written by
``benchmarks/mesa_execution_baseline.py --glsl120``).
"""

from __future__ import annotations

import pytest

from .execution_suite import BACK_ENDS, ExecutionSuite

pytestmark = pytest.mark.piglit

TREES = ("tests/spec/glsl-1.20/execution", "generated_tests/spec/glsl-1.20/execution")
SUITE = ExecutionSuite("glsl120", TREES, "mesa_120_execution_results.json")


def test_the_120_execution_tests_are_found():
    SUITE.require_found(1000)


@pytest.mark.parametrize("back_end", BACK_ENDS)
@pytest.mark.parametrize("test_id", SUITE.test_ids)
def test_piglit_120_execution(test_id, back_end):
    SUITE.check(test_id, back_end)


@pytest.mark.parametrize("back_end", BACK_ENDS)
def test_each_back_end_passes_97_percent_of_what_mesa_passes(back_end):
    SUITE.check_mesa_share(back_end)
