"""A scene's textures reach the interpreter as the GL back end stores them
(``RGBA8``), so the two back ends sample the same texels."""

from __future__ import annotations

import numpy as np

from glslx.interp.texture import rgba8, sample, scene_textures
from glslx.verify.scene import Scene, TextureSpec


def test_a_scene_texture_holds_the_8_bit_levels_an_rgba8_texture_holds():
    image = np.full((2, 2, 4), 1.0)
    image[..., 0] = 0.5          # between the levels 127 and 128
    image[..., 1] = 0.30001      # a seeded texture's random component
    image[..., 2] = 1.7          # out of range: clamped, as on upload
    tex = scene_textures(Scene([], textures=[TextureSpec(0, image, "nearest")]))[0]
    texel = sample(tex, np.array([[0.25, 0.25]]), None)[0]
    assert texel[0] == 128 / 255 and texel[1] == 77 / 255 and texel[2] == 1.0
    assert np.array_equal(texel, rgba8(image[0, 0]))


def test_a_filtered_read_mixes_the_stored_levels_not_the_given_floats():
    image = np.ones((1, 2, 4))
    image[0, 0, 0], image[0, 1, 0] = 0.1, 0.9
    tex = scene_textures(Scene([], textures=[TextureSpec(0, image, "linear")]))[0]
    halfway = sample(tex, np.array([[0.5, 0.5]]), None)[0][0]
    assert halfway == (26 / 255 + 230 / 255) / 2
