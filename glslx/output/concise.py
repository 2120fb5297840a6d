"""``concise``: one line per diagnostic, ``path:line:col: severity: CODE message``
(:func:`glslx.diagnostics.render_concise`)."""

from __future__ import annotations

from ..diagnostics import Diagnostic, render_concise
from . import color
from .base import OutputContext


def render_one(diagnostic: Diagnostic, context: OutputContext) -> str:
    text = render_concise(diagnostic)
    if not context.color:
        return text
    tail = f"{diagnostic.severity}: {diagnostic.code} {diagnostic.message}"
    if not text.endswith(tail):
        return text
    where = text[: len(text) - len(tail)]
    return (f"{where}{color.severity(str(diagnostic.severity), diagnostic.severity)}: "
            f"{color.code(diagnostic.code)} {diagnostic.message}")


def render(diagnostics: list[Diagnostic], context: OutputContext) -> str:
    return "".join(render_one(d, context) + "\n" for d in diagnostics)
