"""The fragment side of a draw: RGBA8 storage, the depth test, interpolation."""

from __future__ import annotations

import numpy as np

from glslx.interp.fragments import colour_levels, depth_winners, interpolate, quantise, store_colours
from glslx.interp.pipeline import Framebuffer
from glslx.interp.raster import Triangles


def _reference_quantise(rgba):
    return np.round(np.clip(np.nan_to_num(np.asarray(rgba, float), nan=0.0), 0, 1) * 255) / 255


def test_colours_are_stored_as_clamped_rounded_levels_with_nan_as_zero():
    rng = np.random.default_rng(1)
    halves = (np.arange(256) + 0.5) / 255  # exactly between two levels (in float64)
    values = np.concatenate([rng.uniform(-0.5, 1.5, 4000), halves, [np.nan, np.inf, -np.inf, -0.0, 1.0]])
    for dtype in (np.float32, np.float64):
        c = values.astype(dtype)
        assert np.array_equal(quantise(c), _reference_quantise(c))
        assert np.array_equal(colour_levels(c), np.rint(_reference_quantise(c) * 255).astype(np.uint8))


def test_a_levels_framebuffer_holds_what_a_float_framebuffer_holds_times_255():
    rng = np.random.default_rng(2)
    levels, floats = Framebuffer(5, 3, levels=True), Framebuffer(5, 3)
    for fb in (levels, floats):
        fb.clear((0.2, 0.4, 0.6, 1.0))
    pid = np.array([0, 4, 7, 14])
    colours = np.asfortranarray(rng.uniform(-0.2, 1.2, (4, 4)).astype(np.float32))  # column-major, as shaded
    for fb in (levels, floats):
        store_colours(fb, pid, colours)
    assert levels.color.dtype == np.uint8
    assert np.array_equal(levels.color, np.rint(floats.color * 255).astype(np.uint8))
    assert np.array_equal(floats.color.reshape(-1, 4)[pid], _reference_quantise(colours))


def _sequential_less(pid, depth, stored):
    """The depth test one fragment at a time, in order."""
    buffer = stored.copy()
    last = {}
    for i, (p, d) in enumerate(zip(pid, depth)):
        if d < buffer[p]:
            buffer[p] = d
            last[p] = i
    won = np.zeros(pid.size, bool)
    won[list(last.values())] = True
    return won


def test_the_depth_test_keeps_what_a_sequential_less_test_keeps_ties_to_the_first():
    rng = np.random.default_rng(3)
    stored = rng.choice([0.25, 0.5, 1.0], 40)
    pid = rng.integers(0, 40, 300)
    depth = rng.choice([0.1, 0.25, 0.3, 0.5, 0.7], 300)  # many equal depths
    assert np.array_equal(depth_winners(pid, depth, stored), _sequential_less(pid, depth, stored))
    unique = rng.permutation(40)[:30]
    depth = rng.uniform(0, 1, 30)
    assert np.array_equal(depth_winners(unique, depth, stored), _sequential_less(unique, depth, stored))


def _two_triangles():
    window = np.array([[[0, 0, 0.5, 1], [8, 0, 0.5, 1], [0, 8, 0.5, 1]],
                       [[8, 8, 0.5, 1], [8, 0, 0.5, 1], [0, 8, 0.5, 1.0]]])  # clockwise
    return Triangles.setup(window)


def test_an_attribute_equal_at_every_corner_is_exactly_that_value_everywhere():
    tris = _two_triangles()
    assert tris.swapped.tolist() == [False, True]
    attrs = np.zeros((2, 3, 3))
    attrs[:, :, 0] = 0.1  # constant across the draw
    attrs[0, :, 1] = 0.7  # constant within one triangle only
    attrs[1, :, 1] = 0.7
    attrs[:, :, 2] = [[0.0, 1.0, 2.0], [3.0, 4.0, 5.0]]
    tri = np.array([0, 0, 0, 1, 1])
    weights = np.array([[0.1, 0.3, 0.5, 0.2, 0.4], [0.6, 0.2, 0.1, 0.3, 0.3]], np.float32)
    out = interpolate(attrs, tris, tri, weights, np.arange(3), np.float32)
    assert (out[0] == np.float32(0.1)).all() and (out[1] == np.float32(0.7)).all()
    # a_0 + W_1 (a_1 - a_0) + W_2 (a_2 - a_0), corners in counter-clockwise order.
    for i, t in enumerate(tri):
        a = attrs[t, [0, 2, 1] if tris.swapped[t] else [0, 1, 2], 2]
        expected = a[0] + weights[0, i] * (a[1] - a[0]) + weights[1, i] * (a[2] - a[0])
        assert abs(out[2, i] - expected) < 1e-6


def test_a_float32_colour_buffer_stores_the_levels_over_255():
    fb = Framebuffer(4, 2, np.zeros((2, 4, 4), np.float32))
    colours = np.array([[0.2, 0.5, 0.7, 1.0], [1.5, -1.0, np.nan, 0.25]], np.float32)
    store_colours(fb, np.array([1, 6]), colours)
    assert fb.color.dtype == np.float32
    assert np.array_equal(fb.color.reshape(-1, 4)[[1, 6]], _reference_quantise(colours).astype(np.float32))
