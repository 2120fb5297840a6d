"""Span rasterization and triangle planes give what the per-pixel rules give."""

from __future__ import annotations

import numpy as np

from glslx.interp.raster import Triangles, rasterize_triangle
from glslx.interp.spans import interpolation_planes, row_spans


def _pixels_by_rule(window, w, h):
    """The covered pixels of one triangle by testing every pixel centre."""
    frags = rasterize_triangle(np.asarray(window, float), w, h)
    if frags is None:
        return set()
    return set(zip(frags.x[frags.covered].tolist(), frags.y[frags.covered].tolist()))


def _pixels_by_spans(spans, tri):
    out = set()
    for y, x0, count in zip(spans.y[spans.tri == tri], spans.x0[spans.tri == tri], spans.count[spans.tri == tri]):
        out |= {(x, int(y)) for x in range(int(x0), int(x0 + count))}
    return out


def _awkward_triangles(rng):
    """Random triangles, and ones with edges through pixel centres, horizontal
    and vertical edges, slivers, tiny and window-sized ones, partly off screen."""
    w = list(rng.uniform(-8, 40, (60, 3, 2)))
    w += list(np.floor(rng.uniform(0, 32, (40, 3, 2))) + 0.5)  # vertices on pixel centres
    w += list(np.floor(rng.uniform(0, 32, (40, 3, 2))))  # vertices on pixel corners
    w += [np.array([[0, 0], [32, 0], [0, 32]]), np.array([[32, 32], [0, 32], [32, 0]]),
          np.array([[3.5, 2], [3.5, 30], [3.6, 16]]), np.array([[1, 7.5], [30, 7.5], [15, 7.50001]]),
          np.array([[5.2, 5.2], [5.7, 5.3], [5.4, 5.9]]), np.array([[-100, -50], [200, 10], [10, 300]]),
          np.array([[0, 0], [1e-9, 20], [0.5, 31]]), np.array([[0, 16], [31, 16 + 1e-12], [15, 2]])]
    out = []
    for tri in w:
        z = rng.uniform(0, 1, (3, 1))
        out.append(np.concatenate([np.asarray(tri, float), z, rng.uniform(0.2, 2, (3, 1))], axis=1))
    return np.stack(out)


def test_spans_cover_exactly_the_pixels_the_edge_rules_cover():
    rng = np.random.default_rng(7)
    window = _awkward_triangles(rng)
    window = np.concatenate([window, window[:, [0, 2, 1]]])  # both windings
    spans = row_spans(Triangles.setup(window), 32, 32)
    for t in range(window.shape[0]):
        assert _pixels_by_spans(spans, t) == _pixels_by_rule(window[t], 32, 32), t


def test_spans_are_triangle_major_and_consecutive():
    window = _awkward_triangles(np.random.default_rng(3))
    spans = row_spans(Triangles.setup(window), 32, 32)
    assert (np.diff(spans.tri) >= 0).all()
    assert (spans.count > 0).all()
    assert (spans.first == np.cumsum(spans.count) - spans.count).all()


def test_degenerate_and_off_screen_triangles_have_no_spans():
    window = np.array([[[0, 0, 0, 1], [10, 10, 0, 1], [20, 20, 0, 1.0]],  # a line
                       [[40, 40, 0, 1], [50, 40, 0, 1], [40, 50, 0, 1.0]]])  # outside 32x32
    assert row_spans(Triangles.setup(window), 32, 32).total == 0


def test_a_triangle_of_one_depth_has_exactly_that_depth_everywhere():
    window = np.array([[[1.3, 0.7, 0.3, 0.5], [30.1, 2.2, 0.3, 0.25], [9.9, 28.4, 0.3, 2.0]]])
    tris = Triangles.setup(window)
    spans = row_spans(tris, 32, 32)
    planes = interpolation_planes(tris, spans.origin_x, spans.origin_y)
    assert planes.per_column[0, 0] == 0 and planes.per_row[0, 0] == 0
    assert planes.at_origin[0, 0] == 0.3


def test_planes_match_the_barycentric_rules_of_the_reference_rasterizer():
    rng = np.random.default_rng(11)
    window = _awkward_triangles(rng)[:60]
    tris = Triangles.setup(window)
    spans = row_spans(tris, 32, 32)
    planes = interpolation_planes(tris, spans.origin_x, spans.origin_y)
    for t in range(window.shape[0]):
        frags = rasterize_triangle(window[t], 32, 32)
        if frags is None or not frags.covered.any():
            continue
        x, y = frags.x[frags.covered], frags.y[frags.covered]
        tri = np.full(x.size, t)
        z, u1, u2, inv_w = planes.at(tri, x - spans.origin_x[t], y - spans.origin_y[t])
        assert np.allclose(z, frags.z[frags.covered], rtol=0, atol=1e-12)
        assert np.allclose(inv_w, frags.inv_w[frags.covered], rtol=1e-12)
        # Perspective-correct weights of the counter-clockwise corners 1 and 2.
        order = [0, 2, 1] if tris.swapped[t] else [0, 1, 2]
        weights = frags.weights[frags.covered][:, order]
        assert np.allclose(u1 / inv_w, weights[:, 1], atol=1e-12)
        assert np.allclose(u2 / inv_w, weights[:, 2], atol=1e-12)


def test_plane_values_do_not_depend_on_the_route_to_the_pixel():
    window = _awkward_triangles(np.random.default_rng(5))
    tris = Triangles.setup(window)
    spans = row_spans(tris, 32, 32)
    planes = interpolation_planes(tris, spans.origin_x, spans.origin_y)
    owner = spans.owners()
    k = np.arange(spans.total) - spans.first[owner]
    x, y, tri = spans.x0[owner] + k, spans.y[owner], spans.tri[owner]
    dx, dy = x - spans.origin_x[tri], y - spans.origin_y[tri]
    by_rows = planes.rows(spans.tri, spans.y - spans.origin_y[spans.tri])[:, owner] \
        + planes.per_column[:, tri] * dx.astype(float)
    assert np.array_equal(by_rows, planes.at(tri, dx, dy))
