"""## What it does
Flags `p.xyz` (or `vec3(p)`, `p.xy`) of a homogeneous position that came out
of a 4x4 matrix product, such as `gl_ModelViewMatrix * gl_Vertex` or
`ftransform()`, when that value is never divided by `p.w`.

## Why is this bad?
A point in homogeneous form `(x, y, z, w)` stands for `(x/w, y/w, z/w)`.  The
lecture converts with
`vec4 myvert4 = gl_ModelViewMatrix * gl_Vertex; vec3 myvert = myvert4.xyz / myvert4.w;`.
Dropping `w` is only right while every matrix is affine; a projection (or an
application that sends a model-view with a perspective part) makes `w != 1`
and the point lands somewhere else.

The message says *clip-space* where the matrix is a built-in projection
(`gl_ProjectionMatrix`, `gl_ModelViewProjectionMatrix`, a texture matrix, or
a product with one), or the value is `gl_Position` or `ftransform()`; a user
`uniform mat4` gives *a homogeneous position*, since glslx cannot tell a
model matrix (affine, w stays 1) from a projection.

Only products with a matrix are flagged: `gl_Vertex.xyz` is left alone, since
vertex positions are normally sent with `w = 1`.  A division anywhere counts,
also through a local (`vec3 q = p.xyz; q /= p.w;`) or a reciprocal
(`p.xyz * (1.0 / p.w)`).  A direction from the eye (the origin of eye
space) needs no divide, since w > 0 only scales it: `normalize(p.xyz)` and
the view vector `-p.xyz` (three.js's `vViewPosition = -mvPosition.xyz`)
are not flagged, unless the same value is also used as a point (in a
light vector `lightPos - p.xyz`, a `length`, `distance` or `dot`, or
written to a varying as it is).  When the stages are linked, a `vec4` varying written
with such a product (W001) is a homogeneous point in the fragment shader
too: its `.xyz` there without `/ v.w` is flagged, with the write labelled.

## Example
```glsl
vec4 p = gl_ModelViewMatrix * gl_Vertex;
vec3 eye = p.xyz;
```

## Use instead
```glsl
vec4 p = gl_ModelViewMatrix * gl_Vertex;
vec3 eye = p.xyz / p.w;
```

The rule stays quiet on a shader whose data flow hit its work bound
(pathological call patterns): what is missing there may only be unknown.

## Fix safety
`p.xyz` becomes `p.xyz / p.w` (bracketed where the surrounding expression
binds tighter).  Safe when `p` is a variable: with an affine matrix `w` is 1
and nothing changes.  Unsafe when `p` is another expression, whose text is
then evaluated twice.
"""

from __future__ import annotations

from ...ast.nodes import Identifier
from .. import fixes
from ..context import RuleContext
from ..dataflow import CLIP_SPACE, POSITION_HOMOGENEOUS, POSITION_XYZ, XYZ
from ..upstream import upstream_of
from ._common import once, shader_flow, text_of

CODE = "W002"
NAME = "position-xyz-without-divide"


def check(ctx: RuleContext) -> None:
    flow = shader_flow(ctx)
    if flow is None or flow.bounded:  # past the work bound a missing fact proves nothing
        return
    upstream = upstream_of(ctx)
    as_point = flow.as_point | _written_to_outputs(ctx, flow)
    for node in once(flow.position_swizzles):
        if node in flow.divided or (node in flow.as_direction and node not in as_point):
            continue
        base = node.base if hasattr(node, "base") else node.arguments[0]
        shown = text_of(ctx, base)
        w = f"{shown}.w" if isinstance(base, Identifier) or fixes.is_bracketed(shown) else f"({shown}).w"
        kind = "a clip-space position" if CLIP_SPACE in flow.position_swizzles[node] else "a homogeneous position"
        ctx.report(
            node.span,
            f"`{text_of(ctx, node)}` drops the w of {kind}: divide by `{w}`",
            help="convert from homogeneous form with `p.xyz / p.w`; w is 1 only while every matrix is affine",
            fix=fixes.divide_by_w(ctx, node, base),
            labels=upstream.labels(flow.position_swizzles[node], frozenset({POSITION_HOMOGENEOUS})) if upstream else [],
        )


def _written_to_outputs(ctx: RuleContext, flow) -> set:
    """The swizzles written, as they are, to an output: the next stage may use
    them as a point."""
    found: set = set()
    for symbol in ctx.analysis.outputs:
        facts = flow.written.get(symbol, frozenset())
        if POSITION_XYZ in facts:
            found |= {f[1] for f in facts if isinstance(f, tuple) and f[0] == XYZ}
    return found

