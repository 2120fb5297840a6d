"""Diagnostics: what glslx reports, and how it is rendered.

A :class:`Diagnostic` has a stable code (see :mod:`glslx.codes`), a
severity, a primary span, related spans with labels, and help text.  Spans
are offsets; line and column are computed only when rendering, through
``#line`` directives and macro expansions.

Two renderings: :func:`render_full` (source snippet with carets) and
:func:`render_concise` (``path:line:col: severity: CODE message``).
"""

from __future__ import annotations

import enum

from .records import field, record
from .source import SourceFile, Span


class Severity(enum.IntEnum):
    NOTE = 0
    WARNING = 1
    ERROR = 2

    def __str__(self) -> str:
        return self.name.lower()


class Applicability(enum.Enum):
    SAFE = "safe"
    UNSAFE = "unsafe"
    DISPLAY_ONLY = "display-only"


@record(frozen=True, slots=True)
class Edit:
    """Replace ``span`` of the original text with ``replacement``; ``source``
    is set when the edit is in another file than its diagnostic's (a fix of
    both stages of a program)."""

    span: Span
    replacement: str
    source: SourceFile | None = None


@record(frozen=True, slots=True)
class Fix:
    """Edits that resolve a diagnostic, with how safe they are to apply."""

    edits: tuple[Edit, ...]
    applicability: Applicability = Applicability.UNSAFE
    message: str = ""


@record(frozen=True, slots=True)
class Label:
    """A related span with a short explanation; ``source`` is set when the
    span lies in another file (e.g. the other stage of a program)."""

    span: Span
    message: str
    source: SourceFile | None = None


@record(slots=True)
class Diagnostic:
    """One finding: code, severity, message, primary span, labels, help and an optional fix."""

    code: str
    severity: Severity
    message: str
    span: Span
    source: SourceFile | None = None
    labels: list[Label] = field(default_factory=list)
    help: str | None = None
    fix: Fix | None = None

    @property
    def is_error(self) -> bool:
        return self.severity is Severity.ERROR

    def location(self):
        return self.source.location(self.span.start) if self.source else None


class DiagnosticSink:
    """Collects diagnostics for one source; never raises."""

    def __init__(self, source: SourceFile | None = None, limit: int = 1000):
        self.source = source
        self.items: list[Diagnostic] = []
        self.limit = limit
        self.truncated = False

    def report(
        self,
        code: str,
        severity: Severity,
        span: Span,
        message: str,
        *,
        labels: list[Label] | None = None,
        help: str | None = None,
        fix: Fix | None = None,
    ) -> Diagnostic | None:
        if len(self.items) >= self.limit:
            self.truncated = True
            return None
        diagnostic = Diagnostic(code, severity, message, span, self.source, labels or [], help, fix)
        self.items.append(diagnostic)
        return diagnostic

    def error(self, code: str, span: Span, message: str, **kw) -> Diagnostic | None:
        return self.report(code, Severity.ERROR, span, message, **kw)

    def warning(self, code: str, span: Span, message: str, **kw) -> Diagnostic | None:
        return self.report(code, Severity.WARNING, span, message, **kw)

    def note(self, code: str, span: Span, message: str, **kw) -> Diagnostic | None:
        return self.report(code, Severity.NOTE, span, message, **kw)

    @property
    def has_errors(self) -> bool:
        return any(d.is_error for d in self.items)


def sort_key(diagnostic: Diagnostic) -> tuple:
    path = diagnostic.source.path if diagnostic.source else ""
    return (path, diagnostic.span.start, diagnostic.code)


# -- rendering -------------------------------------------------------------


def relocate(diagnostic: Diagnostic) -> Diagnostic:
    """``diagnostic`` with spans inside an ``#include``d file or a prelude
    pointed at that file (see :class:`~glslx.source.Region`), and an
    "included from" label for each ``#include`` line it was reached
    through, innermost first.  Unchanged when nothing lies in a region."""
    source = diagnostic.source
    if source is None or not source.regions:
        return diagnostic
    moved = source.region_at(diagnostic.span.start) is not None
    labels = []
    for label in diagnostic.labels:
        owner = label.source or source
        if owner.regions and owner.region_at(label.span.start) is not None:
            inner, span = _local(owner, label.span)
            labels.append(Label(span, label.message, inner))
        elif moved and label.source is None:
            labels.append(Label(label.span, label.message, source))
        else:
            labels.append(label)
    if not moved:
        if labels == diagnostic.labels:
            return diagnostic
        return Diagnostic(diagnostic.code, diagnostic.severity, diagnostic.message, diagnostic.span, source,
                          labels, diagnostic.help, diagnostic.fix)
    inner, span = _local(source, diagnostic.span)
    region = source.region_at(diagnostic.span.start)
    while region is not None and region.directive is not None:
        where, directive = _local(source, region.directive)
        labels.append(Label(directive, f"included from {where.path}", where))
        region = source.region_at(region.directive.start)
    return Diagnostic(diagnostic.code, diagnostic.severity, diagnostic.message, span, inner, labels,
                      diagnostic.help, None)


def _local(source: SourceFile, span: Span) -> tuple[SourceFile, Span]:
    inner, start = source.resolve(span.start)
    return inner, Span(start, start + len(span), span.expansion)


def _position(source: SourceFile | None, span: Span) -> str:
    if source is None:
        return "<unknown>"
    if source.regions:
        source, span = _local(source, span)
    loc = source.location(span.start)
    prefix = f"{loc.source}:" if loc.source else ""
    return f"{source.path}:{prefix}{loc.line}:{loc.column}"


def render_concise(diagnostic: Diagnostic) -> str:
    """``path:line:col: severity: CODE message``."""
    diagnostic = relocate(diagnostic)
    return f"{_position(diagnostic.source, diagnostic.span)}: {diagnostic.severity}: {diagnostic.code} {diagnostic.message}"


def _snippet(source: SourceFile, span: Span, marker: str, label: str = "", width: int = 0) -> list[str]:
    """The lines that show ``span`` with ``marker`` under it; the gutter is
    ``width`` wide, or as wide as the line number when that is wider (every
    snippet of one diagnostic shares the widest, so their bars line up)."""
    line, column = source.physical_line_col(span.start)
    end_line, end_column = source.physical_line_col(max(span.start, span.end - 1))
    text = source.line_text(line)
    # Keep snippets readable on hostile input (huge lines, control bytes).
    shown = "".join(ch if ch.isprintable() or ch == "\t" else "\ufffd" for ch in text[:200])
    if len(text) > 200:
        shown += " ..."
    width = max(width, len(str(line)))
    gutter = " " * width
    if end_line == line:
        length = max(1, end_column - column + 1)
    else:
        length = max(1, len(text) - column + 1)
    start = min(column - 1, len(shown))
    length = max(1, min(length, len(shown) - start + 1))
    prefix = "".join("\t" if ch == "\t" else " " for ch in shown[:start])
    caret_line = f"{gutter} | {prefix}{marker * length}"
    if label:
        caret_line += f" {label}"
    return [f"{gutter} |", f"{line:>{width}} | {shown}", caret_line]


def _line_width(source: SourceFile, span: Span) -> int:
    return len(str(source.physical_line_col(span.start)[0]))


def render_full(diagnostic: Diagnostic) -> str:
    """Multi-line form with source snippets, carets and labels::

        error[E102]: operands of `+` must be numeric
         --> blur.frag:3:14
          |
        3 | varying vec3 vUv;
          |              ^^^
    """
    diagnostic = relocate(diagnostic)
    lines = [f"{diagnostic.severity}[{diagnostic.code}]: {diagnostic.message}"]
    source = diagnostic.source
    shown = [(label.source or source, label) for label in diagnostic.labels if (label.source or source) is not None]
    width = max([_line_width(s, label.span) for s, label in shown]
                + ([_line_width(source, diagnostic.span)] if source is not None else []), default=1)
    margin = " " * width  # the arrows and notes line up with the gutter's bar, as rustc's and ruff's do
    lines.append(f"{margin}--> {_position(source, diagnostic.span)}")
    if source is not None and source.text:  # an empty text (a file not read, or empty) has no line to show
        lines.extend(_snippet(source, diagnostic.span, "^", width=width))
    for label_source, label in shown:
        if label.source is not None and label.source is not source:
            lines.append(f"{margin}::: {_position(label_source, label.span)}")
        lines.extend(_snippet(label_source, label.span, "-", label.message, width=width))
    expansion = diagnostic.span.expansion
    if expansion is not None and source is not None:
        root = source.including or source
        for exp in expansion.chain():
            where = f" (defined at {_position(root, exp.definition)})" if exp.definition else ""
            lines.append(f"{margin} = note: in expansion of macro `{exp.macro}`{where}")
    if diagnostic.help:
        lines.append(f"{margin} = help: {diagnostic.help}")
    return "\n".join(lines)
