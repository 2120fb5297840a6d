"""Scanline spans and plane equations of many triangles at once.

The rasterizer proper (:mod:`.raster`) decides coverage per pixel centre
with the edge functions ``e = (b_x - a_x)(g_y - a_y) - (b_y - a_y)(g_x -
a_x)`` and the top-left rule.  Evaluated in floating point, ``e`` is still
monotone along a row of pixel centres (every rounding step is), so the
centres a triangle covers in one row form one run of columns, a *span*.
:func:`row_spans` finds each span's two ends by testing the exact edge
functions only at the three columns around the edge's crossing point, so
that the covered pixels come out exactly as a test of every centre would
give them, without evaluating anything per pixel.

Everything interpolated across a triangle in window space (depth, and the
barycentrics weighted by 1 / w_c for perspective-correct attributes,
OpenGL 2.1 §3.5.1) is an affine function of the pixel position:
:class:`Planes` holds per triangle its value at the centre of the
triangle's bounding-box corner pixel and its steps per column and per row,
and :meth:`Planes.at` evaluates it at any pixel, always with the same
floating-point operations, so that a fragment gets the same depth whichever
route produced it.
"""

from __future__ import annotations

import numpy as np

from ..records import record
from .raster import Triangles


def _ranges(starts: np.ndarray, counts: np.ndarray):
    """(owner, value) for every value of the ranges starts[i] .. starts[i] + counts[i] - 1."""
    counts = np.maximum(counts, 0)
    total = int(counts.sum())
    owner = np.repeat(np.arange(counts.size), counts)
    first = np.cumsum(counts) - counts
    value = np.arange(total) - np.repeat(first - starts, counts)
    return owner, value


@record
class Spans:
    """The covered pixel runs of a draw's triangles, one per (triangle, row),
    triangle-major and bottom-up, only the non-empty ones."""

    tri: np.ndarray  # (R,) triangle index
    y: np.ndarray  # (R,) pixel row
    x0: np.ndarray  # (R,) first covered column
    count: np.ndarray  # (R,) covered pixels
    first: np.ndarray  # (R,) index of the span's first fragment among all fragments
    origin_x: np.ndarray  # (T,) the column the triangle's planes are anchored at
    origin_y: np.ndarray  # (T,) the row the triangle's planes are anchored at

    @property
    def total(self) -> int:
        return int(self.first[-1] + self.count[-1]) if self.count.size else 0

    def owners(self) -> np.ndarray:
        """(F,) the span of every fragment."""
        return np.repeat(np.arange(self.count.size), self.count)


def _extents(p: np.ndarray):
    """Least and greatest x and y of each triangle's corners."""
    x, y = p[:, :, 0], p[:, :, 1]
    return (np.minimum(np.minimum(x[:, 0], x[:, 1]), x[:, 2]), np.maximum(np.maximum(x[:, 0], x[:, 1]), x[:, 2]),
            np.minimum(np.minimum(y[:, 0], y[:, 1]), y[:, 2]), np.maximum(np.maximum(y[:, 0], y[:, 1]), y[:, 2]))


def _bounding_boxes(p: np.ndarray, width: int, height: int):
    """Pixel bounds of each triangle (centres within half a pixel), clamped
    to the window, and the rows whose centres lie between its least and
    greatest y (the rows that can hold its fragments)."""
    x_lo, x_hi, y_lo, y_hi = _extents(p)
    with np.errstate(all="ignore"):
        xmin = np.maximum(np.floor(x_lo - 0.5), 0)
        xmax = np.minimum(np.ceil(x_hi + 0.5), width - 1)
        ymin = np.maximum(np.floor(y_lo - 0.5), 0)
        ymax = np.minimum(np.ceil(y_hi + 0.5), height - 1)
        first_row = np.maximum(np.ceil(y_lo - 0.5), 0)
        last_row = np.minimum(np.floor(y_hi - 0.5), height - 1)
        has_column = np.maximum(np.ceil(x_lo - 0.5), 0) <= np.minimum(np.floor(x_hi - 0.5), width - 1)
    return xmin, xmax, ymin, ymax, first_row, last_row, has_column


def may_cover(window: np.ndarray, width: int, height: int) -> np.ndarray:
    """(T,) bool: the window triangles (T, 3, >=2) whose extent holds a
    pixel centre of the window (the others produce no fragment)."""
    x_lo, x_hi, y_lo, y_hi = _extents(window)
    with np.errstate(all="ignore"):
        rows = np.maximum(np.ceil(y_lo - 0.5), 0) <= np.minimum(np.floor(y_hi - 0.5), height - 1)
        columns = np.maximum(np.ceil(x_lo - 0.5), 0) <= np.minimum(np.floor(x_hi - 0.5), width - 1)
    return rows & columns


#: Rows of triangles set up at once by :func:`row_spans` (about 0.3 KiB
#: each), so the memory of a draw's set-up stays bounded at any size.
ROWS_AT_ONCE = 1 << 17


def row_spans(tris: Triangles, width: int, height: int) -> Spans:
    """The spans of every valid triangle (pixel centres inside by the edge
    functions and the top-left rule, as :func:`~.raster.rasterize_triangle`
    decides them).

    Per row and edge, the crossing column c (where the edge's line passes the
    row's centre line, less half a pixel) is within far less than half a pixel
    of where the exact test changes: the exact test at the column nearest to c
    tells on which side of it the inside ends (e_y > 0: e falls along the row)
    or starts (e_y < 0: e rises); where e_y = 0, e is one value along the row."""
    count_t = tris.p.shape[0]
    origin_x = np.zeros(count_t, np.int64)
    origin_y = np.zeros(count_t, np.int64)
    idx = np.nonzero(tris.valid)[0]
    xmin, xmax, ymin, ymax, first_row, last_row, has_column = _bounding_boxes(tris.p[idx], width, height)
    ok = (xmin <= xmax) & (first_row <= last_row) & has_column
    idx, xmin, xmax, ymin, first_row, last_row = (a[ok] for a in (idx, xmin, xmax, ymin, first_row, last_row))
    origin_x[idx], origin_y[idx] = xmin, ymin
    rows_of = (last_row - first_row + 1).astype(np.int64)
    # Triangles in draw order, cut where the rows set up at once would pass ROWS_AT_ONCE.
    ends = np.cumsum(rows_of)
    cuts = np.searchsorted(ends, np.arange(1, int(ends[-1]) // ROWS_AT_ONCE + 1) * ROWS_AT_ONCE, "right") \
        if ends.size else np.zeros(0, np.int64)
    bounds = np.unique(np.concatenate([[0], cuts, [idx.size]]))
    parts = [_chunk_spans(tris, idx[a:b], xmin[a:b], xmax[a:b], first_row[a:b], rows_of[a:b])
             for a, b in zip(bounds[:-1], bounds[1:]) if b > a]
    if not parts:
        parts = [(np.zeros(0, np.int64),) * 4]
    tri, y, x0, count = (np.concatenate(columns) for columns in zip(*parts))
    first = np.cumsum(count) - count
    return Spans(tri, y, x0, count, first, origin_x, origin_y)


def _chunk_spans(tris: Triangles, idx, xmin, xmax, first_row, rows_of):
    """(tri, y, x0, count) of the non-empty spans of triangles ``idx`` (boxes given)."""
    row_owner, row_y = _ranges(first_row.astype(np.int64), rows_of)
    row_tri = idx[row_owner]
    # Per row (rows are grouped by triangle): a_x, a_y, b_x - a_x, b_y - a_y and the limit, edge-major.
    table = np.concatenate([tris.edge_terms[idx].transpose(2, 1, 0).reshape(12, -1),
                            tris.thresholds()[idx].T, [xmin, xmax]])
    ax, ay, ex, ey, limit, (lo, hi) = np.split(np.repeat(table, rows_of, axis=1), [3, 6, 9, 12, 15])
    row_term = ex * ((row_y + 0.5) - ay)
    upper, lower = ey > 0, ey < 0
    with np.errstate(all="ignore"):
        # Clamped to the box (an edge near horizontal crosses far away; NaN where e_y = 0).
        crossing = ax + row_term / ey
        crossing -= 0.5
        np.fmax(crossing, lo - 3, out=crossing)
        np.fmin(crossing, hi + 3, out=crossing)
    nearest = np.rint(crossing, out=crossing)
    gx = nearest + 0.5
    passes = (row_term - ey * (gx - ax)) > limit
    ends = np.where(upper, nearest - 1 + passes, hi).min(axis=0)
    starts = np.where(lower, nearest + 1 - passes, lo).max(axis=0)
    flat_out = (~(upper | lower) & ~passes).any(axis=0)
    x0 = np.maximum(starts, lo)
    count = np.minimum(ends, hi) - x0 + 1
    keep = (count > 0) & ~flat_out
    return row_tri[keep], row_y[keep], x0[keep].astype(np.int64), count[keep].astype(np.int64)


@record
class Planes:
    """Affine functions of the pixel position per triangle, component-major:
    ``value = (at_origin + per_row * dy) + per_column * dx`` at the pixel
    (origin_x + dx, origin_y + dy) of the triangle."""

    at_origin: np.ndarray  # (Q, T)
    per_column: np.ndarray  # (Q, T)
    per_row: np.ndarray  # (Q, T)

    def rows(self, tri: np.ndarray, dy: np.ndarray) -> np.ndarray:
        """(Q, R): the part of the values that is fixed along a row."""
        return per_point(self.at_origin, tri) + per_point(self.per_row, tri) * dy

    def at(self, tri: np.ndarray, dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
        """(Q, M): the values at pixels given by triangle and offsets from its origin."""
        return self.rows(tri, dy) + per_point(self.per_column, tri) * dx


def per_point(table: np.ndarray, tri: np.ndarray) -> np.ndarray:
    """(Q, M): the columns ``tri`` of a per-triangle (Q, T) table (a repeat
    where ``tri`` is non-decreasing, as spans and quads come)."""
    if tri.size > 1 and (tri[1:] >= tri[:-1]).all():
        counts = np.diff(np.searchsorted(tri, np.arange(table.shape[1] + 1)))
        return np.repeat(table, counts, axis=1)
    return np.take(table, tri, axis=1)


def interpolation_planes(tris: Triangles, origin_x: np.ndarray, origin_y: np.ndarray) -> Planes:
    """Per triangle: window depth z, the perspective numerators u_1, u_2 of
    counter-clockwise corners 1 and 2 (u_i = f_i / w_i, f_i the window-space
    barycentrics) and their sum over the three corners, the interpolated
    1 / w_c; the perspective-correct weight of corner i is u_i / sum(u).

    Depth is z_0 + f_1 (z_1 - z_0) + f_2 (z_2 - z_0), so a triangle of one
    depth has exactly that depth everywhere."""
    p = tris.p
    area = np.where(tris.valid, tris.twice_area, 1.0)
    ax, ay, ex, ey = (tris.edge_terms[:, :, k].T for k in range(4))  # (3, T) per edge
    gx, gy = origin_x + 0.5, origin_y + 0.5
    with np.errstate(all="ignore"):
        # Edge i (from corner i to i + 1) is opposite corner i + 2: f_{i+2} = e_i / area.
        e = ex * (gy - ay) - ey * (gx - ax)
        order = [1, 2, 0]
        lam = e[order] / area
        lam_x = -ey[order] / area
        lam_y = ex[order] / area
        z = p[:, :, 2].T
        dz1, dz2 = z[1] - z[0], z[2] - z[0]
        w = p[:, :, 3].T

        def quantities(lam, z_start):
            u = lam * w
            return np.stack([z_start + lam[1] * dz1 + lam[2] * dz2, u[1], u[2], u[0] + u[1] + u[2]])

        at_origin = quantities(lam, z[0])
        per_column = quantities(lam_x, 0.0)
        per_row = quantities(lam_y, 0.0)
    return Planes(at_origin, per_column, per_row)
