"""## What it does
Flags an operand of `dot()` that is a normal or a light direction but is not
known to have unit length: it never went through `normalize()`, nor a
normalisation written by hand (`v / length(v)`, `v / sqrt(dot(v, v))`,
`v * inversesqrt(dot(v, v))`, `v * (1.0 / length(v))`), here or in a
called function.  In the fragment shader, a normal that arrives
as a varying is not unit length, even when the vertex shader normalised it
-- unless, in a linked program, the vertex shader wrote the same value at
every vertex (made of uniforms and constants only, as a directional
light's `normalize(gl_LightSource[0].position.xyz)`): interpolation, whose
weights sum to 1, gives that value back unchanged.

## Why is this bad?
The lecture: "If the two vectors have unit length, then the cosine of the
angle between them is just their dot product. Thus, we generally normalize
these vectors (i.e., make them have length 1)".  Transforming by the normal
matrix or subtracting two points changes the length, and interpolation does
too: for per-fragment (Phong) lighting "we interpolate normals", and the
blend of two unit vectors is shorter than 1, so the cosine comes out too
dark in the middle of each triangle unless the fragment shader normalises
again.

An operand counts as a normal when it derives from `gl_Normal`, from a
product with `gl_NormalMatrix`, or from an input dotted with a light
direction; as a light direction when it derives from
`gl_LightSource[i].position` or from a fixed point minus the surface point
(`lightpos - vertexpos`), or, for a directional light, when it is a
uniform or constant `vec3` dotted with a normal (a constant of length 1,
`vec3(0.0, 0.0, 1.0)`, is unit length).  Values are followed through user
functions, struct members (`s.n`, each member on its own, also inside a
function the struct is passed to, returned from or written back by
through `out`), arrays of light structs indexed in loops, and both
stages: when the stages are linked (`glslx check a.vert a.frag`), a
varying carries what the vertex shader wrote to it, so `dot(vNormal,
vLight)` with both computed per vertex is a Lambert cosine in the fragment
shader, and the finding points at the write in the vertex shader too.
`dot(v, v)` (a squared length) is never flagged, nor is a dot product that
is no cosine: a luminance `dot(c.rgb, vec3(0.299, 0.587, 0.114))` or a
colour made from a normal (`n * 0.5 + 0.5`, a hemisphere blend by `n.y`:
one component of a normal, or a normal moved by a scalar, is no
direction); in a projection `t - n * dot(n, t)` (Gram-Schmidt) only the
axis `n` must be unit length.
Normalising a variable anywhere in the function counts (facts are per
variable, not per program point).  Likewise a division by a length (or a product with an
inverse length) counts as normalising without checking that the length
is the same vector's.

## Example
```glsl
varying vec3 normal;
void main() {
    vec3 lightdir = normalize(gl_LightSource[0].position.xyz);
    gl_FragColor = max(0., dot(lightdir, normal)) * gl_Color;
}
```

## Use instead
```glsl
varying vec3 normal;
void main() {
    vec3 lightdir = normalize(gl_LightSource[0].position.xyz);
    gl_FragColor = max(0., dot(lightdir, normalize(normal))) * gl_Color;
}
```

The rule stays quiet on a shader whose data flow hit its work bound
(pathological call patterns): what is missing there may only be unknown.

## Fix safety
The operand is wrapped in `normalize(...)` inside the `dot()` only, so any
other use of the vector (attenuation by its length) keeps its length.  Safe
when the `dot()` is a Lambert cosine (a normal and a light direction), which
is meant as the cosine of the angle; unsafe in any other dot product, where
the length may be meant (a projection `t - n * dot(n, t)`).
"""

from __future__ import annotations

from ...ast import nodes as ast
from ...ast.compare import structurally_equal
from .. import fixes
from ..context import RuleContext
from ..dataflow import INTERPOLATED, LIGHT_DIRECTION, NORMAL, NORMALIZED, is_direction
from ..upstream import upstream_of
from ._common import basis_coordinates, shader_flow, text_of

CODE = "W004"
NAME = "unnormalized-dot"


def check(ctx: RuleContext) -> None:
    flow = shader_flow(ctx)
    if flow is None or flow.bounded:  # past the work bound a missing fact proves nothing
        return
    flagged: dict[int, tuple] = {}
    normalized_somewhere: set[int] = set()
    axes = _projection_axes(ctx) if flow.dots else {}
    coordinates = basis_coordinates(ctx) if flow.dots else set()
    for use in flow.dots:
        left, right = use.node.arguments
        if structurally_equal(left, right) or id(use.node) in coordinates:
            continue
        if not (is_direction(use.left) or is_direction(use.right)):
            continue
        axis = axes.get(id(use.node))
        for operand, facts in ((left, use.left), (right, use.right)):
            if not is_direction(facts) or (axis is not None and operand is not axis):
                continue
            if NORMALIZED in facts:
                normalized_somewhere.add(id(operand))
            else:
                flagged.setdefault(id(operand), (operand, facts))
    upstream = upstream_of(ctx)
    for key, (operand, facts) in sorted(flagged.items(), key=lambda item: item[1][0].span.start):
        if key in normalized_somewhere:
            continue
        labels = upstream.labels(facts, frozenset({NORMAL, LIGHT_DIRECTION})) if upstream else []
        ctx.report(operand.span, _message(ctx, operand, facts), help=_help(facts),
                   fix=fixes.normalize(ctx, operand), labels=labels)


def _projection_axes(ctx: RuleContext) -> dict[int, object]:
    """``n * dot(n, t)`` (either order): the projection of ``t`` onto the axis
    ``n``, as in Gram-Schmidt's ``t - n * dot(n, t)``.  Only the axis must be
    unit length there; the length of ``t`` is meant (``normalize(n)`` is the
    same axis as ``n``).  dot node id -> axis."""
    from ..lighting._trace import trace_of

    axes: dict[int, object] = {}
    for node in trace_of(ctx.analysis, ctx.unit).nodes_of(ast.BinaryOp):
        if node.op != "*":
            continue
        for dot, other in ((node.left, node.right), (node.right, node.left)):
            if isinstance(dot, ast.Call) and dot.callee.name == "dot" and len(dot.arguments) == 2:
                axis = next((a for a in dot.arguments if structurally_equal(_bare(a), _bare(other))), None)
                if axis is not None:
                    axes[id(dot)] = axis
    return axes


def _bare(node):
    """``normalize(x)`` as ``x`` (the same axis)."""
    while isinstance(node, ast.Call) and node.callee.name == "normalize" and len(node.arguments) == 1:
        node = node.arguments[0]
    return node


def _message(ctx: RuleContext, operand, facts) -> str:
    what = "normal" if NORMAL in facts else "light direction" if LIGHT_DIRECTION in facts else "vector"
    text = text_of(ctx, operand)
    if INTERPOLATED in facts:
        return (f"interpolated {what} `{text}` is not unit length in the fragment shader: "
                f"use `normalize({text})` in dot()")
    return f"{what} `{text}` is not normalized before dot(): use `normalize({text})`"


def _help(facts) -> str:
    if INTERPOLATED in facts:
        return ("interpolating unit vectors shortens them; normalize a varying normal or direction again "
                "in the fragment shader before taking the Lambert cosine")
    return "the dot product is the cosine of the angle only for unit vectors; normalize both operands"
