"""piglit's GLSL 1.10 execution tests on the GL back end.

The same files as ``test_piglit_interp.py`` run through
:func:`glslx.shader_test.gl_backend.run_shader_test`: each test's program is
translated to GLSL 3.30 core and drawn on one headless GL context shared by
every test (linked programs are reused across tests).  A skip is not a
pass: a skipped test must be listed in ``expected_failures/gl.txt`` with a
reason starting ``skip:``.  A listed reason starting ``not run:`` marks a
test the driver itself cannot survive (Mesa's native run crashes on it, see
``mesa_execution_results.json``); it is reported as xfail without running.
The GL back end must pass at least 99 % of the tests Mesa passes natively.
"""

from __future__ import annotations

import json

import pytest

from .expected import judge, load_expected_failures, require_piglit
from .test_piglit_interp import MESA_RESULTS, ROOT, TEST_IDS

pytestmark = pytest.mark.piglit

_OUTCOMES: dict[str, str] = {}


@pytest.fixture(scope="module")
def gl_context():
    from glslx.gl.context import shared_context

    return shared_context()


@pytest.mark.parametrize("test_id", TEST_IDS)
def test_piglit_execution_on_gl(test_id, gl_context):
    from glslx.shader_test.gl_backend import run_shader_test

    expected = load_expected_failures("gl")
    if expected.get(test_id, "").startswith("not run:"):
        _OUTCOMES[test_id] = "fail"
        pytest.xfail(expected[test_id])
    outcome = run_shader_test(ROOT / test_id, gl_context)
    _OUTCOMES[test_id] = outcome.result
    if outcome.result == "skip" and not expected.get(test_id, "").startswith("skip:"):
        pytest.fail(f"skipped ({outcome.reason}); list it as 'skip: ...' or make it run")
    judge("gl", test_id, outcome.result == "pass", f"{outcome.result}: {outcome.reason}")


def test_gl_passes_99_percent_of_what_mesa_passes():
    require_piglit()
    mesa = json.loads(MESA_RESULTS.read_text())
    mesa_passes = [t for t, r in mesa.items() if r == "pass" and t in TEST_IDS]
    expected = load_expected_failures("gl")
    passed = [t for t in mesa_passes if _OUTCOMES.get(t, "fail" if t in expected else "pass") == "pass"]
    rate = len(passed) / max(len(mesa_passes), 1)
    assert rate >= 0.99, f"the GL back end passes {len(passed)} of Mesa's {len(mesa_passes)} passes ({rate:.1%})"
