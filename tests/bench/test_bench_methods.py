"""The benchmark's methods, reference, metrics and CLI (no timings asserted)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from glslx.bench.methods import LAMBERT, METHODS
from glslx.bench.metrics import cheapest_under, error_metrics, pareto_front
from glslx.bench.reference import render_reference
from glslx.bench.render import render_once
from glslx.bench.run import BenchOptions, run_bench
from glslx.bench.shapes import Shape, default_bench_scene, single_shape_scene

SIZE = 96


@pytest.fixture(scope="module")
def default_scene():
    return default_bench_scene(SIZE)


@pytest.fixture(scope="module")
def lambert_reference(default_scene):
    return render_reference(default_scene, LAMBERT)


@pytest.mark.parametrize("level", [16, 32])
def test_error_is_ordered_flat_gouraud_phong_at_equal_tessellation(default_scene, lambert_reference, level):
    scene = default_scene.at_level(level)
    errors = {name: error_metrics(lambert_reference, render_once(METHODS[name], "interp32", scene)).mean_abs
              for name in ("flat", "gouraud", "phong")}
    assert errors["flat"] >= errors["gouraud"] >= errors["phong"], errors


def test_finer_tessellation_lowers_the_phong_error(default_scene, lambert_reference):
    coarse, fine = (error_metrics(lambert_reference, render_once(METHODS["phong"], "interp32",
                                                                 default_scene.at_level(level))).mean_abs
                    for level in (16, 64))
    assert fine < coarse / 3


def test_pareto_front_keeps_only_points_nothing_beats():
    points = [(1.0, 5.0), (2.0, 3.0), (2.0, 4.0), (3.0, 3.0), (4.0, 1.0), (0.5, 9.0), (5.0, 1.0)]
    assert pareto_front(points) == [5, 0, 1, 4]


def test_pareto_front_of_one_point_is_that_point():
    assert pareto_front([(3.0, 2.0)]) == [0]


def _row(method, level, backend, frame, error):
    return {"config": f"{method}/{level}/{backend}", "method": method, "level": level, "backend": backend,
            "frame_s": frame, "frame_ms": frame * 1000, "errors": {"mean_abs": error, "psnr": -math.log10(error)}}


def test_cheapest_under_picks_the_fastest_configuration_below_the_tolerance():
    rows = [_row("gouraud", 8, "gl", 1.0, 0.05), _row("gouraud", 16, "gl", 2.0, 0.01),
            _row("gouraud", 32, "gl", 4.0, 0.004), _row("phong", 16, "gl", 2.5, 0.008)]
    answer = cheapest_under(rows, 0.009)
    assert answer["row"]["config"] == "phong/16/gl"
    assert cheapest_under(rows, 0.02)["row"]["config"] == "gouraud/16/gl"
    assert cheapest_under(rows, 0.02)["saving"] == pytest.approx(2.0)
    assert cheapest_under(rows, 0.001) is None


def test_tolerance_answer_rerendered_is_under_the_tolerance():
    scene = default_bench_scene(64)
    options = BenchOptions(methods=("gouraud", "phong"), levels=(8, 16, 32), backends=("interp32",),
                           tolerance=0.03)
    result = run_bench(scene, options)
    answer = result.tolerance
    assert answer is not None
    row = answer["row"]
    assert row["level"] < 32  # cheaper than the finest
    image = render_once(METHODS[row["method"]], "interp32", scene.at_level(row["level"]))
    rerendered = error_metrics(render_reference(scene, METHODS[row["method"]].model), image)
    assert rerendered.mean_abs < 0.03
    assert answer["saving"] > 1


def test_reference_sphere_normals_are_unit_and_radial():
    scene = single_shape_scene(Shape("sphere", {"radius": 1.0}), 96)
    ref = render_reference(scene)
    n = ref.normal[ref.mask]
    assert np.allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-12)
    centre = np.array([0.0, 0.0, -3.4])  # camera at z = 3.4 looking at the origin
    radial = ref.position[ref.mask] - centre
    assert np.allclose(np.linalg.norm(radial, axis=1), 1.0, atol=1e-9)
    assert np.allclose(radial, n, atol=1e-9)


def test_reference_sphere_silhouette_is_the_analytic_cone():
    scene = single_shape_scene(Shape("sphere", {"radius": 1.0}), 96)
    ref = render_reference(scene)
    w = h = 96
    f = 1 / math.tan(math.radians(45.0) / 2)
    ys, xs = np.mgrid[0:h, 0:w]
    dirs = np.stack([((xs + 0.5) * 2 / w - 1) / f, ((ys + 0.5) * 2 / h - 1) / f, -np.ones((h, w))], axis=2)
    dirs /= np.linalg.norm(dirs, axis=2, keepdims=True)
    inside = dirs[..., 2] * -1 > math.cos(math.asin(1.0 / 3.4))  # angle to the centre below asin(r / d)
    assert np.array_equal(inside, ref.mask)


def test_reference_lights_with_the_clamped_lambert_cosine():
    scene = single_shape_scene(Shape("sphere", {"radius": 1.0}, color=(1.0, 1.0, 1.0, 1.0)), 64)
    ref = render_reference(scene)
    cos = ref.cosine[ref.mask]
    assert np.allclose(ref.rgb[ref.mask][:, 0], np.maximum(0, cos))


def test_reference_covers_each_default_shape(lambert_reference):
    for index in range(4):
        assert (lambert_reference.shape_index == index).sum() > 100


def test_bench_cli_writes_csv_json_and_charts(tmp_path, capsys):
    import argparse

    from glslx.bench.cli import add_parser

    parser = argparse.ArgumentParser()
    add_parser(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["bench", "--backend", "interp32", "--methods", "gouraud,phong", "--levels", "8,16",
                              "--size", "48", "--out", str(tmp_path), "--tolerance", "0.5", "--quiet"])
    assert args.run(args) == 0
    for name in ("bench.csv", "bench.json", "bench.png", "error-maps.png"):
        assert (tmp_path / name).stat().st_size > 0
    data = json.loads((tmp_path / "bench.json").read_text())
    assert len(data["rows"]) == 4 and data["pareto_front"]
    assert data["tolerance"]["metric"] == "mean_abs"
    assert "cheapest under" in capsys.readouterr().out


def test_bench_cli_rejects_an_unknown_back_end(capsys):
    import argparse

    from glslx.bench.cli import add_parser

    parser = argparse.ArgumentParser()
    add_parser(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["bench", "--backend", "vulkan"])
    assert args.run(args) == 2
    assert "unknown back end" in capsys.readouterr().err
