"""Texture sampling after the OpenGL 2.1 specification, §3.8.

A :class:`Texture` holds its image levels as float RGBA arrays
``(depth, height, width, 4)`` (1D and 2D textures have size-1 axes), or six
faces of those for a cube map.  Sampling follows:

* §3.8.7 wrap modes: ``REPEAT`` uses "the fractional part of the texture
  coordinate", ``CLAMP_TO_EDGE`` clamps to [1/2N, 1 - 1/2N],
  ``MIRRORED_REPEAT`` mirrors every other repetition, ``CLAMP_TO_BORDER``
  reads the border colour outside [0, 1], and ``CLAMP`` clamps to [0, 1]
  (linear filtering then mixes in the border colour at the edges);
* §3.8.8 minification: "λ(x, y) = log2[ρ(x, y)]" with ρ the larger of the
  two screen-space scale factors; "If λ(x, y) is less than or equal to the
  constant c ... the texture is said to be magnified; if it is greater, the
  texture is minified" (c = 0 here); ``NEAREST`` takes "the texel ... that
  is nearest (in Manhattan distance) to that specified by (s, t, r)",
  ``LINEAR`` a weighted average of the 2x2 (2x2x2) block around it;
  ``*_MIPMAP_NEAREST`` takes level "d = ceil(λ + 1/2) - 1" clamped, and
  ``*_MIPMAP_LINEAR`` mixes the levels ``floor(λ)`` and ``floor(λ) + 1``;
* §3.8.15 depth textures: with ``TEXTURE_COMPARE_MODE = COMPARE_R_TO_TEXTURE``
  the result is 1 where "r <= D_t" (``LEQUAL``), 0 otherwise, returned as
  luminance (r, r, r, 1) by default ``DEPTH_TEXTURE_MODE``;
* §3.8.6 cube maps: the face is chosen by the major axis of (s, t, r) per
  Table 3.21, then ``s = (sc/|ma| + 1)/2``, ``t = (tc/|ma| + 1)/2``.
"""

from __future__ import annotations

import numpy as np

from ..records import field, record

NEAREST, LINEAR = "nearest", "linear"


@record
class Texture:
    """One texture object with its sampling state."""

    target: str  # "1D", "2D", "3D", "Cube"
    levels: list  # per level: (D, H, W, 4) float arrays; for Cube, a list of 6 such lists
    min_filter: str = "nearest_mipmap_linear"
    mag_filter: str = LINEAR
    wrap: list = field(default_factory=lambda: ["repeat", "repeat", "repeat"])
    border: tuple = (0.0, 0.0, 0.0, 0.0)
    compare: bool = False
    compare_func: str = "lequal"
    depth_mode: str = "luminance"

    @property
    def base(self):
        return self.levels[0][0] if self.target == "Cube" else self.levels[0]

    def level_arrays(self, face: int | None = None):
        return self.levels[face] if face is not None else self.levels

    @property
    def is_complete(self) -> bool:
        """§3.8.10: a mipmapped minification filter needs every level down to 1x1."""
        if "mipmap" not in self.min_filter:
            return True
        base = self.base.shape[:3]
        need = int(np.log2(max(base))) + 1
        levels = self.levels[0] if self.target == "Cube" else self.levels
        return len(levels) >= need


def layer_of(tex: Texture, layer: int) -> Texture:
    """One layer of a 1D or 2D array texture (EXT_texture_array) as a 1D or
    2D texture with the same sampling state: "the layer ... is selected"
    before filtering, which never blends layers."""
    levels = [level[layer:layer + 1] for level in tex.levels]
    return Texture(tex.target.replace("Array", ""), levels, tex.min_filter, tex.mag_filter, list(tex.wrap),
                   tex.border, tex.compare, tex.compare_func, tex.depth_mode)


def generate_mipmaps(image: np.ndarray) -> list[np.ndarray]:
    """Levels by 2x2(x2) box filtering down to 1x1 (§3.8.8 "GENERATE_MIPMAP")."""
    levels = [image]
    while max(image.shape[:3]) > 1:
        d, h, w = image.shape[:3]
        nd, nh, nw = max(d // 2, 1), max(h // 2, 1), max(w // 2, 1)
        cropped = image[:nd * (d // nd), :nh * (h // nh), :nw * (w // nw)]
        image = cropped.reshape(nd, d // nd, nh, h // nh, nw, w // nw, 4).mean(axis=(1, 3, 5))
        levels.append(image)
    return levels


def _wrap_coordinate(u: np.ndarray, size: int, mode: str):
    """A texel-space coordinate wrapped per §3.8.7; returns (coordinate, outside-border mask)."""
    if mode == "repeat":
        return u - np.floor(u), None
    if mode == "mirrored_repeat":
        f = u - 2 * np.floor(u / 2)
        return np.where(f > 1, 2 - f, f), None
    if mode == "clamp_to_edge":
        lo, hi = 0.5 / size, 1 - 0.5 / size
        return np.clip(u, lo, hi), None
    if mode == "clamp_to_border":
        return u, (u < 0) | (u > 1)
    return np.clip(u, 0, 1), None  # GL_CLAMP


def _texel_index(i: np.ndarray, size: int, mode: str):
    """An integer texel index after wrapping; the mask marks border texels."""
    if mode == "repeat":
        return np.mod(i, size), None
    if mode == "mirrored_repeat":
        period = np.mod(i, 2 * size)
        return np.where(period >= size, 2 * size - 1 - period, period), None
    if mode == "clamp_to_edge":
        return np.clip(i, 0, size - 1), None
    border = (i < 0) | (i >= size)
    return np.clip(i, 0, size - 1), border


def _sample_level(image: np.ndarray, coords: np.ndarray, dims: int, wraps, linear: bool, border):
    """Sample one level at normalised coords (N, 3) (unused axes ignored)."""
    sizes = (image.shape[2], image.shape[1], image.shape[0])  # W, H, D
    n = coords.shape[0]
    if not linear:
        idx, outside = [], np.zeros(n, bool)
        for axis in range(3):
            if axis >= dims:
                idx.append(np.zeros(n, np.int64))
                continue
            size = sizes[axis]
            u, out_border = _wrap_coordinate(coords[:, axis], size, wraps[axis])
            i = np.floor(u * size).astype(np.int64)
            if wraps[axis] in ("clamp_to_border", "clamp"):
                i, b2 = _texel_index(i, size, "clamp_to_border")
                if wraps[axis] == "clamp_to_border":
                    outside |= b2
            else:
                i, _ = _texel_index(i, size, wraps[axis])
            if out_border is not None:
                outside |= out_border
            idx.append(i)
        texels = image[idx[2], idx[1], idx[0]]
        return np.where(outside[:, None], np.asarray(border, texels.dtype), texels)
    corners = []  # per axis: (i0, i1, weight1, border0, border1)
    for axis in range(3):
        if axis >= dims:
            z = np.zeros(n, np.int64)
            corners.append((z, z, np.zeros(n), None, None))
            continue
        size = sizes[axis]
        mode = wraps[axis]
        u, _ = _wrap_coordinate(coords[:, axis], size, mode) if mode != "clamp_to_border" else (coords[:, axis], None)
        x = u * size - 0.5
        i0 = np.floor(x).astype(np.int64)
        frac = x - i0
        a, b0 = _texel_index(i0, size, mode if mode != "clamp" else "clamp_to_border")
        b, b1 = _texel_index(i0 + 1, size, mode if mode != "clamp" else "clamp_to_border")
        corners.append((a, b, frac, b0, b1))
    result = 0
    border = np.asarray(border, image.dtype)
    for cz in (0, 1) if dims >= 3 else (0,):
        for cy in (0, 1) if dims >= 2 else (0,):
            for cx in (0, 1):
                weight = np.ones(n)
                index = []
                is_border = np.zeros(n, bool)
                for axis, corner in zip(range(3), (cx, cy, cz)):
                    i0, i1, frac, b0, b1 = corners[axis]
                    if axis < dims:
                        weight = weight * (frac if corner else 1 - frac)
                        bmask = b1 if corner else b0
                        if bmask is not None:
                            is_border |= bmask
                    index.append(i1 if corner else i0)
                texel = image[index[2], index[1], index[0]]
                texel = np.where(is_border[:, None], border, texel)
                result = result + weight[:, None] * texel
    return result


def lod_from_derivatives(tex: Texture, dcoords_dx, dcoords_dy, dims: int) -> np.ndarray:
    """λ = log2 ρ, ρ = max(|∂(u,v,w)/∂x|, |∂(u,v,w)/∂y|) in texels (§3.8.8)."""
    base = tex.base
    sizes = np.array([base.shape[2], base.shape[1], base.shape[0]][:dims], np.float64)
    dx = dcoords_dx[:, :dims] * sizes
    dy = dcoords_dy[:, :dims] * sizes
    rho = np.maximum(np.sqrt((dx * dx).sum(1)), np.sqrt((dy * dy).sum(1)))
    with np.errstate(divide="ignore"):
        return np.log2(rho)


def sample(tex: Texture, coords: np.ndarray, lod: np.ndarray | None, face: int | None = None,
           dims: int | None = None) -> np.ndarray:
    """RGBA (N, 4) float64 at normalised coords (N, dims) and level of detail ``lod``."""
    dims = dims or coords.shape[1]
    n = coords.shape[0]
    full = np.zeros((n, 3))
    full[:, :dims] = coords[:, :dims]
    levels = tex.level_arrays(face)
    if not tex.is_complete:
        # §3.8.10: "If ... the texture is not complete ... it is as if texture
        # mapping were disabled"; GLSL samplers then return (0, 0, 0, 1).
        return np.tile(np.array([0.0, 0.0, 0.0, 1.0]), (n, 1))
    lod = np.zeros(n) if lod is None else np.nan_to_num(np.asarray(lod, np.float64), nan=0.0, neginf=-1e9, posinf=1e9)
    magnified = lod <= 0
    out = np.zeros((n, 4))
    wraps = tex.wrap
    if magnified.any():
        rows = np.nonzero(magnified)[0]
        out[rows] = _sample_level(levels[0], full[rows], dims, wraps, tex.mag_filter == LINEAR, tex.border)
    rows = np.nonzero(~magnified)[0]
    if rows.size:
        minf = tex.min_filter
        linear = minf.startswith("linear")
        if "mipmap" not in minf:
            out[rows] = _sample_level(levels[0], full[rows], dims, wraps, linear, tex.border)
        else:
            top = len(levels) - 1
            lam = lod[rows]
            if minf.endswith("mipmap_nearest"):
                d = np.clip(np.ceil(lam + 0.5) - 1, 0, top).astype(int)
                for level in np.unique(d):
                    sel = rows[d == level]
                    out[sel] = _sample_level(levels[level], full[sel], dims, wraps, linear, tex.border)
            else:
                d1 = np.clip(np.floor(lam), 0, top).astype(int)
                d2 = np.minimum(d1 + 1, top)
                frac = np.where(lam >= top, 0, lam - np.floor(lam))
                a = np.zeros((rows.size, 4))
                b = np.zeros((rows.size, 4))
                for level in np.unique(d1):
                    k = d1 == level
                    a[k] = _sample_level(levels[level], full[rows[k]], dims, wraps, linear, tex.border)
                for level in np.unique(d2):
                    k = d2 == level
                    b[k] = _sample_level(levels[level], full[rows[k]], dims, wraps, linear, tex.border)
                out[rows] = (1 - frac)[:, None] * a + frac[:, None] * b
    return out


_CUBE_FACES = (  # Table 3.21: face, major axis, sc, tc (as (axis, sign))
    (0, 1, (2, -1), (1, -1)),  # +X: sc = -rz, tc = -ry
    (0, -1, (2, 1), (1, -1)),  # -X: sc = +rz, tc = -ry
    (1, 1, (0, 1), (2, 1)),    # +Y: sc = +rx, tc = +rz
    (1, -1, (0, 1), (2, -1)),  # -Y: sc = +rx, tc = -rz
    (2, 1, (0, 1), (1, -1)),   # +Z: sc = +rx, tc = -ry
    (2, -1, (0, -1), (1, -1)),  # -Z: sc = -rx, tc = -ry
)


def cube_face_coords(direction: np.ndarray):
    """(face index (N,), (s, t) (N, 2)) for direction vectors (N, 3)."""
    a = np.abs(direction)
    major = np.argmax(a, axis=1)
    sign = np.take_along_axis(direction, major[:, None], 1)[:, 0] >= 0
    face = major * 2 + np.where(sign, 0, 1)
    st = np.zeros((direction.shape[0], 2))
    ma = np.take_along_axis(a, major[:, None], 1)[:, 0]
    ma = np.where(ma == 0, 1, ma)
    for f, (_, _, (sa, ss), (ta, ts)) in enumerate(_CUBE_FACES):
        k = face == f
        st[k, 0] = (ss * direction[k, sa] / ma[k] + 1) / 2
        st[k, 1] = (ts * direction[k, ta] / ma[k] + 1) / 2
    return face, st


def sample_cube(tex: Texture, direction: np.ndarray, lod) -> np.ndarray:
    face, st = cube_face_coords(direction)
    out = np.zeros((direction.shape[0], 4))
    lod = np.zeros(direction.shape[0]) if lod is None else lod
    for f in np.unique(face):
        k = face == f
        out[k] = sample(tex, st[k], lod[k], face=int(f), dims=2)
    return out


def shadow_compare(tex: Texture, depth_rgba: np.ndarray, r: np.ndarray) -> np.ndarray:
    """§3.8.15: compare ``r`` against the texel depth; the result as
    luminance.  GL 3.3 §3.8.16: "If the texture's internal format indicates
    a fixed-point depth texture, then D_t and D_ref are clamped to the range
    [0, 1]"."""
    d = depth_rgba[:, 0]
    r = np.clip(r, 0, 1)
    func = tex.compare_func
    tests = {"lequal": r <= d, "gequal": r >= d, "less": r < d, "greater": r > d,
             "equal": r == d, "notequal": r != d, "always": np.ones_like(d, bool),
             "never": np.zeros_like(d, bool)}
    value = tests[func].astype(np.float64) if tex.compare else d
    one = np.ones_like(value)
    if tex.depth_mode == "intensity":
        return np.stack([value, value, value, value], 1)
    if tex.depth_mode == "alpha":
        zero = np.zeros_like(value)
        return np.stack([zero, zero, zero, value], 1)
    return np.stack([value, value, value, one], 1)


def rgba8(image) -> np.ndarray:
    """``image`` (floats) as an ``RGBA8`` texture holds it: each component
    clamped to [0, 1] and rounded to the nearest of the 256 levels (§3.8.1:
    a texture's components are converted to the internal format's component
    resolution, 8 bits each for ``RGBA8``; the GL back end uploads this very
    rounding, :func:`glslx.gl.render.upload_texture`)."""
    return np.round(np.clip(np.asarray(image, np.float64), 0.0, 1.0) * 255.0) / 255.0


def scene_textures(scene) -> dict | None:
    """The textures of a scene by texture unit (None: the scene has none),
    ``RGBA8`` as both back ends store them: a seeded texture's random
    components are rounded to 8 bits before the interpreter samples them,
    as they are on upload to GL.  A scene's own textures are 2D; the seeded
    ones (:mod:`glslx.verify.uniform_sets`) may be 1D, 3D or cube maps too.
    A cube map clamps to each face's edge (GL 2.1 §3.8.6: with
    ``CLAMP_TO_EDGE`` a face's lookup stays on that face), the others
    repeat."""
    textures = getattr(scene, "textures", None)
    if not textures:
        return None
    made = {}
    for t in textures:
        target = getattr(t, "target", "2D")
        image = rgba8(t.image)
        if target == "Cube":
            levels = [[face[None]] for face in image]
            wrap = ["clamp_to_edge"] * 3
        else:
            levels = [image if target == "3D" else image[None]]
            wrap = ["repeat"] * 3
        made[t.unit] = Texture(target, levels, min_filter=t.filter, mag_filter=t.filter, wrap=wrap)
    return made
