"""## What it does
Flags a Lambert cosine -- `dot()` of a normal and a light direction, in
either order -- whose value is never clamped at zero.

## Why is this bad?
The lecture: "if the light source is below the horizon, then it should not
illuminate the surface. In this case, the above dot product will be
negative. Thus, we do Lambertian illumination by multiplying the surface
color by the maximum of the Lambert cosine and zero":
`float lambcos = max(0., dot(lightdir, mynorm));`.  An unclamped cosine
subtracts light on the far side and darkens what other lights (or the
ambient term) added.

The cosine is recognised for point lights (`lightpos - vertexpos`,
`gl_LightSource[i].position - p`), directional lights (a uniform or
constant direction, `gl_LightSource[i].position` with w = 0), values
passed through user functions, struct members and arrays of lights
(a `Light` or `Surface` struct passed to the function that takes the
cosine, `light(lights[i], s)` in a loop), per vertex (Gouraud) and per
fragment (Phong): when the stages are linked, a normal and a light vector
computed per vertex and used per fragment through varyings.

Accepted as clamping, anywhere the value flows (through locals and user
functions): `max(x, c)` or `max(c, x)` with a constant `c >= 0`,
`clamp(x, c, ...)` with a constant `c >= 0`, `abs(x)` (two-sided lighting),
`smoothstep(..., x)`, and a comparison of the value with a constant
(`if (d > 0.0)`, `d < 0.0 ? 0.0 : d`), which counts for every `dot()`
written the same way.  Clamping a variable anywhere counts: facts are per
variable, not per program point.

## Example
```glsl
float lambcos = dot(lightdir, mynorm);
gl_FrontColor = lambcos * gl_Color;
```

## Use instead
```glsl
float lambcos = max(0., dot(lightdir, mynorm));
gl_FrontColor = lambcos * gl_Color;
```

The rule stays quiet on a shader whose data flow hit its work bound
(pathological call patterns): what is missing there may only be unknown.

## Fix safety
Safe: the cosine is wrapped as `max(0.0, dot(L, N))`, the lecture's form.
Where else a clamp could go (after attenuation, on the total) is left to the
author; the fix clamps where the cosine is computed.
"""

from __future__ import annotations

from ...ast.compare import structurally_equal
from .. import fixes
from ..context import RuleContext
from ..dataflow import LIGHT_DIRECTION, NORMAL
from ..upstream import upstream_of
from ._common import basis_coordinates, once, shader_flow, text_of

CODE = "W005"
NAME = "unclamped-lambert"


def check(ctx: RuleContext) -> None:
    flow = shader_flow(ctx)
    if flow is None or flow.bounded:  # past the work bound a missing fact proves nothing
        return
    coordinates = basis_coordinates(ctx) if flow.dots else set()
    lamberts = once(use.node for use in flow.dots if use.is_lambert and id(use.node) not in coordinates)
    clamped = list(flow.clamped)
    upstream = upstream_of(ctx)
    operands: dict[int, frozenset] = {}
    if upstream is not None:
        for use in flow.dots:
            operands[id(use.node)] = operands.get(id(use.node), frozenset()) | use.left | use.right
    for node in lamberts:
        if node in flow.clamped or any(structurally_equal(node, other) for other in clamped):
            continue
        text = text_of(ctx, node)
        ctx.report(
            node.span,
            f"Lambert cosine `{text}` is not clamped at zero: use `max(0., {text})`",
            help="a light below the horizon gives a negative cosine; clamp it with max(0., dot(L, N)) "
                 "(or guard it with `if (d > 0.0)`)",
            fix=fixes.clamp_at_zero(ctx, node),
            labels=upstream.labels(operands.get(id(node), frozenset()), frozenset({NORMAL, LIGHT_DIRECTION}))
            if upstream else [],
        )
