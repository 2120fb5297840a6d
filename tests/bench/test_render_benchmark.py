"""``benchmarks/render.py`` still runs against the renderers it drives: one
small frame of each of its scenes on both back ends (the timings themselves
are never asserted; the script records them in RESULTS.md)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

BENCHMARKS = Path(__file__).resolve().parents[2] / "benchmarks"


def _render_script():
    spec = importlib.util.spec_from_file_location("render_benchmark", BENCHMARKS / "render.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["render_benchmark"] = module
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("scene", ["sphere", "bench49k"])
def test_each_scene_of_the_render_benchmark_draws_on_both_back_ends(scene):
    from glslx.gl.context import shared_context

    script = _render_script()
    ctx = shared_context()
    pairs = script._sphere_pairs(32, ctx) if scene == "sphere" else script._bench_pairs(32, ctx)
    drawn = 0
    for _label, _program, triangles, interp_frame, gl_frame, release in pairs:
        try:
            interp, gl = interp_frame(), gl_frame()
        finally:
            release()
        assert triangles > 0 and interp.shape == gl.shape and interp.any() and gl.any()
        drawn += 1
    assert drawn == 2
