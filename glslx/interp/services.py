"""Built-in functions that need the pipeline: texture lookups (GLSL 1.10
§8.7), derivatives (§8.8) and ``ftransform`` (§8.4).

§8.7: "The bias parameter is not accepted in a vertex shader"; "In a vertex
shader, the LOD is computed as ... 0" without ``Lod``; in a fragment shader
"the implementation computes LOD ... from derivatives" plus the optional
bias.  "For the 'Proj' versions, the texture coordinate is divided by the
last component"; for ``texture1DProj(vec4)`` and ``texture2DProj(vec4)`` "the
second and third components of the coordinate are ignored" (s/q, t/q).
Shadow lookups compare the third coordinate ("r") with the depth texel.
"""

from __future__ import annotations

import numpy as np

from . import texture as T
from .derivatives import dfdx, dfdy, fwidth

_DIMS = {"1D": 1, "2D": 2, "3D": 3, "Cube": 3}


def _lookup_spec(name: str):
    """(dim, proj, lod, shadow) of a GLSL 1.10 texture function name, or None."""
    shadow = name.startswith("shadow")
    for prefix in ("texture", "shadow"):
        if name.startswith(prefix):
            rest = name[len(prefix):]
            break
    else:
        return None
    for dim in ("Cube", "1D", "2D", "3D"):
        if rest.startswith(dim):
            tail = rest[len(dim):]
            if tail in ("", "Proj", "Lod", "ProjLod"):
                return dim, "Proj" in tail, "Lod" in tail, shadow
    return None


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
    dim, proj, explicit_lod, shadow = spec
    dims = _DIMS[dim]
    sampler, coord = args[0], args[1]
    extra = args[2] if len(args) > 2 else None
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
        needed = 3 if shadow else dims
        if shadow:
            coords = np.stack([c[:, 0], c[:, 1] if dims > 1 else np.zeros(ctx.n), c[:, 2]], 1)
        else:
            coords = c[:, :needed]
        tex = ctx.textures.get(unit)
        if tex is None:
            return np.tile(np.array([0, 0, 0, 1], fd), (ctx.n, 1))
        lod = None
        if explicit_lod:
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
        else:
            rgba = T.sample(tex, coords[:, :dims], lod, dims=dims)
        if shadow:
            rgba = T.shadow_compare(tex, rgba, coords[:, 2])
        return rgba.astype(fd)
    return lookup
