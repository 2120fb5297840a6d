"""Primitive clipping and rasterization after OpenGL 2.1 §2.12-2.14 and §3.5.

* §2.12 clipping: the view volume is "-w_c <= x_c <= w_c, -w_c <= y_c <=
  w_c, -w_c <= z_c <= w_c"; user clip planes keep the points where "(p1 p2
  p3 p4) (x_e y_e z_e w_e)^T >= 0".  A polygon is clipped plane by plane;
  "attributes ... are interpolated" linearly in clip space at the new
  vertices (``t`` along each cut edge).
* §2.11 and §2.11.1: perspective division, then the viewport "x_w = (p_x/2)
  x_d + o_x", "z_w = ((f - n)/2) z_d + (n + f)/2".
* §3.5.1 "Basic Polygon Rasterization": "the sign of a ... a = 1/2 Σ x_w^i
  y_w^{i⊕1} - x_w^{i⊕1} y_w^i" gives the facing (counter-clockwise: front);
  the fragments produced are those whose centre (x + 1/2, y + 1/2) lies
  inside; for a centre exactly on an edge, this rasterizer uses the
  top-left rule so that of two polygons sharing an edge exactly one
  produces the fragment ("... the fragment must be produced ... by exactly
  one of the polygons").
* §3.5.1: attributes are interpolated "a = (Σ f_i a_i / w_i) / (Σ f_i / w_i)"
  with barycentric f_i of the window-space triangle (perspective-correct);
  depth is interpolated without the division ("z = Σ f_i z_i").

Fragments come in 2x2 quads for derivatives: every quad touching a triangle
is emitted whole, with ``covered`` false for its helper pixels.
"""

from __future__ import annotations

import numpy as np

from ..records import record

#: The six view-volume planes as (coefficients on (x, y, z, w)).
VIEW_VOLUME = np.array([[1, 0, 0, 1], [-1, 0, 0, 1], [0, 1, 0, 1],
                        [0, -1, 0, 1], [0, 0, 1, 1], [0, 0, -1, 1]], float)


def clip_polygon(vertices: np.ndarray, distances: np.ndarray) -> np.ndarray:
    """Sutherland-Hodgman: ``vertices`` (m, K) with per-vertex plane
    distances (m, P); keeps the parts where every distance >= 0 and returns
    the new vertices (with interpolated attributes)."""
    polygon = [(v, d) for v, d in zip(vertices, distances)]
    for plane in range(distances.shape[1]):
        if not polygon:
            break
        out = []
        for i, (v, d) in enumerate(polygon):
            nv, nd = polygon[(i + 1) % len(polygon)]
            inside, next_inside = d[plane] >= 0, nd[plane] >= 0
            if inside:
                out.append((v, d))
            if inside != next_inside:
                t = d[plane] / (d[plane] - nd[plane])
                out.append((v + t * (nv - v), d + t * (nd - d)))
        polygon = out
    if len(polygon) < 3:
        return np.zeros((0, vertices.shape[1]))
    return np.array([v for v, _ in polygon])


@record
class Viewport:
    x: int
    y: int
    width: int
    height: int
    near: float = 0.0
    far: float = 1.0

    def to_window(self, clip: np.ndarray) -> np.ndarray:
        """(m, 4) clip coordinates to (m, 4) window (x, y, z, 1/w_c)."""
        w = clip[:, 3]
        out = np.empty((clip.shape[0], 4))
        z = out[:, 2]
        for k, size, origin in ((0, self.width, self.x), (1, self.height, self.y)):
            column = out[:, k]  # ((x_c / w_c + 1) * width) / 2 + x, operation by operation
            np.divide(clip[:, k], w, out=column)
            column += 1
            column *= size
            column /= 2
            column += origin
        np.divide(clip[:, 2], w, out=z)
        z *= (self.far - self.near) / 2
        z += (self.near + self.far) / 2
        np.divide(1, w, out=out[:, 3])
        return out


def signed_area(window: np.ndarray) -> float:
    """§3.5.1's a: positive for counter-clockwise window-space vertices."""
    x, y = window[:, 0], window[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


@record
class Fragments:
    """The fragments of one triangle, in quad order."""

    x: np.ndarray  # int pixel column
    y: np.ndarray  # int pixel row
    weights: np.ndarray  # (M, 3) perspective-correct barycentric weights
    z: np.ndarray  # window depth
    inv_w: np.ndarray  # 1 / w_clip, interpolated (gl_FragCoord.w)
    covered: np.ndarray


def _edge_includes_zero(ax, ay, bx, by) -> bool:
    """Top-left rule for a counter-clockwise triangle in y-up window space:
    a left edge goes down (dy < 0); a top edge is horizontal going left."""
    dy, dx = by - ay, bx - ax
    return dy < 0 or (dy == 0 and dx < 0)


def rasterize_triangle(window: np.ndarray, width: int, height: int) -> Fragments | None:
    """The quads of fragments a triangle (3 window vertices) covers."""
    area = signed_area(window)
    if area == 0 or not np.all(np.isfinite(window)):
        return None
    order = [0, 1, 2] if area > 0 else [0, 2, 1]
    p = window[order]
    xmin = max(int(np.floor(p[:, 0].min() - 0.5)), 0)
    xmax = min(int(np.ceil(p[:, 0].max() + 0.5)), width - 1)
    ymin = max(int(np.floor(p[:, 1].min() - 0.5)), 0)
    ymax = min(int(np.ceil(p[:, 1].max() + 0.5)), height - 1)
    if xmin > xmax or ymin > ymax:
        return None
    xmin, ymin = xmin & ~1, ymin & ~1
    xs = np.arange(xmin, xmax + 1)
    ys = np.arange(ymin, ymax + 1)
    if xs.size % 2:
        xs = np.append(xs, xs[-1] + 1)
    if ys.size % 2:
        ys = np.append(ys, ys[-1] + 1)
    gx, gy = np.meshgrid(xs + 0.5, ys + 0.5)
    edges = []
    inside = np.ones(gx.shape, bool)
    for i in range(3):
        a, b = p[i], p[(i + 1) % 3]
        e = (b[0] - a[0]) * (gy - a[1]) - (b[1] - a[1]) * (gx - a[0])
        edges.append(e)
        if _edge_includes_zero(a[0], a[1], b[0], b[1]):
            inside &= e >= 0
        else:
            inside &= e > 0
    inside &= (gx < width) & (gy < height)
    # Quads: (2x2 blocks) that contain a covered pixel.
    qh, qw = gx.shape[0] // 2, gx.shape[1] // 2
    blocks = inside.reshape(qh, 2, qw, 2).any(axis=(1, 3))
    qy, qx = np.nonzero(blocks)
    if qy.size == 0:
        return None
    # Quad order: (x, y), (x+1, y), (x, y+1), (x+1, y+1).
    dy = np.array([0, 0, 1, 1])
    dx = np.array([0, 1, 0, 1])
    rows = (qy[:, None] * 2 + dy[None, :]).reshape(-1)
    cols = (qx[:, None] * 2 + dx[None, :]).reshape(-1)
    covered = inside[rows, cols]
    twice_area = abs(area) * 2
    # Edge i (from vertex i to i+1) is opposite vertex i+2.
    lam = np.zeros((rows.size, 3))
    for i in range(3):
        lam[:, (i + 2) % 3] = edges[i][rows, cols] / twice_area
    # Back to the caller's vertex order.
    bary = np.zeros_like(lam)
    for k, v in enumerate(order):
        bary[:, v] = lam[:, k]
    z = bary @ window[:, 2]
    inv_w = bary @ window[:, 3]
    weights = bary * window[None, :, 3] / np.where(inv_w == 0, 1, inv_w)[:, None]
    px = xs[cols]
    py = ys[rows]
    covered &= (px < width) & (py < height)
    return Fragments(px, py, weights, z, inv_w, covered)


# -- many triangles at once ----------------------------------------------------
#
# The set-up below follows exactly the rules of :func:`rasterize_triangle`
# (same edge functions, evaluated with the same floating-point operations,
# same top-left rule) for a whole batch of triangles; :mod:`.spans`
# rasterizes them.


def signed_areas(window: np.ndarray) -> np.ndarray:
    """:func:`signed_area` of (T, 3, >=2) window triangles: (T,)."""
    x, y = window[:, :, 0], window[:, :, 1]
    total = x[:, 0] * y[:, 1] - x[:, 1] * y[:, 0]
    total += x[:, 1] * y[:, 2] - x[:, 2] * y[:, 1]
    total += x[:, 2] * y[:, 0] - x[:, 0] * y[:, 2]
    total *= 0.5
    return total


@record
class Triangles:
    """Window-space triangles set up for rasterization: counter-clockwise
    corner order ``p`` and what maps it back to the caller's order."""

    window: np.ndarray  # (T, 3, 4) caller order
    p: np.ndarray  # (T, 3, 4) counter-clockwise
    swapped: np.ndarray  # (T,) bool: p is window[:, [0, 2, 1]]
    twice_area: np.ndarray  # (T,)
    valid: np.ndarray  # (T,) bool: non-degenerate and finite
    includes_zero: np.ndarray  # (T, 3) bool: edge i follows the top-left rule with >=
    edge_terms: np.ndarray  # (T, 3, 4): per edge a_x, a_y, b_x - a_x, b_y - a_y

    @classmethod
    def setup(cls, window: np.ndarray) -> "Triangles":
        window = np.asarray(window, np.float64)
        count = window.shape[0]
        with np.errstate(all="ignore"):
            area = signed_areas(window)
        finite = np.isfinite(window).reshape(count, -1)
        valid = (area != 0) & np.isfinite(area)
        for k in range(finite.shape[1]):
            valid &= finite[:, k]
        swapped = ~(area > 0)
        p = np.empty_like(window)
        p[:, 0] = window[:, 0]
        for corner, other in ((1, 2), (2, 1)):
            np.copyto(p[:, corner], window[:, corner])
            np.copyto(p[:, corner], window[:, other], where=swapped[:, None])
        terms = np.empty((count, 3, 4))
        for i in range(3):  # edge i from corner i to corner i + 1: a, then b - a
            j = (i + 1) % 3
            terms[:, i, 0], terms[:, i, 1] = p[:, i, 0], p[:, i, 1]
            np.subtract(p[:, j, 0], p[:, i, 0], out=terms[:, i, 2])
            np.subtract(p[:, j, 1], p[:, i, 1], out=terms[:, i, 3])
        dx, dy = terms[:, :, 2], terms[:, :, 3]
        includes_zero = (dy < 0) | ((dy == 0) & (dx < 0))
        return cls(window, p, swapped, np.abs(area) * 2, valid, includes_zero, terms)

    def subset(self, keep: np.ndarray) -> "Triangles":
        """The triangles ``keep`` (indices), set up as they were (without
        ``window``, which rasterization does not read)."""
        return Triangles(None, self.p[keep], self.swapped[keep], self.twice_area[keep],
                         self.valid[keep], self.includes_zero[keep], self.edge_terms[keep])

    def edges(self, tri: np.ndarray, gx: np.ndarray, gy: np.ndarray) -> list:
        """The three edge functions of triangles ``tri`` at points (gx, gy)."""
        out = []
        for i in range(3):
            ax, ay, ex, ey = (np.take(self.edge_terms[:, i, k], tri) for k in range(4))
            out.append(ex * (gy - ay) - ey * (gx - ax))
        return out

    def thresholds(self) -> np.ndarray:
        """(T, 3): edge i covers a point where its function is > this (0, or
        the negative number nearest 0 where the top-left rule includes 0)."""
        return np.where(self.includes_zero, _BELOW_ZERO, 0.0)

    def inside(self, tri: np.ndarray, edges: list) -> np.ndarray:
        limits = self.thresholds()
        keep = edges[0] > np.take(limits[:, 0], tri)
        for i in (1, 2):
            keep &= edges[i] > np.take(limits[:, i], tri)
        return keep


#: ``e > _BELOW_ZERO`` is ``e >= 0`` for every float (-0.0 included).
_BELOW_ZERO = -np.nextafter(0.0, 1.0)
