"""Texture sampling: filters, wrap modes, mipmaps, shadow comparison, cube faces."""

from __future__ import annotations

import numpy as np

from glslx.interp import texture as T


def ramp(w=4):
    image = np.zeros((1, 1, w, 4))
    image[0, 0, :, 0] = np.arange(w)
    image[..., 3] = 1
    return image


def test_nearest_takes_the_texel_containing_the_coordinate():
    tex = T.Texture("1D", [ramp()], min_filter="nearest", mag_filter="nearest")
    rgba = T.sample(tex, np.array([[0.1], [0.3], [0.9]]), None)
    assert rgba[:, 0].tolist() == [0, 1, 3]


def test_linear_averages_the_two_nearest_texel_centres():
    tex = T.Texture("1D", [ramp()], min_filter="linear", mag_filter="linear", wrap=["clamp_to_edge"] * 3)
    rgba = T.sample(tex, np.array([[0.25], [0.5]]), None)
    assert rgba[:, 0].tolist() == [0.5, 1.5]


def test_repeat_wraps_and_clamp_to_edge_clamps():
    repeat = T.Texture("1D", [ramp()], min_filter="nearest", mag_filter="nearest")
    clamp = T.Texture("1D", [ramp()], min_filter="nearest", mag_filter="nearest", wrap=["clamp_to_edge"] * 3)
    assert T.sample(repeat, np.array([[1.1]]), None)[0, 0] == 0
    assert T.sample(clamp, np.array([[1.1]]), None)[0, 0] == 3


def test_mirrored_repeat_reflects_every_other_period():
    tex = T.Texture("1D", [ramp()], min_filter="nearest", mag_filter="nearest", wrap=["mirrored_repeat"] * 3)
    assert T.sample(tex, np.array([[1.1]]), None)[0, 0] == 3


def test_clamp_to_border_reads_the_border_colour_outside():
    tex = T.Texture("1D", [ramp()], min_filter="nearest", mag_filter="nearest",
                    wrap=["clamp_to_border"] * 3, border=(9, 9, 9, 9))
    assert T.sample(tex, np.array([[-0.1]]), None)[0].tolist() == [9, 9, 9, 9]


def test_mipmap_nearest_picks_the_level_from_lambda():
    base = np.zeros((1, 4, 4, 4))
    levels = T.generate_mipmaps(base)
    for i, level in enumerate(levels):
        level[..., 0] = i
    tex = T.Texture("2D", levels, min_filter="nearest_mipmap_nearest", mag_filter="nearest")
    rgba = T.sample(tex, np.array([[0.5, 0.5]] * 3), np.array([0.0, 1.0, 5.0]))
    assert rgba[:, 0].tolist() == [0, 1, 2]


def test_an_incomplete_mipmapped_texture_samples_as_black_with_alpha_one():
    tex = T.Texture("2D", [np.ones((1, 4, 4, 4))])  # default min filter needs mipmaps
    assert T.sample(tex, np.array([[0.5, 0.5]]), None)[0].tolist() == [0, 0, 0, 1]


def test_shadow_comparison_returns_luminance_of_the_result():
    tex = T.Texture("2D", [np.zeros((1, 1, 1, 4))], compare=True, compare_func="lequal")
    depth = np.array([[0.5, 0, 0, 0], [0.5, 0, 0, 0]])
    result = T.shadow_compare(tex, depth, np.array([0.25, 0.75]))
    assert result.tolist() == [[1, 1, 1, 1], [0, 0, 0, 1]]


def test_cube_faces_follow_the_major_axis():
    face, st = T.cube_face_coords(np.array([[1.0, 0, 0], [0, -1.0, 0], [0, 0, 1.0]]))
    assert face.tolist() == [0, 3, 4]
    assert st.tolist() == [[0.5, 0.5]] * 3
