"""Built-in functions that need the pipeline: texture lookups (GLSL 1.10
§8.7), derivatives (§8.8) and ``ftransform`` (§8.4).

§8.7: "The bias parameter is not accepted in a vertex shader"; "In a vertex
shader, the LOD is computed as ... 0" without ``Lod``; in a fragment shader
"the implementation computes LOD ... from derivatives" plus the optional
bias.  "For the 'Proj' versions, the texture coordinate is divided by the
last component"; for ``texture1DProj(vec4)`` and ``texture2DProj(vec4)`` "the
second and third components of the coordinate are ignored" (s/q, t/q).
Shadow lookups compare the third coordinate ("r") with the depth texel.

Extensions: ARB_texture_rectangle ("texture coordinates ... are not
normalized": ``texture2DRect*`` / ``shadow2DRect*`` address texels, so the
coordinate is divided by the texture size here); ARB_shader_texture_lod and
EXT_shader_texture_lod (``*Lod`` in fragment shaders, ``*Grad``: "the
level of detail is computed from the explicit derivatives dPdx and dPdy");
EXT_texture_array (``texture1DArray(s, vec2)``, ``texture2DArray(s, vec3)``,
``shadow1DArray(s, vec3)``, ``shadow2DArray(s, vec4)``: the last coordinate
before the reference is the layer, "max(0, min(d-1, floor(layer + 0.5)))").
"""

from __future__ import annotations

import re

import numpy as np

from . import texture as T
from .derivatives import dfdx, dfdy, fwidth

_DIMS = {"1D": 1, "2D": 2, "3D": 3, "Cube": 3, "2DRect": 2, "1DArray": 1, "2DArray": 2}
_LOOKUP = re.compile(r"^(texture|shadow)(Cube|1DArray|2DArray|2DRect|1D|2D|3D)(Proj)?(Lod|Grad)?(ARB|EXT)?$")


def _lookup_spec(name: str):
    """(dim, proj, lod, grad, shadow) of a legacy texture function name, or None."""
    m = _LOOKUP.match(name)
    if m is None:
        return None
    return m.group(2), bool(m.group(3)), m.group(4) == "Lod", m.group(4) == "Grad", m.group(1) == "shadow"


def special_builtin(compiler, node, sig, args, convs):
    """A closure for the built-ins below, or None for ordinary ones."""
    name = sig.name
    if name in ("dFdx", "dFdy", "fwidth"):
        function = {"dFdx": dfdx, "dFdy": dfdy, "fwidth": fwidth}[name]
        arg = args[0]
        return lambda ctx: function(np.asarray(arg(ctx)), ctx.quads)
    if name == "ftransform":
        def transform(ctx):
            m = ctx.globals["gl_ModelViewProjectionMatrix"]
            v = ctx.globals["gl_Vertex"]
            return np.einsum("ncr,nc->nr", np.broadcast_to(m, (ctx.n, 4, 4)), v).astype(v.dtype)
        return transform
    spec = _lookup_spec(name)
    if spec is None:
        return None
    dim, proj, explicit_lod, grad, shadow = spec
    dims = _DIMS[dim]
    layered = dim.endswith("Array")
    sampler, coord = args[0], args[1]
    extra = args[2] if len(args) > 2 else None
    gradient_y = args[3] if grad else None
    coord_type = compiler.type_of(node.arguments[1])
    coord_size = coord_type.components
    fd = compiler.float_dtype

    def lookup(ctx):
        unit_value = np.asarray(sampler(ctx))
        unit = int(unit_value.reshape(-1)[0]) if unit_value.size else 0
        c = np.asarray(coord(ctx), np.float64)
        if c.ndim == 1:
            c = c[:, None]
        c = np.broadcast_to(c, (ctx.n, coord_size))
        if proj:
            q = c[:, coord_size - 1:coord_size]
            with np.errstate(all="ignore"):
                c = c / q
        tex = ctx.textures.get(unit)
        if tex is None:
            return np.tile(np.array([0, 0, 0, 1], fd), (ctx.n, 1))
        layer = None
        if layered:
            depth = tex.base.shape[0]
            layer = np.clip(np.floor(c[:, dims] + 0.5), 0, depth - 1).astype(np.int64)
            c = np.concatenate([c[:, :dims], np.zeros((ctx.n, 2 - dims)), c[:, dims + 1:]], 1)
        elif dim == "2DRect":
            base = tex.base
            c = c.copy()
            c[:, 0] /= base.shape[2]
            c[:, 1] /= base.shape[1]
        if shadow:
            coords = np.stack([c[:, 0], c[:, 1] if dims > 1 else np.zeros(ctx.n), c[:, 2]], 1)
        else:
            coords = c[:, :dims]
        lod = None
        if grad:
            # Rectangle gradients are in texels, like the coordinates.
            scale = np.array([tex.base.shape[2], tex.base.shape[1]][:dims], np.float64) if dim == "2DRect" else 1.0
            lod = T.lod_from_derivatives(tex, _derivative(extra(ctx), ctx.n, dims) / scale,
                                         _derivative(gradient_y(ctx), ctx.n, dims) / scale, dims)
        elif explicit_lod:
            lod = np.asarray(extra(ctx), np.float64)
        elif ctx.is_fragment and ctx.quads:
            sampled = coords[:, :dims]
            if dim == "Cube":
                lod = np.zeros(ctx.n)
            else:
                lod = T.lod_from_derivatives(tex, dfdx(sampled), dfdy(sampled), dims)
            if extra is not None:
                lod = lod + np.asarray(extra(ctx), np.float64)
        if dim == "Cube":
            rgba = T.sample_cube(tex, coords, lod)
        elif layered:
            rgba = np.zeros((ctx.n, 4))
            for index in np.unique(layer):
                rows = layer == index
                rgba[rows] = T.sample(T.layer_of(tex, int(index)), coords[rows, :dims],
                                      None if lod is None else np.asarray(lod)[rows], dims=dims)
        else:
            rgba = T.sample(tex, coords[:, :dims], lod, dims=dims)
        if shadow:
            rgba = T.shadow_compare(tex, rgba, coords[:, 2])
        return rgba.astype(fd)
    return lookup


def _derivative(value, n: int, dims: int) -> np.ndarray:
    d = np.asarray(value, np.float64)
    if d.ndim == 1:
        d = d[:, None]
    return np.broadcast_to(d, (n, d.shape[1]))[:, :dims]
