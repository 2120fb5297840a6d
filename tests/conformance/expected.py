"""Expected-failure lists for the conformance suites.

Each suite has ``expected_failures/<suite>.txt``: one test per line, the
path relative to the piglit root, then ``#`` and one line of reason.  A
listed test that fails is reported as xfail; a listed test that passes
fails the run (take it off the list: the lists only shrink); an unlisted
test that fails fails the run.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from glslx.piglit import piglit_root

LIST_DIR = Path(__file__).parent / "expected_failures"


def load_expected_failures(suite: str) -> dict[str, str]:
    path = LIST_DIR / f"{suite}.txt"
    table: dict[str, str] = {}
    if not path.exists():
        return table
    for raw in path.read_text().splitlines():
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        name, _, reason = line.partition("#")
        table[name.strip()] = reason.strip()
    return table


def require_piglit() -> Path:
    root = piglit_root()
    if root is None:
        pytest.fail("piglit is not installed (run scripts/setup, or set GLSLX_PIGLIT)")
    return root


def judge(suite: str, test_id: str, ok: bool, detail: str) -> None:
    """Apply the expected-failure list of ``suite`` to one outcome."""
    expected = load_expected_failures(suite)
    if test_id in expected:
        if ok:
            pytest.fail(f"{test_id} now passes: remove it from expected_failures/{suite}.txt")
        pytest.xfail(expected[test_id])
    assert ok, detail
