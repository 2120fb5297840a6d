"""Helpers shared by the lecture rules (not a rule: the name starts with ``_``)."""

from __future__ import annotations

from typing import Optional

from ..context import RuleContext
from ..dataflow import Flow
from ..flow import flow_of

_LONGEST = 40


def shader_flow(ctx: RuleContext) -> Optional[Flow]:
    """The data flow of the shader, or None when the semantic checker did not run."""
    if ctx.analysis is None:
        return None
    return flow_of(ctx.analysis, ctx.unit)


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
