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
``ext_gpu_shader4`` execution tests are not run: that extension's types and
built-ins are not implemented (see ``extensions_ext_gpu_shader4.txt``).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from glslx.piglit import piglit_root

from .expected import judge, load_expected_failures, require_piglit

pytestmark = pytest.mark.piglit

TREES = ("tests/spec/arb_texture_rectangle", "tests/spec/arb_shader_texture_lod/execution",
         "tests/spec/ext_texture_array")
MESA_RESULTS = Path(__file__).parent / "mesa_extensions_execution_results.json"
BACK_ENDS = ("interp", "gl")


def _collect():
    root = piglit_root()
    if root is None:
        return None, []
    return root, sorted(str(p.relative_to(root)) for tree in TREES for p in (root / tree).rglob("*.shader_test"))


ROOT, TEST_IDS = _collect()
_OUTCOMES: dict[tuple[str, str], str] = {}


def _run(back_end: str, path: Path):
    if back_end == "interp":
        from glslx.shader_test.runner import run_shader_test
        return run_shader_test(path)
    from glslx.shader_test.gl_backend import run_shader_test
    return run_shader_test(path)


def test_the_extension_execution_tests_are_found():
    require_piglit()
    assert len(TEST_IDS) >= 40, TEST_IDS


@pytest.mark.parametrize("back_end", BACK_ENDS)
@pytest.mark.parametrize("test_id", TEST_IDS)
def test_piglit_extension_execution(test_id, back_end):
    outcome = _run(back_end, ROOT / test_id)
    _OUTCOMES[(back_end, test_id)] = outcome.result
    suite = f"extensions_exec_{back_end}"
    if outcome.result == "skip" and not load_expected_failures(suite).get(test_id, "").startswith("skip:"):
        pytest.fail(f"skipped ({outcome.reason}); list it as 'skip: ...' or make it run")
    judge(suite, test_id, outcome.result == "pass", f"{outcome.result}: {outcome.reason}")


@pytest.mark.parametrize("back_end", BACK_ENDS)
def test_each_back_end_passes_97_percent_of_what_mesa_passes(back_end):
    require_piglit()
    mesa = json.loads(MESA_RESULTS.read_text())
    mesa_passes = [t for t, r in mesa.items() if r == "pass" and t in TEST_IDS]
    assert len(mesa_passes) >= 40, "the Mesa baseline names too few of the tests found"
    for test_id in mesa_passes:
        if (back_end, test_id) not in _OUTCOMES:
            _OUTCOMES[(back_end, test_id)] = _run(back_end, ROOT / test_id).result
    passed = [t for t in mesa_passes if _OUTCOMES[(back_end, t)] == "pass"]
    rate = len(passed) / len(mesa_passes)
    assert rate >= 0.97, f"{back_end} passes {len(passed)} of Mesa's {len(mesa_passes)} passes ({rate:.1%})"
