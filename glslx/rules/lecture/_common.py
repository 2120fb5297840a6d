"""Helpers shared by the lecture rules (not a rule: the name starts with ``_``)."""

from __future__ import annotations

from typing import Optional

from ..context import RuleContext
from ..dataflow import Flow
from ..flow import flow_of
from ..upstream import upstream_of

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
