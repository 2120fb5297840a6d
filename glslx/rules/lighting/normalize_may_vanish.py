"""## What it does
Notes `normalize(v)` and `v / length(v)` where `v` can be the zero vector:
the cross product of a vector with a fixed axis (`cross(n, vec3(0.0, 1.0,
0.0))`, a uniform `up`), or the difference of two points that both vary
over the surface (two attributes, two varyings), which may coincide.

## Why is this bad?
GLSL 1.10 §8.4: `normalize` "Returns a vector in the same direction as x
but with a length of 1", which is `x / length(x)`: for a zero vector that
divides by zero and the result is undefined (NaN on most GPUs, and a NaN
poisons every colour computed from it).  `cross(n, axis)` is zero wherever
`n` is parallel to the axis (the poles of a sphere for the usual "up"
axis); two varying points coincide on degenerate geometry.

A vector computed from a stage input (an attribute or varying, a built-in
one such as `gl_Normal` included) is no fixed axis: in `cross(n, t)` with
`t = normalize(cross(n, up))`, `t` is perpendicular to `n` and only the
first cross product is noted.

The note is not given when the shader guards the vector: a comparison of
its `length()` (or `dot(v, v)`) with a bound anywhere in the shader.  A
light vector (a fixed light position minus the surface point) is not
noted: the light does not sit on the surface.

## Example
```glsl
vec3 tangent = normalize(cross(n, vec3(0.0, 1.0, 0.0)));
```

## Use instead
```glsl
vec3 t = cross(n, vec3(0.0, 1.0, 0.0));
if (dot(t, t) < 1e-6) t = cross(n, vec3(1.0, 0.0, 0.0));
vec3 tangent = normalize(t);
```

## Fix safety
No fix: the fallback direction depends on what the vector is for.
"""

from __future__ import annotations

from ...ast import nodes as ast
from ...ast.compare import structurally_equal
from ...ast.visit import walk
from ...diagnostics import Severity
from ..context import RuleContext
from ..dataflow import INPUT, INTERPOLATED, LIGHT_DIRECTION, NORMAL, is_position
from ..lecture._common import shader_flow, text_of
from ._points import is_fixed_point
from ._trace import trace_of

CODE = "W010"
NAME = "normalize-may-vanish"
SEVERITY = Severity.NOTE

_GUARD = ("guard it: compare `dot(v, v)` (or `length(v)`) with a small bound such as `1e-6` and use a "
          "fallback direction when it is smaller, before normalising")


def _normalised(node):
    """The vector ``node`` normalises: ``normalize(v)`` or ``v / length(v)``; else None."""
    if isinstance(node, ast.Call) and node.callee.name == "normalize" and len(node.arguments) == 1:
        return node.arguments[0]
    if (isinstance(node, ast.BinaryOp) and node.op == "/" and isinstance(node.right, ast.Call)
            and node.right.callee.name == "length" and len(node.right.arguments) == 1
            and structurally_equal(node.right.arguments[0], node.left)):
        return node.left
    return None


def _is_projection(node) -> bool:
    """``n * dot(n, t)`` (either order): a vector scaled by a dot product,
    the projection Gram-Schmidt subtracts (``t - n * dot(n, t)``)."""
    if not (isinstance(node, ast.BinaryOp) and node.op == "*"):
        return False
    return any(isinstance(side, ast.Call) and side.callee.name == "dot" for side in (node.left, node.right))


def _varies(flow, node) -> bool:
    """A point that varies over the surface.  A direction (a normal, a light
    direction, or a projection onto one, as in Gram-Schmidt's
    ``t - n * dot(n, t)``) is not a point: such a difference vanishes only
    on degenerate input."""
    facts = flow.facts(node)
    if NORMAL in facts or LIGHT_DIRECTION in facts or _is_projection(node):
        return False
    return (is_position(facts) or INTERPOLATED in facts
            or any(isinstance(f, tuple) and f[0] == INPUT for f in facts))


def _vanishing(flow, trace, vector):
    """``(leaf, why)`` for each definition of ``vector`` that can be zero."""
    for leaf, _ in trace.leaves(vector):
        if isinstance(leaf, ast.Call) and leaf.callee.name == "cross" and len(leaf.arguments) == 2:
            for axis, other in (leaf.arguments, leaf.arguments[::-1]):
                if is_fixed_point(flow, trace, axis) and not is_fixed_point(flow, trace, other) \
                        and not _made_of_stage_inputs(trace, axis):
                    yield leaf, ("`{cross}` is zero wherever `{other}` is parallel to the fixed axis "
                                 "`{axis}`", axis, other)
                    break
        elif isinstance(leaf, ast.BinaryOp) and leaf.op == "-":
            if _varies(flow, leaf.left) and _varies(flow, leaf.right) \
                    and not is_fixed_point(flow, trace, leaf.left) and not is_fixed_point(flow, trace, leaf.right):
                t = trace.type(leaf)
                if t is not None and t.is_vector:
                    yield leaf, ("`{cross}` is zero where the two points coincide", leaf.left, leaf.right)


def _made_of_stage_inputs(trace, node) -> bool:
    """Whether ``node`` is computed from a stage input (an attribute or a
    varying, a built-in one such as ``gl_Normal`` included), through the
    variables it reads: then it is no fixed axis.  ``t`` in ``cross(n, t)``
    made as ``normalize(cross(n, up))`` is perpendicular to ``n`` by
    construction, so that cross product vanishes only where the first did."""
    stack, seen = [node], set()
    while stack:
        current = stack.pop()
        if id(current) in seen:
            continue
        seen.add(id(current))
        for sub in walk(current):
            if type(sub) is not ast.Identifier:
                continue
            symbol = trace.analysis.symbol_of.get(sub)
            if symbol is None:
                continue
            if symbol.storage in ("attribute", "varying", "in"):
                return True
            stack.extend(trace.definitions(sub) or ())
    return False


def _guarded(trace) -> set[int]:
    """Definitions whose length is compared somewhere: ``length(v) < e``, ``dot(v, v) > e``."""
    guarded: set[int] = set()
    for node in trace.nodes_of(ast.BinaryOp):
        if node.op not in ("<", ">", "<=", ">="):
            continue
        for side in (node.left, node.right):
            for leaf, _ in trace.leaves(side):
                if isinstance(leaf, ast.Call) and leaf.callee.name in ("length", "dot") and leaf.arguments:
                    guarded.update(id(inner) for inner, _ in trace.leaves(leaf.arguments[0]))
                    guarded.update(id(inner) for argument in leaf.arguments for inner in walk(argument))
    return guarded


def check(ctx: RuleContext) -> None:
    flow = shader_flow(ctx)
    if flow is None:
        return
    trace = trace_of(ctx.analysis, ctx.unit)
    candidates = [(node, vector) for node in trace.nodes_of(ast.Call, ast.BinaryOp)
                  if (vector := _normalised(node)) is not None]
    if not candidates:
        return
    guarded = _guarded(trace)
    reported: set[int] = set()
    for node, vector in candidates:
        if id(node) in reported:
            continue
        vector_nodes = {id(vector)} | {id(leaf) for leaf, _ in trace.leaves(vector)}
        if vector_nodes & guarded:
            continue
        for leaf, (why, first, second) in _vanishing(flow, trace, vector):
            if id(leaf) in guarded:
                continue
            reported.add(id(node))
            reason = why.format(cross=text_of(ctx, leaf), other=text_of(ctx, second), axis=text_of(ctx, first))
            ctx.report(node.span, f"`{text_of(ctx, node)}` divides by a length that can be zero: {reason}",
                       help=_GUARD)
            break
