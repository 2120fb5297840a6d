"""piglit's execution tests of the extension suites, on both back ends.

``glslx shader-test`` runs ``[require] GL_ARB_texture_rectangle``,
``GL_ARB_shader_texture_lod`` and ``GL_EXT_texture_array`` tests
(:data:`glslx.shader_test.commands.RUNS_EXTENSIONS`): the interpreter runs
the legacy program with rectangle, array and explicit-gradient lookups, the
GL back end its 3.30 core translation (``texture`` on ``sampler2DRect`` /
``sampler2DArray`` ...) on rectangle and array textures
(:mod:`glslx.gl.raw_textures`).  Each back end has an expected-failures list
(``extensions_exec_interp.txt``, ``extensions_exec_gl.txt``) that may only
shrink, and must pass at least 97 % of what Mesa passes natively
(``mesa_extensions_execution_results.json``, written by
``benchmarks/mesa_execution_baseline.py --extensions``).  The
``ext_gpu_shader4`` execution tests (integer shifts and bit operations on
``int`` and ``unsigned int``, a ``uint`` uniform, a fragment ``out``) run too.
"""

from __future__ import annotations

import pytest

from .execution_suite import BACK_ENDS, ExecutionSuite

pytestmark = pytest.mark.piglit

TREES = ("tests/spec/arb_texture_rectangle", "tests/spec/arb_shader_texture_lod/execution",
         "tests/spec/ext_texture_array", "tests/spec/ext_gpu_shader4/execution")
SUITE = ExecutionSuite("extensions_exec", TREES, "mesa_extensions_execution_results.json", least_mesa_passes=40)


def test_the_extension_execution_tests_are_found():
    SUITE.require_found(40)


@pytest.mark.parametrize("back_end", BACK_ENDS)
@pytest.mark.parametrize("test_id", SUITE.test_ids)
def test_piglit_extension_execution(test_id, back_end):
    SUITE.check(test_id, back_end)


@pytest.mark.parametrize("back_end", BACK_ENDS)
def test_each_back_end_passes_97_percent_of_what_mesa_passes(back_end):
    SUITE.check_mesa_share(back_end)
