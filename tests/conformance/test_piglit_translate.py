"""Every program of piglit's GLSL 1.10 execution tests translates to 330 core
(exit 0) and glslangValidator compiles and links each translation.

A program is the test's shader sections (``[vertex shader passthrough]`` is
shader_runner's pass-through vertex shader); fragment-only and vertex-only
programs get their generated stage.  Known failures are listed, with a
reason, in ``expected_failures/translate_330.txt``.  The checks run in one
pass over all programs (a process pool; glslangValidator once per program)
and each test then reads its verdict.  ``benchmarks/translate_rates.py`` runs
the other targets.
"""

from __future__ import annotations

import os
from concurrent.futures import ProcessPoolExecutor
from functools import lru_cache

import pytest

from glslx.piglit import piglit_root, shader_tests
from glslx.translate.validate import check_piglit_test

from .expected import judge

pytestmark = pytest.mark.piglit

TREES = ("tests/spec/glsl-1.10/execution", "generated_tests/spec/glsl-1.10/execution")
ROOT = piglit_root()
TESTS = shader_tests(ROOT, *TREES) if ROOT is not None else []
IDS = [str(t.path.relative_to(ROOT)) for t in TESTS]


def _check(index: int):
    return check_piglit_test(TESTS[index], "330 core")


@lru_cache(maxsize=1)
def verdicts() -> list:
    with ProcessPoolExecutor(max(1, min(16, os.cpu_count() or 1))) as pool:
        return list(pool.map(_check, range(len(TESTS)), chunksize=16))


@pytest.mark.parametrize("index", range(len(TESTS)), ids=IDS)
def test_translates_and_links(index):
    kind, detail = verdicts()[index]
    judge("translate_330", IDS[index], kind == "pass", f"{kind}: {detail}")


def test_piglit_present():
    if ROOT is None:
        pytest.fail("piglit is not installed (run scripts/setup, or set GLSLX_PIGLIT)")
    assert len(TESTS) > 1000
