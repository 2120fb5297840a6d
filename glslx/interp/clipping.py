"""Clipping, the viewport transformation and facing for all triangles of a
draw at once (OpenGL 2.1 §2.12, §2.11, §3.5.1).

* §2.12: "primitives ... are clipped to the clip volume"
  (``-w_c <= x_c, y_c, z_c <= w_c``) and to the enabled client-defined
  half-spaces; "clipping a polygon may ... produce a polygon with more
  vertices", and a new vertex's "attributes ... are interpolated"
  linearly along the cut edge.  Every triangle that crosses a plane is
  clipped by Sutherland-Hodgman, plane by plane, and every such polygon of
  the draw is clipped in the same array operation; the results are those of
  :func:`~.raster.clip_polygon` applied to each triangle, bit for bit (the
  same floating-point operations in the same order).
* A clipped polygon is drawn as the fan (0, k, k + 1) of its vertices, in
  place of its triangle, so the draw order of the fragments stays the order
  of the triangles; it faces the way its whole polygon's signed area says
  (§3.5.1 "a = 1/2 Σ x_w^i y_w^{i⊕1} - x_w^{i⊕1} y_w^i").
"""

from __future__ import annotations

import numpy as np

from .raster import Viewport, signed_areas


def clip_polygons(vertices: np.ndarray, distances: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Sutherland-Hodgman for N polygons at once: ``vertices`` (N, 3, C)
    and their plane distances (N, 3, P); the parts where every distance is
    >= 0 as (N, M, C) vertices and (N,) vertex counts (0 where fewer than 3
    are left).  Slots beyond a polygon's count hold no vertex."""
    poly = np.asarray(vertices, np.float64)
    dist = np.asarray(distances, np.float64)
    n = poly.shape[0]
    count = np.full(n, poly.shape[1], np.int64)
    rows = np.arange(n)[:, None]
    for plane in range(dist.shape[2]):
        m = poly.shape[1]
        if n == 0 or m == 0:
            break
        slot = np.arange(m)[None, :]
        valid = slot < count[:, None]
        following = np.where(slot + 1 < count[:, None], slot + 1, 0)  # (i + 1) mod count
        next_poly, next_dist = poly[rows, following], dist[rows, following]
        d, nd = dist[:, :, plane], next_dist[:, :, plane]
        inside, next_inside = d >= 0, nd >= 0
        keep = valid & inside
        cut = valid & (inside != next_inside)
        with np.errstate(all="ignore"):
            t = (d / (d - nd))[:, :, None]
            cut_poly = poly + t * (next_poly - poly)
            cut_dist = dist + t * (next_dist - dist)
        # Per input slot: its vertex (if inside), then the cut point (if the edge crosses).
        emit = np.stack([keep, cut], axis=2).reshape(n, 2 * m)
        new_count = emit.sum(axis=1)
        width = int(new_count.max(initial=0))
        position = np.cumsum(emit, axis=1) - 1
        owner, source = np.nonzero(emit)
        target = position[owner, source]
        out_poly = np.zeros((n, width, poly.shape[2]))
        out_dist = np.zeros((n, width, dist.shape[2]))
        candidates = np.stack([poly, cut_poly], axis=2).reshape(n, 2 * m, -1)
        candidate_dist = np.stack([dist, cut_dist], axis=2).reshape(n, 2 * m, -1)
        out_poly[owner, target] = candidates[owner, source]
        out_dist[owner, target] = candidate_dist[owner, source]
        poly, dist, count = out_poly, out_dist, new_count
    count = np.where(count < 3, 0, count)
    return poly, count


def polygon_areas(window: np.ndarray, count: np.ndarray) -> np.ndarray:
    """:func:`~.raster.signed_area` of N window polygons ((N, M, >=2), the
    first ``count`` vertices of each): (N,).  The terms are summed as
    ``numpy.sum`` sums a row of that length (in order below 8 terms, in 8
    running sums from 8 on), so the result is the one-polygon function's."""
    out = np.zeros(window.shape[0])
    for m in np.unique(count):
        if m < 3:
            continue
        sel = np.nonzero(count == m)[0]
        x, y = window[sel, :m, 0], window[sel, :m, 1]
        terms = x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y
        if m < 8:
            total = terms[:, 0].copy()
            for i in range(1, m):
                total += terms[:, i]
        else:
            r = terms[:, :8].copy()
            i = 8
            while i < m - m % 8:
                r += terms[:, i:i + 8]
                i += 8
            total = ((r[:, 0] + r[:, 1]) + (r[:, 2] + r[:, 3])) + ((r[:, 4] + r[:, 5]) + (r[:, 6] + r[:, 7]))
            for k in range(i, m):
                total += terms[:, k]
        out[sel] = 0.5 * total
    return out


def view_volume_distances(position: np.ndarray) -> np.ndarray:
    """(n, 6) distances of clip positions (n, 4) to the view-volume planes
    of :data:`~.raster.VIEW_VOLUME` (w + x, w - x, w + y, w - y, w + z, w - z;
    >= 0 inside), each one addition, as the plane equations give it."""
    x, y, z, w = (position[:, k] for k in range(4))
    out = np.empty((position.shape[0], 6))
    for k, c in enumerate((x, y, z)):
        np.add(c, w, out=out[:, 2 * k])
        np.subtract(w, c, out=out[:, 2 * k + 1])
    return out


def corner_rows(vertex_data: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """(T, 3, C): the rows of ``vertex_data`` at the (T, 3) ``corners``; a
    view where the corners are the vertices in order (``TRIANGLES``)."""
    t = corners.shape[0]
    if t and corners[0, 0] == 0 and np.array_equal(corners.reshape(-1), np.arange(3 * t)):
        return vertex_data[:3 * t].reshape(t, 3, -1)
    return np.take(vertex_data, corners, axis=0)


def _inside_all(distances: np.ndarray) -> np.ndarray:
    """(n,) bool: every column of the (n, P) distances >= 0."""
    inside = distances[:, 0] >= 0
    for k in range(1, distances.shape[1]):
        inside &= distances[:, k] >= 0
    return inside


def clip_to_window(data: np.ndarray, corners: np.ndarray, distances: np.ndarray, viewport: Viewport):
    """The window-space triangles of a draw: ``data`` (T, 3, 4 + K) clip
    position and attributes per corner, ``corners`` (T, 3) their vertices,
    ``distances`` (n, P) of the vertices to the clipping planes.  Returns
    (window (T', 3, 4), attributes (T', 3, K), front (T',) bool): a triangle
    inside every plane as it is, a crossing one as the fan of its clipped
    polygon, in the triangles' order."""
    inside = np.take(_inside_all(distances), corners)
    inside = inside[:, 0] & inside[:, 1] & inside[:, 2]
    with np.errstate(all="ignore"):
        # Every triangle as it is (used for those inside every plane).
        window = viewport.to_window(data[:, :, :4].reshape(-1, 4)).reshape(-1, 3, 4)
        front = signed_areas(window) > 0
        if inside.all():
            return window, data[:, :, 4:], front
        crossing = np.nonzero(~inside)[0]
        poly, count = clip_polygons(data[crossing], np.take(distances, corners[crossing], axis=0))
        slots = np.arange(poly.shape[1])[None, :] < count[:, None]
        poly_window = np.zeros(poly.shape[:2] + (4,))
        poly_window[slots] = viewport.to_window(poly[slots][:, :4])
        poly_front = polygon_areas(poly_window, count) > 0
    # Triangles out per input triangle: 1, or the fan of its clipped polygon in its place.
    fans = np.maximum(count - 2, 0)
    per_triangle = np.ones(data.shape[0], np.int64)
    per_triangle[crossing] = fans
    start = np.cumsum(per_triangle) - per_triangle
    source = np.repeat(np.arange(data.shape[0]), per_triangle)
    window = np.take(window, source, axis=0)
    attrs = np.take(np.ascontiguousarray(data), source, axis=0)[:, :, 4:]
    front = np.take(front, source)
    owner = np.repeat(np.arange(crossing.size), fans)
    k = np.arange(owner.size) - np.repeat(np.cumsum(fans) - fans, fans) + 1  # fan triangle (0, k, k + 1)
    at = start[crossing][owner] + k - 1
    corners = np.stack([np.zeros_like(k), k, k + 1], axis=1)
    window[at] = poly_window[owner[:, None], corners]
    attrs[at] = poly[owner[:, None], corners, 4:]
    front[at] = poly_front[owner]
    return window, attrs, front
