"""Building link diagnostics: one side primary, the other a labelled span.

STYLE: "Each mismatch shows both sides" -- the primary span lies in one
shader and a :class:`~glslx.diagnostics.Label` with ``source=`` points into
the other.
"""

from __future__ import annotations

from ..diagnostics import Diagnostic, Label, Severity
from ..frontend import FrontEnd
from ..source import Span

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

STAGE_NOUN = {"vertex": "vertex", "fragment": "fragment", "geometry": "geometry"}


def stage_word(shader: FrontEnd) -> str:
    return STAGE_NOUN.get(shader.stage or "fragment", shader.stage or "fragment")


def label(shader: FrontEnd, span: Span, message: str) -> Label:
    return Label(span, message, source=shader.source)


def diagnostic(
    code: str,
    severity: Severity,
    shader: FrontEnd,
    span: Span,
    message: str,
    *,
    labels: Optional[list[Label]] = None,
    help: str,
) -> Diagnostic:
    return Diagnostic(code, severity, message, span, shader.source, labels or [], help)


def error(code: str, shader: FrontEnd, span: Span, message: str, **kw) -> Diagnostic:
    return diagnostic(code, Severity.ERROR, shader, span, message, **kw)


def warning(code: str, shader: FrontEnd, span: Span, message: str, **kw) -> Diagnostic:
    return diagnostic(code, Severity.WARNING, shader, span, message, **kw)


def start_of(shader: FrontEnd) -> Span:
    """A span for a finding about a whole shader: ``main``'s name if it has
    one, else the start of the file."""
    main = shader.analysis.main if shader.analysis is not None else None
    if main is not None and main.definition is not None:
        return main.definition.prototype.name_span
    return Span(0, 0)
