"""GL rasterization rules: pixel centres, the fill rule, interpolation, clipping."""

from __future__ import annotations

import numpy as np

from glslx.interp.raster import Viewport, clip_polygon, rasterize_triangle


def coverage(window, w=16, h=16):
    frags = rasterize_triangle(np.asarray(window, float), w, h)
    grid = np.zeros((h, w), int)
    if frags is not None:
        np.add.at(grid, (frags.y[frags.covered], frags.x[frags.covered]), 1)
    return grid


def test_two_triangles_sharing_an_edge_cover_each_pixel_exactly_once():
    a = [[0, 0, 0, 1], [16, 0, 0, 1], [0, 16, 0, 1]]
    b = [[16, 0, 0, 1], [16, 16, 0, 1], [0, 16, 0, 1]]
    assert (coverage(a) + coverage(b) == 1).all()


def test_a_diagonal_edge_through_pixel_centres_is_drawn_once():
    a = [[0.5, 0.5, 0, 1], [8.5, 0.5, 0, 1], [0.5, 8.5, 0, 1]]
    b = [[8.5, 0.5, 0, 1], [8.5, 8.5, 0, 1], [0.5, 8.5, 0, 1]]
    total = coverage(a) + coverage(b)
    assert total.max() == 1


def test_pixels_are_covered_by_their_centres():
    # x from 0.4 to 1.6 covers only the centre 0.5..1.5 -> pixels 0 and 1; y up to 0.6 covers row 0.
    grid = coverage([[0.4, 0, 0, 1], [1.6, 0, 0, 1], [1.6, 0.6, 0, 1]])
    assert grid[0, 1] == 1 and grid[0, 0] == 0 and grid[1].sum() == 0


def test_clockwise_and_counter_clockwise_triangles_cover_the_same_pixels():
    ccw = [[0, 0, 0, 1], [10, 0, 0, 1], [0, 10, 0, 1]]
    cw = [ccw[0], ccw[2], ccw[1]]
    assert (coverage(ccw) == coverage(cw)).all()


def test_interpolation_is_perspective_correct():
    # Vertex 0 at w = 1, vertices 1 and 2 at w = 4: at the screen midpoint of
    # edge 0-1 the attribute is weighted by 1/w, not halfway.
    window = np.array([[0, 0, 0, 1.0], [16, 0, 0, 0.25], [0, 16, 0, 0.25]])
    frags = rasterize_triangle(window, 16, 16)
    k = np.nonzero((frags.x == 8) & (frags.y == 0))[0][0]
    attribute = frags.weights[k] @ np.array([0.0, 1.0, 0.0])
    screen_t = (8.5 - 0.5 * 0) / 16
    expected = (screen_t * 0.25) / ((1 - screen_t) * 1 + screen_t * 0.25)
    assert abs(attribute - expected) < 0.02
    assert abs(attribute - screen_t) > 0.1


def test_clipping_against_the_near_plane_interpolates_the_new_vertices():
    vertices = np.array([[0, 0, -2, 1.0, 0.0], [0, 0, 0, 1.0, 1.0], [1, 0, 0, 1.0, 1.0]])
    distances = vertices[:, 2:3] + vertices[:, 3:4]  # z + w >= 0
    clipped = clip_polygon(vertices, distances)
    assert np.all(clipped[:, 2] + clipped[:, 3] >= -1e-9)
    assert len(clipped) == 4


def test_viewport_maps_ndc_corners_to_window_edges_and_depth_to_the_range():
    window = Viewport(0, 0, 250, 250).to_window(np.array([[-1, -1, -1, 1.0], [1, 1, 1, 1.0]]))
    assert window[:, :3].tolist() == [[0, 0, 0], [250, 250, 1]]
