"""Helpers shared by the lecture rules (not a rule: the name starts with ``_``)."""

from __future__ import annotations

from ...ast import nodes as ast
from ..context import RuleContext
from ..dataflow import Flow
from ..flow import flow_of
from ..upstream import upstream_of

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

_LONGEST = 40


def shader_flow(ctx: RuleContext) -> Optional[Flow]:
    """The data flow of the shader, or None when the semantic checker did not
    run; in a linked program its inputs carry what the previous stage wrote
    to them (:mod:`glslx.rules.upstream`)."""
    if ctx.analysis is None:
        return None
    upstream = upstream_of(ctx)
    return flow_of(ctx.analysis, ctx.unit, upstream.seeds(ctx.analysis) if upstream else None)


def text_of(ctx: RuleContext, node) -> str:
    """The source text of ``node``, on one line and shortened for a message."""
    text = " ".join(ctx.source.slice(node.span).split())
    return text if len(text) <= _LONGEST else text[: _LONGEST - 3] + "..."


def once(nodes):
    """Each node once, in source order."""
    seen: dict[int, object] = {}
    for node in nodes:
        seen.setdefault(id(node), node)
    return sorted(seen.values(), key=lambda n: (n.span.start, n.span.end))


def basis_coordinates(ctx: RuleContext) -> set[int]:
    """Ids of the ``dot`` calls that are coordinates of a vector in another
    basis, not cosines: two or more of them as the arguments of one vector
    constructor (``vec3(dot(v, t), dot(v, b), dot(v, n))``), or written to
    two or more components of one variable (``l.x = dot(v, t); l.y = dot(v,
    b);``) -- the move into tangent space of normal mapping, where the
    length of ``v`` is meant and a negative coordinate is right."""
    from ..lighting._trace import trace_of

    found: set[int] = set()
    components: dict = {}
    for node in trace_of(ctx.analysis, ctx.unit).nodes_of(ast.Constructor, ast.Assignment):
        kind = type(node)
        if kind is ast.Constructor:
            dots = [a for a in node.arguments if _is_dot(a)]
            if len(dots) >= 2:
                found.update(id(d) for d in dots)
        elif kind is ast.Assignment and node.op == "=" and _is_dot(node.value):
            target = node.target
            if isinstance(target, ast.FieldAccess) and len(target.field) == 1 and isinstance(target.base, ast.Identifier):
                symbol = ctx.analysis.symbol_of.get(target.base)
                if symbol is not None:
                    components.setdefault(symbol, []).append(node.value)
    for dots in components.values():
        if len(dots) >= 2:
            found.update(id(d) for d in dots)
    return found


def _is_dot(node) -> bool:
    return isinstance(node, ast.Call) and node.callee.name == "dot" and len(node.arguments) == 2

