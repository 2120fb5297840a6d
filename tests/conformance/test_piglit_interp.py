"""piglit's GLSL 1.10 execution tests, run on the numpy interpreter.

Every ``.shader_test`` of ``tests/spec/glsl-1.10/execution``,
``generated_tests/spec/glsl-1.10/execution`` and
``tests/spec/glsl-1.10/preprocessor`` runs through
:func:`glslx.shader_test.runner.run_shader_test` (draws, probes and all).
A skip is not a pass: a skipped test must be listed in
``expected_failures/interp.txt`` with a reason starting ``skip:``.
``mesa_execution_results.json`` (``benchmarks/mesa_execution_baseline.py``)
records Mesa's results on the same files; the interpreter must pass at
least 97 % of the tests Mesa passes.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from glslx.piglit import piglit_root

from .expected import judge, load_expected_failures, require_piglit

pytestmark = pytest.mark.piglit

TREES = ("tests/spec/glsl-1.10/execution", "generated_tests/spec/glsl-1.10/execution")
PREPROCESSOR = "tests/spec/glsl-1.10/preprocessor"
MESA_RESULTS = Path(__file__).parent / "mesa_execution_results.json"


def _collect() -> tuple[Path | None, list[str]]:
    root = piglit_root()
    if root is None:
        return None, []
    paths = [p for tree in TREES for p in (root / tree).rglob("*.shader_test")]
    paths += (root / PREPROCESSOR).glob("*.shader_test")
    return root, sorted(str(p.relative_to(root)) for p in paths)


ROOT, TEST_IDS = _collect()
_OUTCOMES: dict[str, str] = {}


def test_the_execution_tests_are_found():
    require_piglit()
    assert len(TEST_IDS) >= 1500, f"only {len(TEST_IDS)} execution tests"


@pytest.mark.parametrize("test_id", TEST_IDS)
def test_piglit_execution_on_the_interpreter(test_id):
    from glslx.shader_test.runner import run_shader_test

    outcome = run_shader_test(ROOT / test_id)
    _OUTCOMES[test_id] = outcome.result
    expected = load_expected_failures("interp")
    if outcome.result == "skip" and not expected.get(test_id, "").startswith("skip:"):
        pytest.fail(f"skipped ({outcome.reason}); list it as 'skip: ...' or make it run")
    judge("interp", test_id, outcome.result == "pass", f"{outcome.result}: {outcome.reason}")


def test_the_interpreter_passes_97_percent_of_what_mesa_passes():
    require_piglit()
    if not MESA_RESULTS.exists():
        pytest.skip("no Mesa baseline (run benchmarks/mesa_execution_baseline.py)")
    mesa = json.loads(MESA_RESULTS.read_text())
    mesa_passes = [t for t, r in mesa.items() if r == "pass" and t in TEST_IDS]
    expected = load_expected_failures("interp")
    # Counted from this run's outcomes where present, else from the list.
    passed = [t for t in mesa_passes if _OUTCOMES.get(t, "fail" if t in expected else "pass") == "pass"]
    rate = len(passed) / max(len(mesa_passes), 1)
    assert rate >= 0.97, f"the interpreter passes {len(passed)} of Mesa's {len(mesa_passes)} passes ({rate:.1%})"
