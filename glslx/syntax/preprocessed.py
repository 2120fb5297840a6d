"""The preprocessor's output: text for the lexer plus a map back to the source.

The preprocessor writes the text the parser lexes (directives removed,
comments replaced by a space, macros expanded) and records, for each piece of
that text, where it came from.  A verbatim piece maps offset for offset onto
the original file; a piece produced by a macro expansion maps, as a whole,
onto the span of the outermost invocation and remembers the
:class:`~glslx.source.Expansion`.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass, field

from ..diagnostics import Diagnostic
from ..source import Expansion, SourceFile, Span
from ..version import Version


@dataclass(frozen=True, slots=True)
class Piece:
    """Output ``[out_start, out_end)`` came from original ``[orig_start, orig_end)``.

    With ``expansion`` None the piece is verbatim (same length both sides);
    otherwise every offset in it maps to the invocation span.
    """

    out_start: int
    out_end: int
    orig_start: int
    orig_end: int
    expansion: Expansion | None = None


@dataclass(frozen=True, slots=True)
class ExtensionDirective:
    name: str
    behavior: str
    span: Span


@dataclass(frozen=True, slots=True)
class Pragma:
    text: str
    span: Span


@dataclass(eq=False)
class Preprocessed:
    source: SourceFile
    text: str
    pieces: list[Piece]
    version: Version
    version_span: Span | None = None
    extensions: list[ExtensionDirective] = field(default_factory=list)
    pragmas: list[Pragma] = field(default_factory=list)
    diagnostics: list[Diagnostic] = field(default_factory=list)
    _starts: list[int] | None = field(default=None, repr=False)

    def _piece_at(self, out_offset: int) -> Piece | None:
        if self._starts is None:
            self._starts = [p.out_start for p in self.pieces]
        index = bisect.bisect_right(self._starts, out_offset) - 1
        if index < 0:
            return None
        return self.pieces[index]

    def _map(self, out_offset: int, *, end: bool) -> tuple[int, Expansion | None]:
        piece = self._piece_at(out_offset)
        if piece is None:
            return 0, None
        if piece.expansion is not None:
            return (piece.orig_end if end else piece.orig_start), piece.expansion
        delta = min(out_offset - piece.out_start, piece.orig_end - piece.orig_start)
        return piece.orig_start + delta, None

    def original_offset(self, out_offset: int) -> int:
        return self._map(out_offset, end=False)[0]

    def span(self, out_start: int, out_end: int) -> Span:
        """Map an output range onto a :class:`Span` of the original file."""
        start, expansion = self._map(out_start, end=False)
        if out_end <= out_start:
            return Span(start, start, expansion)
        last, last_expansion = self._map(out_end - 1, end=True)
        end = last if last_expansion is not None else last + 1
        return Span(start, max(start, end), expansion or last_expansion)
