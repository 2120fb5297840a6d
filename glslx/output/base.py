"""What every output format shares: the run's context and diagnostic positions."""

from __future__ import annotations

import os

from ..diagnostics import Diagnostic, Severity
from ..records import field, record
from ..source import SourceFile, Span


@record(frozen=True)
class OutputContext:
    """What a format may need besides the diagnostics.

    ``table`` maps every known code to ``(name, summary)``; ``color`` is
    whether the text formats may use ANSI colours; ``root`` is the directory
    that relative paths (SARIF URIs) start from.
    """

    table: dict[str, tuple[str, str]] = field(default_factory=dict)
    color: bool = False
    root: str = os.curdir

    def name_of(self, code: str) -> str | None:
        entry = self.table.get(code)
        return entry[0] if entry else None


@record(frozen=True)
class Position:
    """A 1-based physical line and column, and the offset (in characters)."""

    line: int
    column: int
    offset: int

    def as_dict(self) -> dict:
        return {"line": self.line, "column": self.column, "offset": self.offset}


def start_end(source: SourceFile | None, span: Span) -> tuple[Position, Position]:
    """Where ``span`` starts and ends in the file as stored (the end is exclusive).

    Machine-readable formats give physical positions, so that editors and
    code scanning find the text; the text formats give the line ``#line``
    presumes, as compilers do.
    """
    if source is None:
        return Position(1, 1, span.start), Position(1, 1, span.end)
    line, column = source.physical_line_col(span.start)
    end_line, end_column = source.physical_line_col(span.end)
    return Position(line, column, span.start), Position(end_line, end_column, span.end)


def path_of(diagnostic: Diagnostic) -> str:
    return diagnostic.source.path if diagnostic.source else ""


def relative_uri(path: str, root: str = os.curdir) -> str:
    """``path`` relative to ``root``, with forward slashes, percent-encoded."""
    if not path:
        return ""
    if path.startswith("<") and path.endswith(">"):
        return _quote(path.strip("<>"))
    try:
        relative = os.path.relpath(os.path.abspath(path), os.path.abspath(root))
    except ValueError:  # another drive on Windows
        relative = os.path.abspath(path)
    return _quote(relative.replace(os.sep, "/"))


LEVELS = {Severity.ERROR: "error", Severity.WARNING: "warning", Severity.NOTE: "note"}


def record(diagnostic: Diagnostic, context: OutputContext) -> dict:
    """The JSON object of one diagnostic (keys in a stable order)."""
    start, end = start_end(diagnostic.source, diagnostic.span)
    labels = []
    for label in diagnostic.labels:
        source = label.source or diagnostic.source
        label_start, label_end = start_end(source, label.span)
        labels.append({
            "path": source.path if source else "",
            "start": label_start.as_dict(),
            "end": label_end.as_dict(),
            "message": label.message,
        })
    fix = None
    if diagnostic.fix is not None:
        edits = []
        for edit in diagnostic.fix.edits:
            edit_source = edit.source or diagnostic.source
            edit_start, edit_end = start_end(edit_source, edit.span)
            item = {"start": edit_start.as_dict(), "end": edit_end.as_dict(), "content": edit.replacement}
            if edit.source is not None and edit.source is not diagnostic.source:
                item["path"] = edit.source.path  # a fix of both stages: this edit is in the other file
            edits.append(item)
        fix = {"applicability": diagnostic.fix.applicability.value, "message": diagnostic.fix.message or None,
               "edits": edits}
    return {
        "code": diagnostic.code,
        "name": context.name_of(diagnostic.code),
        "severity": str(diagnostic.severity),
        "message": diagnostic.message,
        "path": path_of(diagnostic),
        "start": start.as_dict(),
        "end": end.as_dict(),
        "labels": labels,
        "help": diagnostic.help,
        "fix": fix,
    }


def _quote(path: str) -> str:
    """Percent-encode a relative path for a URI (imported on use: urllib is
    slow to import and only the SARIF and JSON formats need it)."""
    from urllib.parse import quote

    return quote(path)
