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
from bisect import bisect_right

from ..diagnostics import Diagnostic
from ..records import field, record
from ..source import Expansion, SourceFile, Span
from ..version import Version


@record(frozen=True, slots=True)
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


@record(frozen=True, slots=True)
class ExtensionDirective:
    """``#extension name : behavior``."""

    name: str
    behavior: str
    span: Span


@record(frozen=True, slots=True)
class Pragma:
    """``#pragma ...``, recorded as written."""

    text: str
    span: Span


@record(eq=False)
class Preprocessed:
    """The preprocessor's output text, its map back to the source, and what the directives said."""

    source: SourceFile
    text: str
    pieces: list[Piece]
    version: Version
    version_span: Span | None = None
    extensions: list[ExtensionDirective] = field(default_factory=list)
    pragmas: list[Pragma] = field(default_factory=list)
    diagnostics: list[Diagnostic] = field(default_factory=list)
    #: ``(start, end)`` source offsets of the groups a conditional excluded
    skipped: list[tuple[int, int]] = field(default_factory=list)
    _starts: list[int] | None = field(default=None, repr=False)
    #: (out_start, out_end, orig_start - out_start) of the verbatim piece ``span`` last used:
    #: a range ``low <= start < end <= high`` inside it maps to ``Span(start + delta, end + delta)``
    verbatim_window: tuple[int, int, int] = field(default=(0, 0, 0), repr=False)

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
        """Map an output range onto a :class:`Span` of the original file.

        (What ``_map`` gives for both ends, with one piece lookup when the
        range lies inside one piece, as almost every token's does, and none
        when that is the verbatim piece of the previous call.)
        """
        low, high, delta = self.verbatim_window
        if low <= out_start < out_end <= high:
            return Span(out_start + delta, out_end + delta)
        starts = self._starts
        if starts is None:
            starts = self._starts = [p.out_start for p in self.pieces]
        index = bisect_right(starts, out_start) - 1
        if index < 0:
            start, expansion = 0, None
        else:
            piece = self.pieces[index]
            expansion = piece.expansion
            if expansion is not None:
                start = piece.orig_start
            else:
                start = piece.orig_start + min(out_start - piece.out_start, piece.orig_end - piece.orig_start)
        if out_end <= out_start:
            return Span(start, start, expansion)
        last_offset = out_end - 1
        if index < 0 or (index + 1 < len(starts) and starts[index + 1] <= last_offset):
            index = bisect_right(starts, last_offset) - 1
            if index < 0:
                return Span(start, max(start, 1), expansion)
            piece = self.pieces[index]
        last_expansion = piece.expansion
        if last_expansion is not None:
            end = piece.orig_end
        else:
            end = piece.orig_start + min(last_offset - piece.out_start, piece.orig_end - piece.orig_start) + 1
            if (expansion is None and piece.out_start <= out_start
                    and piece.out_end - piece.out_start == piece.orig_end - piece.orig_start):
                high = piece.out_end if index + 1 == len(starts) else min(piece.out_end, starts[index + 1])
                self.verbatim_window = (piece.out_start, high, piece.orig_start - piece.out_start)
        return Span(start, max(start, end), expansion or last_expansion)
