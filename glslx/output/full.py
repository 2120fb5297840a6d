"""``full``: each diagnostic with its source snippet, carets and labels
(:func:`glslx.diagnostics.render_full`), a blank line after each."""

from __future__ import annotations

from ..diagnostics import Diagnostic, render_full
from . import color
from .base import OutputContext


def render_one(diagnostic: Diagnostic, context: OutputContext) -> str:
    text = render_full(diagnostic)
    if not context.color:
        return text
    head = f"{diagnostic.severity}[{diagnostic.code}]"
    if text.startswith(head):
        coloured = f"{color.severity(str(diagnostic.severity), diagnostic.severity)}[{color.code(diagnostic.code)}]"
        text = coloured + text[len(head):]
    return text


def render(diagnostics: list[Diagnostic], context: OutputContext) -> str:
    return "".join(render_one(d, context) + "\n\n" for d in diagnostics)
