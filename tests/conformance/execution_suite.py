"""One piglit execution suite on both back ends, as the execution test
modules share it: the ``.shader_test`` files under some trees, each run on
the interpreter (the legacy program) and on the GL back end (its
translation), judged against the suite's expected-failures list per back end
(``<prefix>_interp.txt``, ``<prefix>_gl.txt``, lists that may only shrink),
and each back end's pass rate against what Mesa passes natively (a baseline
written by ``benchmarks/mesa_execution_baseline.py``)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from glslx.piglit import piglit_root

from .expected import judge, load_expected_failures, require_piglit

BACK_ENDS = ("interp", "gl")
#: a back end passes at least this share of the tests Mesa passes natively
MESA_SHARE = 0.97


def run_on(back_end: str, path: Path):
    """The shader_test outcome of ``path`` on ``back_end`` ("interp" or "gl")."""
    if back_end == "interp":
        from glslx.shader_test.runner import run_shader_test
    else:
        from glslx.shader_test.gl_backend import run_shader_test
    return run_shader_test(path)


class ExecutionSuite:
    """``prefix``: the expected-failures lists' name; ``trees``: piglit
    folders; ``mesa_results``: the baseline file next to this module;
    ``least_mesa_passes``: how many of the tests found the baseline must
    name as passing (so an outdated baseline cannot pass vacuously)."""

    def __init__(self, prefix: str, trees: tuple[str, ...], mesa_results: str, least_mesa_passes: int = 1):
        self.prefix = prefix
        self.mesa_results = Path(__file__).parent / mesa_results
        self.least_mesa_passes = least_mesa_passes
        self.root = piglit_root()
        self.test_ids = [] if self.root is None else sorted(
            str(p.relative_to(self.root)) for tree in trees for p in (self.root / tree).rglob("*.shader_test"))
        self.outcomes: dict[tuple[str, str], str] = {}

    def require_found(self, at_least: int) -> None:
        require_piglit()
        assert len(self.test_ids) >= at_least, self.test_ids

    def check(self, test_id: str, back_end: str) -> None:
        """One test on one back end, judged by the back end's list; a skip
        fails unless the list says ``skip: ...``."""
        outcome = run_on(back_end, self.root / test_id)
        self.outcomes[(back_end, test_id)] = outcome.result
        suite = f"{self.prefix}_{back_end}"
        if outcome.result == "skip" and not load_expected_failures(suite).get(test_id, "").startswith("skip:"):
            pytest.fail(f"skipped ({outcome.reason}); list it as 'skip: ...' or make it run")
        judge(suite, test_id, outcome.result == "pass", f"{outcome.result}: {outcome.reason}")

    def check_mesa_share(self, back_end: str) -> None:
        """``back_end`` passes at least :data:`MESA_SHARE` of what Mesa passes
        (tests not run yet in this session are run now)."""
        require_piglit()
        mesa = json.loads(self.mesa_results.read_text())
        mesa_passes = [t for t, r in mesa.items() if r == "pass" and t in self.test_ids]
        assert len(mesa_passes) >= self.least_mesa_passes, "the Mesa baseline names too few of the tests found"
        for test_id in mesa_passes:
            if (back_end, test_id) not in self.outcomes:
                self.outcomes[(back_end, test_id)] = run_on(back_end, self.root / test_id).result
        passed = [t for t in mesa_passes if self.outcomes[(back_end, t)] == "pass"]
        rate = len(passed) / len(mesa_passes)
        assert rate >= MESA_SHARE, f"{back_end} passes {len(passed)} of Mesa's {len(mesa_passes)} passes ({rate:.1%})"
