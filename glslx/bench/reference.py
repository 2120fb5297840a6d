"""The exact image: every shape ray-cast per pixel in float64 and lit with
its analytic normal.

For each pixel centre the eye-space ray from the near plane to the far
plane is found through the inverse projection and carried into each
shape's object space through the inverse model-view (an affine map keeps
the ray parameter, so one parameter orders hits of all shapes: the
nearest wins, as the depth test ``LESS`` would have it).

* square -- the plane z = 0, |x|, |y| <= size/2, normal <0,0,1>;
* sphere -- the quadratic |o + t d|^2 = r^2, normal p / r;
* torus -- the quartic (|p|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + y^2), solved
  per pixel as the eigenvalues of its companion matrix (batched), the
  smallest real root refined by Newton steps; normal p - R (x, y, 0)/|(x, y)|;
* teapot -- the 32 bicubic Bézier patches: a fine tessellation
  (:data:`TEAPOT_GRID` per patch, carrying the patch parameters (u, v)) is
  rasterised in float64 to find, per pixel, the patch and a first (u, v);
  Newton steps on P(u, v) = o + t d then put the point on the patch
  itself, and the normal is the patch's own dP/du x dP/dv there (GLUT's
  ``GL_AUTO_NORMAL``), oriented as :func:`glslx.verify.meshes.teapot`
  orients it.  Documented approximation: a pixel whose ray hits the
  patches within a tessellation cell of a silhouette may take the
  neighbouring patch; interior pixels are exact to float64 rounding.

Normals go to camera coordinates by the normal matrix ("the transpose of
the inverse" of the model-view's upper 3x3, the lecture); the lighting is
the method's :class:`~glslx.bench.methods.LightingModel` with the light's
position in camera coordinates and the view vector towards the eye at the
origin.  The colour is not quantised (it is the exact value; an RGBA8
render is at best 0.5/255 from it).  Row 0 is the bottom row, as the
framebuffers store it.
"""

from __future__ import annotations

import numpy as np

from ..records import record
from .methods import LAMBERT, LightingModel
from .shapes import BenchScene, Shape

TEAPOT_GRID = 24
NEWTON_STEPS = 6


@record
class Reference:
    rgb: np.ndarray  # (h, w, 3) float64 in [0, 1]
    mask: np.ndarray  # (h, w) bool: some surface covers the pixel
    position: np.ndarray  # (h, w, 3) camera coordinates (NaN where no surface)
    normal: np.ndarray  # (h, w, 3) unit camera-coordinate normals (NaN where none)
    shape_index: np.ndarray  # (h, w) index of the shape seen, -1 for background
    cosine: np.ndarray  # (h, w) unclamped Lambert cosine dot(L, N) (NaN where none)


def pixel_rays(scene: BenchScene):
    """Eye-space near and far points of every pixel centre: two (h*w, 3) arrays."""
    w, h = scene.width, scene.height
    projection = scene.base.camera.projection_matrix(w / h)
    inv = np.linalg.inv(projection)
    ys, xs = np.mgrid[0:h, 0:w]
    nx = (xs.ravel() + 0.5) * 2 / w - 1
    ny = (ys.ravel() + 0.5) * 2 / h - 1
    points = []
    for z in (-1.0, 1.0):
        ndc = np.stack([nx, ny, np.full(nx.shape, z), np.ones(nx.shape)], axis=1)
        eye = ndc @ inv.T
        points.append(eye[:, :3] / eye[:, 3:4])
    return points[0], points[1]


def _hit_sphere(o, d, radius):
    a = np.einsum("ij,ij->i", d, d)
    b = 2 * np.einsum("ij,ij->i", o, d)
    c = np.einsum("ij,ij->i", o, o) - radius ** 2
    disc = b * b - 4 * a * c
    t = np.full(len(o), np.inf)
    ok = disc >= 0
    sq = np.sqrt(np.where(ok, disc, 0))
    t0, t1 = (-b - sq) / (2 * a), (-b + sq) / (2 * a)
    t = np.where(ok & (t0 >= 0) & (t0 <= 1), t0, np.where(ok & (t0 < 0) & (t1 >= 0) & (t1 <= 1), t1, t))
    p = o + t[:, None] * d
    return t, p / radius


def _hit_square(o, d, size):
    h = size / 2
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -o[:, 2] / d[:, 2]
    p = o + np.nan_to_num(t)[:, None] * d
    ok = np.isfinite(t) & (t >= 0) & (t <= 1) & (np.abs(p[:, 0]) <= h) & (np.abs(p[:, 1]) <= h)
    return np.where(ok, t, np.inf), np.tile([0.0, 0.0, 1.0], (len(o), 1))


def _torus_f(p, R, r):
    s = np.einsum("ij,ij->i", p, p) + R * R - r * r
    return s * s - 4 * R * R * (p[:, 0] ** 2 + p[:, 1] ** 2)


def _hit_torus(o, d, inner, outer):
    R, r = outer, inner
    t = np.full(len(o), np.inf)
    length = np.linalg.norm(d, axis=1)
    u = d / length[:, None]
    # Only rays that meet the bounding sphere need the quartic.
    b = np.einsum("ij,ij->i", o, u)
    c = np.einsum("ij,ij->i", o, o) - (R + r) ** 2
    near = b * b - c >= 0
    idx = np.nonzero(near)[0]
    if idx.size:
        oo, uu = o[idx], u[idx]
        # |p|^2 = s^2 + 2 (o.u) s + |o|^2 (|u| = 1);  x^2 + y^2 = as^2 + bs + c
        ou = np.einsum("ij,ij->i", oo, uu)
        k = np.einsum("ij,ij->i", oo, oo) + R * R - r * r
        axy = uu[:, 0] ** 2 + uu[:, 1] ** 2
        bxy = 2 * (oo[:, 0] * uu[:, 0] + oo[:, 1] * uu[:, 1])
        cxy = oo[:, 0] ** 2 + oo[:, 1] ** 2
        # (s^2 + 2 ou s + k)^2 - 4 R^2 (axy s^2 + bxy s + cxy)
        c3 = 4 * ou
        c2 = 4 * ou * ou + 2 * k - 4 * R * R * axy
        c1 = 4 * ou * k - 4 * R * R * bxy
        c0 = k * k - 4 * R * R * cxy
        comp = np.zeros((idx.size, 4, 4))
        comp[:, 0, :] = -np.stack([c3, c2, c1, c0], axis=1)
        comp[:, 1, 0] = comp[:, 2, 1] = comp[:, 3, 2] = 1
        roots = np.linalg.eigvals(comp)
        real = np.abs(roots.imag) < 1e-6 * (1 + np.abs(roots.real))
        cand = np.where(real & (roots.real >= 0), roots.real, np.inf)
        s = cand.min(axis=1)
        hit = np.isfinite(s)
        for _ in range(NEWTON_STEPS):  # refine on f(s) with its derivative
            s_ = np.where(hit, s, 0)
            f = (((s_ + c3) * s_ + c2) * s_ + c1) * s_ + c0
            df = ((4 * s_ + 3 * c3) * s_ + 2 * c2) * s_ + c1
            step = np.where(hit & (df != 0), f / np.where(df == 0, 1, df), 0)
            s = s - step
        tt = s / length[idx]
        ok = hit & (tt >= 0) & (tt <= 1)
        t[idx[ok]] = tt[ok]
    p = o + np.where(np.isfinite(t), t, 0)[:, None] * d
    ring = np.sqrt(p[:, 0] ** 2 + p[:, 1] ** 2)
    ring = np.where(ring == 0, 1, ring)
    centre = np.stack([R * p[:, 0] / ring, R * p[:, 1] / ring, np.zeros(len(p))], axis=1)
    return t, p - centre


# -- the teapot -----------------------------------------------------------------

def _teapot_frame(size: float) -> np.ndarray:
    """GLUT's transform of the patch data: rotate 270° about x, scale size/2,
    after translating by (0, 0, -1.5) (:func:`glslx.verify.meshes.teapot`)."""
    m = np.eye(4)
    m[:3, :3] = np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]], float) * (0.5 * size)
    t = np.eye(4)
    t[2, 3] = -1.5
    return m @ t


def _patch_eval(patch, u, v):
    """Points and partial derivatives of one bicubic patch at (u, v) arrays."""
    from ..verify.meshes import bernstein

    bu, dbu = bernstein(u)
    bv, dbv = bernstein(v)
    p = np.einsum("ni,nj,ijk->nk", bu, bv, patch)
    pu = np.einsum("ni,nj,ijk->nk", dbu, bv, patch)
    pv = np.einsum("ni,nj,ijk->nk", bu, dbv, patch)
    return p, pu, pv


def _teapot_orientation(patches) -> float:
    """+1 or -1: the sign :func:`glslx.verify.meshes.teapot` gives the normals
    (outward from the centroid on average)."""
    t = np.linspace(0, 1, 9)
    uu, vv = (a.ravel() for a in np.meshgrid(t, t, indexing="ij"))
    ps, ns = [], []
    for patch in patches:
        p, pu, pv = _patch_eval(patch, uu, vv)
        n = np.cross(pu, pv)
        ps.append(p)
        ns.append(n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12))
    p, n = np.concatenate(ps), np.concatenate(ns)
    return 1.0 if np.mean(np.einsum("ij,ij->i", n, p - p.mean(axis=0))) >= 0 else -1.0


def _teapot_candidates(patches, to_window, width, height, grid=TEAPOT_GRID):
    """Rasterise the fine tessellation: per pixel the nearest (patch, u, v)."""
    t = np.linspace(0, 1, grid + 1)
    uu, vv = (a.ravel() for a in np.meshgrid(t, t, indexing="ij"))
    cells = np.array([(i * (grid + 1) + j, i * (grid + 1) + j + 1, (i + 1) * (grid + 1) + j + 1,
                       (i + 1) * (grid + 1) + j) for i in range(grid) for j in range(grid)])
    tri_local = np.concatenate([cells[:, [0, 1, 2]], cells[:, [0, 2, 3]]])
    verts, params, tris = [], [], []
    for k, patch in enumerate(patches):
        p, _, _ = _patch_eval(patch, uu, vv)
        verts.append(p)
        params.append(np.stack([np.full(uu.size, k), uu, vv], axis=1))
        tris.append(tri_local + k * uu.size)
    verts, params, tris = np.concatenate(verts), np.concatenate(params), np.concatenate(tris)
    win = to_window(verts)  # (n, 3): x, y in pixels, z depth
    a, b, c = win[tris[:, 0]], win[tris[:, 1]], win[tris[:, 2]]
    area = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
    keep = np.abs(area) > 1e-12
    a, b, c, tris, area = a[keep], b[keep], c[keep], tris[keep], area[keep]
    lo = np.floor(np.minimum(np.minimum(a, b), c)[:, :2] - 0.5).astype(int)
    hi = np.ceil(np.maximum(np.maximum(a, b), c)[:, :2] - 0.5).astype(int)
    span = int(min(np.max(hi - lo) + 1, 64)) if len(lo) else 0
    best = np.full(width * height, np.inf)
    best_param = np.zeros((width * height, 3))
    for dx in range(span):
        for dy in range(span):
            px, py = lo[:, 0] + dx, lo[:, 1] + dy
            valid = (px <= hi[:, 0]) & (py <= hi[:, 1]) & (px >= 0) & (py >= 0) & (px < width) & (py < height)
            if not valid.any():
                continue
            cx, cy = px + 0.5, py + 0.5
            w0 = ((b[:, 0] - cx) * (c[:, 1] - cy) - (c[:, 0] - cx) * (b[:, 1] - cy)) / area
            w1 = ((c[:, 0] - cx) * (a[:, 1] - cy) - (a[:, 0] - cx) * (c[:, 1] - cy)) / area
            w2 = 1 - w0 - w1
            inside = valid & (w0 >= -1e-9) & (w1 >= -1e-9) & (w2 >= -1e-9)
            if not inside.any():
                continue
            z = w0 * a[:, 2] + w1 * b[:, 2] + w2 * c[:, 2]
            sel = np.nonzero(inside)[0]
            pix = py[sel] * width + px[sel]
            order = np.lexsort((z[sel], pix))
            pix_s, sel_s = pix[order], sel[order]
            first = np.ones(len(pix_s), bool)
            first[1:] = pix_s[1:] != pix_s[:-1]
            pix_f, sel_f = pix_s[first], sel_s[first]
            better = z[sel_f] < best[pix_f]
            pix_f, sel_f = pix_f[better], sel_f[better]
            best[pix_f] = z[sel_f]
            wts = np.stack([w0[sel_f], w1[sel_f], w2[sel_f]], axis=1)
            pr = params[tris[sel_f]]  # (m, 3 corners, 3)
            best_param[pix_f] = np.einsum("mc,mck->mk", wts, pr)
            best_param[pix_f, 0] = pr[:, 0, 0]
    return best, best_param


def _hit_teapot(shape: Shape, o, d, mv_total, projection, width, height):
    from ..verify.meshes import teapot_patches

    patches = teapot_patches()
    sign = _teapot_orientation(patches)
    full = projection @ mv_total

    def to_window(points):
        clip = np.concatenate([points, np.ones((len(points), 1))], axis=1) @ full.T
        ndc = clip[:, :3] / clip[:, 3:4]
        return np.stack([(ndc[:, 0] + 1) * width / 2, (ndc[:, 1] + 1) * height / 2, ndc[:, 2]], axis=1)

    depth, param = _teapot_candidates(patches, to_window, width, height)
    t = np.full(len(o), np.inf)
    normal = np.zeros((len(o), 3))
    idx = np.nonzero(np.isfinite(depth))[0]
    if not idx.size:
        return t, normal
    k = param[idx, 0].astype(int)
    u, v = param[idx, 1].copy(), param[idx, 2].copy()
    oo, dd = o[idx], d[idx]
    stack = np.stack(patches)  # (32, 4, 4, 3)
    from ..verify.meshes import bernstein

    def evaluate(u, v):
        bu, dbu = bernstein(u)
        bv, dbv = bernstein(v)
        cp = stack[k]
        p = np.einsum("ni,nj,nijk->nk", bu, bv, cp)
        pu = np.einsum("ni,nj,nijk->nk", dbu, bv, cp)
        pv = np.einsum("ni,nj,nijk->nk", bu, dbv, cp)
        return p, pu, pv

    p, _, _ = evaluate(u, v)
    tt = np.einsum("ij,ij->i", p - oo, dd) / np.einsum("ij,ij->i", dd, dd)
    for _ in range(NEWTON_STEPS):
        p, pu, pv = evaluate(u, v)
        f = p - oo - tt[:, None] * dd
        jac = np.stack([pu, pv, -dd], axis=2)
        ok = np.abs(np.linalg.det(jac)) > 1e-14
        step = np.zeros((len(u), 3))
        step[ok] = np.linalg.solve(jac[ok], f[ok][:, :, None])[:, :, 0]
        u = np.clip(u - step[:, 0], 0, 1)
        v = np.clip(v - step[:, 1], 0, 1)
        tt = tt - step[:, 2]
    eps = 1e-3
    _, pu, pv = evaluate(u, v)
    n = np.cross(pu, pv)
    bad = np.linalg.norm(n, axis=1) < 1e-6
    if bad.any():  # the lid's knob and the bottom's centre: just inside the patch
        _, pu2, pv2 = evaluate(np.clip(u, eps, 1 - eps), np.clip(v, eps, 1 - eps))
        n[bad] = np.cross(pu2, pv2)[bad]
    t[idx] = tt
    normal[idx] = sign * n
    return t, normal


# -- the image -------------------------------------------------------------------

def shade(model: LightingModel, color, position, normal, light_position, light_specular=(1, 1, 1)):
    """RGB of ``model`` at camera-coordinate points with unit normals; and
    the unclamped Lambert cosine."""
    lightdir = np.asarray(light_position[:3], float) - position
    lightdir /= np.linalg.norm(lightdir, axis=-1, keepdims=True)
    cos = np.einsum("...i,...i->...", lightdir, normal)
    lamb = np.maximum(0.0, cos)
    rgb = np.asarray(color[:3], float) * (model.ambient + model.diffuse * lamb)[..., None]
    if model.specular:
        view = -position / np.linalg.norm(position, axis=-1, keepdims=True)
        half = lightdir + view
        half /= np.linalg.norm(half, axis=-1, keepdims=True)
        with np.errstate(invalid="ignore", divide="ignore"):
            spec = np.where(lamb > 0, np.maximum(0.0, np.einsum("...i,...i->...", normal, half)) ** model.shininess, 0)
        rgb = rgb + model.specular * spec[..., None] * np.asarray(light_specular[:3], float)
    return np.clip(rgb, 0, 1), cos


def render_reference(scene: BenchScene, model: LightingModel = LAMBERT) -> Reference:
    """The exact image of ``scene`` lit by ``model``."""
    w, h = scene.width, scene.height
    near, far = pixel_rays(scene)
    view = scene.base.camera.view_matrix()
    projection = scene.base.camera.projection_matrix(w / h)
    n = w * h
    best_t = np.full(n, np.inf)
    best_pos = np.full((n, 3), np.nan)
    best_normal = np.full((n, 3), np.nan)
    which = np.full(n, -1)
    for i, shape in enumerate(scene.shapes):
        offset = np.eye(4)
        offset[:3, 3] = shape.offset  # the vertex data sits at the offset
        frame = _teapot_frame(shape.params.get("size", 1.0)) if shape.kind == "teapot" else np.eye(4)
        mv_total = view @ shape.model @ offset @ frame
        inv = np.linalg.inv(mv_total)
        o = near @ inv[:3, :3].T + inv[:3, 3]
        d = (far - near) @ inv[:3, :3].T
        if shape.kind == "sphere":
            t, nobj = _hit_sphere(o, d, shape.params.get("radius", 1.0))
        elif shape.kind == "square":
            t, nobj = _hit_square(o, d, shape.params.get("size", 2.0))
        elif shape.kind == "torus":
            t, nobj = _hit_torus(o, d, shape.params.get("inner", 0.25), shape.params.get("outer", 0.75))
        elif shape.kind == "teapot":
            t, nobj = _hit_teapot(shape, o, d, mv_total, projection, w, h)
        else:
            raise ValueError(f"no analytic shape {shape.kind!r}")
        closer = t < best_t
        if not closer.any():
            continue
        best_t[closer] = t[closer]
        best_pos[closer] = near[closer] + t[closer, None] * (far - near)[closer]
        normal_matrix = np.linalg.inv(mv_total[:3, :3]).T
        ne = nobj[closer] @ normal_matrix.T
        best_normal[closer] = ne / np.linalg.norm(ne, axis=1, keepdims=True)
        which[closer] = i
    mask = which >= 0
    rgb = np.tile(np.asarray(scene.base.background[:3], float), (n, 1))
    cosine = np.full(n, np.nan)
    light = scene.base.light
    for i, shape in enumerate(scene.shapes):
        sel = which == i
        if sel.any():
            rgb[sel], cosine[sel] = shade(model, shape.color, best_pos[sel], best_normal[sel],
                                          light.position, light.specular)
    return Reference(rgb.reshape(h, w, 3), mask.reshape(h, w), best_pos.reshape(h, w, 3),
                     best_normal.reshape(h, w, 3), which.reshape(h, w), cosine.reshape(h, w))
