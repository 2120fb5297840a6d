"""One test per stability case: its failure signature, and the lint rule
that warns about the program it renders."""

from __future__ import annotations

import io
import warnings
from contextlib import redirect_stdout
from pathlib import Path

import pytest

from glslx.bench import stability as S

CORPUS = Path(__file__).resolve().parents[2] / "corpus"
SIZE = 128


@pytest.fixture(scope="module")
def results():
    cache = {}

    def get(name):
        if name not in cache:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                cache[name] = S.CASES[name].run(SIZE)
        return cache[name]
    return get


def test_gouraud_loses_the_specular_highlight_of_a_coarse_sphere(results):
    r = results("gouraud-specular")
    m = r.measured
    assert m["per_fragment_mean_abs_highlight"] * 3 <= m["per_vertex_mean_abs_highlight"]
    assert m["reference_peak"] - m["per_vertex_peak"] >= 0.1
    assert r.holds


def test_normals_by_the_modelview_tilt_under_scale_1_3_1(results):
    r = results("normal-by-modelview")
    assert r.measured["normal_matrix_mean_abs"] < 1 / 255
    assert r.measured["modelview_mean_abs"] > 0.05
    assert r.holds


def test_unnormalized_interpolated_normals_darken_the_faces(results):
    r = results("unnormalized-normal")
    assert r.measured["unnormalized_mean_abs"] >= 1.4 * r.measured["normalized_mean_abs"]
    assert r.measured["unnormalized_minus_normalized"] < -1 / 255
    assert r.holds


def test_zero_length_normal_is_black_on_the_interpreter(results):
    r = results("zero-length-normal")
    assert r.measured["interpreter_max"] == 0.0
    assert r.measured["reference_mean"] > 0.5
    assert r.holds


def test_zero_length_normal_warns_when_the_driver_differs():
    if not S._gl_available():
        pytest.skip("no headless GL context")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = S.zero_length_normal(64)
    differs = r.measured["gl_max"] > 1 / 255
    assert differs == any("normalize(0) differs" in str(w.message) for w in caught)


def test_unclamped_lambert_loses_the_ambient_below_the_horizon(results):
    r = results("unclamped-lambert")
    assert r.measured["clamped_mean_abs_unlit"] < 2 / 255
    assert r.measured["unclamped_mean_abs_unlit"] > 0.05
    assert r.holds


def test_grazing_light_concentrates_gouraud_error_on_the_terminator(results):
    r = results("grazing-light")
    assert r.measured["gouraud_over_phong_band"] >= 2
    assert r.measured["gouraud_over_phong_band"] >= 2 * r.measured["gouraud_over_phong_lit"]
    assert r.holds


def test_missing_homogeneous_divide_grows_as_w_approaches_zero(results):
    r = results("homogeneous-divide")
    m = r.measured
    assert all(abs(m[f"divide_w{w:g}"] - m["divide_w1"]) < 1 / 255 for w in S.HOMOGENEOUS_W)
    assert m["no_divide_w0.1"] > 0.05 and m["no_divide_w0.01"] > 0.05
    assert m["no_divide_w0.01"] >= m["no_divide_w0.1"] >= m["no_divide_w0.5"] > m["no_divide_w1"]
    assert r.holds


def test_float32_loses_a_far_sphere_that_float64_keeps(results):
    r = results("float32-far")
    m = r.measured
    assert abs(m["interp64_at_1e6"] - m["interp64_at_0"]) < 0.5 / 255
    assert m["interp32_at_1e6"] >= 3 * m["interp32_at_0"]
    assert r.holds


def test_tiny_near_plane_makes_float32_depth_fight(results):
    r = results("depth-precision")
    m = r.measured
    assert m["interp32_share_near_1"] == 0 and m["interp64_share_near_1"] == 0
    assert m["interp32_share_near_1e-05"] >= 0.05
    assert m["interp64_share_near_1e-05"] < 0.01
    assert r.holds


@pytest.mark.parametrize("name", [n for n, c in S.CASES.items() if c.rule])
def test_the_rule_named_by_the_case_warns_about_its_program(name):
    from glslx.cli import main

    case = S.CASES[name]
    out = io.StringIO()
    with redirect_stdout(out):
        main(["check", "--no-link", "--output-format", "concise", str(CORPUS / case.programs[0])])
    assert f" {case.rule} " in out.getvalue()


def test_every_case_has_a_documented_section():
    text = (Path(__file__).resolve().parents[2] / "docs" / "stability.md").read_text()
    for name in S.CASES:
        assert f"## {name}" in text
        assert f"img/{name}.png" in text
