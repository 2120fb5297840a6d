"""## What it does
Flags a light vector computed from the light to the surface
(`normalize(position - lightPos)`) that is then used in the diffuse cosine
`dot(N, L)`.

## Why is this bad?
The Lambert cosine is the cosine of the angle between the normal and the
direction *towards* the light.  GL 2.0 §2.14.1 writes the diffuse term as
`n ⊙ VPpli`, where `VPpli` is the unit vector from the vertex `V` to the
light position `Ppli` and `⊙` the dot product clamped at zero; the lecture
computes "the light-source direction" as `normalize(lightpos - myvert)`.  Subtracting the other way
round gives the opposite vector, so the cosine has the wrong sign: the lit
side comes out black (`max(0., ...)` clamps it to zero) and the far side
is lit.

The rule follows the vector back through locals, `normalize`, swizzles,
constructors and calls, and keeps track of signs: `dot(N, -L)` and
`-(P - lightPos)` point the right way and are not flagged.  A directional
`gl_LightSource[i]` (w = 0) has the direction towards the light as its
position (the GL lighting section: a position's w "may, in some cases, be
zero, indicating a point at infinity in the direction given by x, y, and
z", and then the unit vector from the vertex to the light "is the unit
vector corresponding to the direction specified by the x, y, and z
coordinates" of the light's position), so a negated
`-gl_LightSource[i].position` in the cosine is flagged too; light structs
in uniform arrays (`lights[i].position`) count as fixed points.  It reports
when the fixed point is a light (`gl_LightSource[i].position`), or when
the cosine is clamped at zero (`max(0., dot(N, L))`), which shows it is a
diffuse term.  When the stages are linked, a light vector the vertex shader
makes and the fragment shader uses through a varying (per-fragment
lighting) is followed into the vertex shader: the finding is at the
varying in the cosine, with the subtraction labelled in the other file.

## Example
```glsl
vec3 L = normalize(eyePos - lightPos);
float diffuse = max(0.0, dot(N, L));
```

## Use instead
```glsl
vec3 L = normalize(lightPos - eyePos);
float diffuse = max(0.0, dot(N, L));
```

## Fix safety
The fix swaps the operands of the subtraction.  It is unsafe: the same
vector may be used elsewhere (as an incident direction for `reflect`, say)
where the original sign was meant.
"""

from __future__ import annotations

from ...ast import nodes as ast
from ...diagnostics import Applicability, Edit, Fix, Label
from ..context import RuleContext
from ..dataflow import LIGHT_SOURCE, NORMAL, is_position
from ..lecture._common import shader_flow, text_of
from ..upstream import upstream_of
from ._points import is_fixed_point, is_light_point, is_surface_point
from ._trace import Trace, trace_of

CODE = "W008"
NAME = "light-vector-reversed"


def _clamped_dots(trace: Trace) -> set[int]:
    """``dot`` calls whose value reaches ``max(x, c)`` or ``clamp(x, c, ...)`` with a constant ``c >= 0``."""
    found: set[int] = set()
    for node in trace.calls("max", "clamp"):
        if len(node.arguments) < 2:
            continue
        candidates = node.arguments[:1] if node.callee.name == "clamp" else node.arguments[:2]
        for argument in candidates:
            for leaf, sign in trace.leaves(argument):
                if sign > 0 and isinstance(leaf, ast.Call) and leaf.callee.name == "dot":
                    found.add(id(leaf))
    return found


def _sign(trace: Trace, expr) -> int:
    """-1 when every definition behind ``expr`` is negated, else 1."""
    signs = {sign for _, sign in trace.leaves(expr)}
    return -1 if signs == {-1} else 1


def _may_be_normal(flow, trace, node) -> bool:
    """A normal, or (in a fragment shader, where a normal is recognised only
    when dotted with a light direction) a direction that is not a point."""
    facts = flow.facts(node)
    if NORMAL in facts:
        return True
    t = trace.type(node)
    return (t is not None and t.is_vector and t.components == 3 and not is_position(facts)
            and not is_fixed_point(flow, trace, node))


def check(ctx: RuleContext) -> None:
    flow = shader_flow(ctx)
    if flow is None:
        return
    trace = trace_of(ctx.analysis, ctx.unit)
    dots = [dot for dot in trace.calls("dot") if len(dot.arguments) == 2]
    if not dots:
        return
    clamped = _clamped_dots(trace)
    stage = ctx.stage or "fragment"
    upstream = upstream_of(ctx)
    reported: set[int] = set()
    for dot in dots:
        for normal, light in (dot.arguments, dot.arguments[::-1]):
            if not _may_be_normal(flow, trace, normal) or NORMAL in flow.facts(light):
                continue
            outer = -1 if isinstance(trace.parent(dot), ast.UnaryOp) and trace.parent(dot).op == "-" else 1
            base = _sign(trace, normal) * outer
            towards, reversed_, passed = _orientations(flow, trace, stage, light, base, id(dot) in clamped)
            # A light vector passed through a varying: how the stage before made it.
            crossed = []
            for leaf, sign in passed if upstream is not None else ():
                for front, value in _upstream_values(upstream, leaf.name):
                    up_flow, up_trace = shader_flow_of(front), trace_of(front.analysis, front.unit)
                    up_towards, up_reversed, _ = _orientations(up_flow, up_trace, front.stage or "vertex", value,
                                                               sign * base, id(dot) in clamped)
                    towards += up_towards
                    crossed += [(leaf, front, found) for found in up_reversed]
            if towards:
                continue
            for leaf in reversed_:
                if id(leaf) in reported:
                    continue
                reported.add(id(leaf))
                _report(ctx, leaf, dot)
            for leaf, front, found in crossed:
                if id(found) in reported:
                    continue
                reported.add(id(found))
                _report_crossed(ctx, leaf, dot, front, found)


def _orientations(flow, trace, stage: str, light, base: int, clamped: bool):
    """How the light vector ``light`` is made: the number of its definitions
    that point towards the light, those that point away (subtractions, or a
    negated directional light position), and the stage inputs it comes
    from as they are (``(identifier, sign)``: made by the stage before)."""
    reversed_, towards, passed = [], 0, []
    for leaf, sign in trace.leaves(light):
        if _is_light_position(flow, trace, leaf):
            # gl_LightSource[i].position of a directional light (w = 0) is the
            # direction towards the light: negated, it points away from it.
            if sign * base > 0:
                towards += 1
            else:
                reversed_.append(leaf)
            continue
        if isinstance(leaf, ast.Identifier):
            symbol = trace.analysis.symbol_of.get(leaf)
            if symbol is not None and symbol.storage in ("varying", "in") and symbol.is_global:
                passed.append((leaf, sign))
            continue
        if not (isinstance(leaf, ast.BinaryOp) and leaf.op == "-"):
            continue
        if is_surface_point(flow, trace, leaf.left, stage) and is_fixed_point(flow, trace, leaf.right):
            orientation, fixed = -1, leaf.right
        elif is_fixed_point(flow, trace, leaf.left) and is_surface_point(flow, trace, leaf.right, stage):
            orientation, fixed = 1, leaf.left
        else:
            continue
        if orientation * sign * base > 0:
            towards += 1
        elif is_light_point(flow, fixed) or clamped:
            reversed_.append(leaf)
    return towards, reversed_, passed


def _upstream_values(upstream, name: str):
    """``(front, value)`` of every value the stage before wrote to the output ``name``."""
    for front in upstream.shaders:
        trace = trace_of(front.analysis, front.unit)
        for symbol in front.analysis.outputs:
            if symbol.name == name and symbol not in trace.opaque:
                for value in trace.values.get(symbol, []):
                    yield front, value


def shader_flow_of(front):
    from ..flow import flow_of

    return flow_of(front.analysis, front.unit)


def _report_crossed(ctx: RuleContext, leaf, dot: ast.Call, front, found) -> None:
    """A light vector the stage before made pointing away from the light."""
    text = " ".join(front.source.slice(found.span).split())
    ctx.report(
        leaf.span,
        f"light vector `{text_of(ctx, leaf)}` points from the light to the surface (the {front.stage} shader "
        f"writes `{text if len(text) <= 40 else text[:37] + '...'}`): the cosine `{text_of(ctx, dot)}` has the wrong sign",
        labels=[Label(found.span, "the light vector is made here, from the light to the surface", front.source)],
        help="subtract the surface point from the light position in the other stage (the direction towards the light)",
    )


def _is_light_position(flow, trace, node) -> bool:
    """``gl_LightSource[i].position`` itself (a leaf: swizzles are followed)."""
    return (isinstance(node, ast.FieldAccess) and node.field == "position"
            and LIGHT_SOURCE in flow.facts(node.base))


def _report(ctx: RuleContext, leaf, dot: ast.Call) -> None:
    if not isinstance(leaf, ast.BinaryOp):
        ctx.report(
            leaf.span,
            f"light direction `{text_of(ctx, leaf)}` is negated where it is used: the cosine "
            f"`{text_of(ctx, dot)}` has the wrong sign",
            help="a directional light's position (w = 0) already is the direction towards the light; "
                 "use it without the minus sign",
        )
        return
    left, right = ctx.source.slice(leaf.left.span), ctx.source.slice(leaf.right.span)
    if isinstance(leaf.left, (ast.BinaryOp, ast.Conditional, ast.Assignment, ast.Sequence)):
        left = f"({left})"
    if isinstance(leaf.right, (ast.Conditional, ast.Assignment, ast.Sequence)):
        right = f"({right})"
    swapped = f"{right} - {left}"
    fix = None
    if leaf.span.expansion is None:
        fix = Fix((Edit(leaf.span, swapped),), Applicability.UNSAFE, f"write `{swapped}`")
    ctx.report(
        leaf.span,
        f"light vector `{text_of(ctx, leaf)}` points from the light to the surface: "
        f"the cosine `{text_of(ctx, dot)}` has the wrong sign",
        help=f"subtract the surface point from the light position: `{swapped}` (the direction towards the light)",
        fix=fix,
    )
