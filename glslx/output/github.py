"""``github``: GitHub Actions workflow commands, one per diagnostic::

    ::error file=a.frag,line=3,col=1,endLine=3,endColumn=2,title=S001::syntax error: unexpected `}`

Positions are physical; notes become ``::notice``.
"""

from __future__ import annotations

from ..diagnostics import Diagnostic, Severity
from .base import OutputContext, path_of, start_end

_COMMAND = {Severity.ERROR: "error", Severity.WARNING: "warning", Severity.NOTE: "notice"}


def _data(text: str) -> str:
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _property(text: str) -> str:
    return _data(text).replace(":", "%3A").replace(",", "%2C")


def render_one(diagnostic: Diagnostic) -> str:
    start, end = start_end(diagnostic.source, diagnostic.span)
    properties = ",".join([
        f"file={_property(path_of(diagnostic))}",
        f"line={start.line}", f"col={start.column}",
        f"endLine={end.line}", f"endColumn={end.column}",
        f"title={_property(diagnostic.code)}",
    ])
    return f"::{_COMMAND[diagnostic.severity]} {properties}::{_data(diagnostic.message)}"


def render(diagnostics: list[Diagnostic], context: OutputContext) -> str:
    return "".join(render_one(d) + "\n" for d in diagnostics)
