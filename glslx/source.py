"""Source text, spans and locations.

A :class:`SourceFile` owns the decoded text of one shader.  Every token and AST
node carries a :class:`Span` of offsets into that text; line and column are
only computed when a diagnostic is rendered, and they honour ``#line``
directives recorded by the preprocessor.

Offsets index the decoded text (code points).  GLSL sources are ASCII, where
code points and bytes coincide; :meth:`SourceFile.byte_offset` converts for
formats that want bytes.
"""

from __future__ import annotations

import bisect
import re

from .records import field, record

_LONE_CR = re.compile(r"\r(?!\n)")


def lone_carriage_returns_as_newlines(text: str) -> str:
    """``text`` with each carriage return that no line-feed follows read as
    a line-feed (same length, so offsets stay).  GLSL 1.10 §3.1: lines "are
    terminated by carriage-return or line-feed.  If both are used together,
    it will count as only a single line termination" (glslang agrees: a
    ``//`` comment or a directive ends at a lone carriage return)."""
    return _LONE_CR.sub("\n", text) if "\r" in text else text


@record(frozen=True, slots=True)
class Expansion:
    """Where a macro expansion came from.

    ``invocation`` is the span of the macro use (name and arguments) in the
    original file, ``definition`` the span of the macro's ``#define``.
    ``parent`` is the expansion this one happened inside, for nested macros.
    """

    macro: str
    definition: "Span | None"
    invocation: "Span"
    parent: "Expansion | None" = None

    def chain(self) -> list["Expansion"]:
        """This expansion and its parents, innermost first."""
        out: list[Expansion] = []
        node: Expansion | None = self
        while node is not None:
            out.append(node)
            node = node.parent
        return out


@record(frozen=True, slots=True, init=False)
class Span:
    """Half-open range ``[start, end)`` of offsets into a :class:`SourceFile`.

    Text produced by a macro expansion maps to the span of the outermost
    invocation; ``expansion`` then records which macro produced it.
    A span whose end is before its start is rejected (``ValueError``).
    """

    start: int
    end: int
    expansion: Expansion | None = None

    def __init__(self, start: int, end: int, expansion: Expansion | None = None) -> None:
        # Hand-written (the fields are set through their slot descriptors):
        # spans are made for every token and node, and the generated frozen
        # ``__init__`` costs about twice as much.
        if end < start:
            raise ValueError(f"span end {end} before start {start}")
        _set_start(self, start)
        _set_end(self, end)
        _set_expansion(self, expansion)

    def join(self, other: "Span") -> "Span":
        """The smallest span covering both (keeps this span's expansion)."""
        return Span(min(self.start, other.start), max(self.end, other.end), self.expansion or other.expansion)

    def __len__(self) -> int:
        return self.end - self.start


_set_start = Span.start.__set__
_set_end = Span.end.__set__
_set_expansion = Span.expansion.__set__


@record(frozen=True, slots=True)
class LineDirective:
    """A ``#line`` directive: the line starting at ``offset`` is numbered
    ``line`` and belongs to source string ``source`` (None: unchanged)."""

    offset: int
    line: int
    source: int | None


@record(frozen=True, slots=True)
class Location:
    """A rendered position: 1-based line and column.

    ``line`` is the presumed line (after ``#line``); ``physical_line`` the
    line in the file as stored.  ``source`` is the GLSL source-string number
    set by ``#line L S`` (0 by default).
    """

    line: int
    column: int
    physical_line: int
    source: int = 0


@record(frozen=True, slots=True)
class Region:
    """Text the preprocessor read from another file into this one: an
    ``#include``d file or a prelude.

    Offsets from ``base`` up to ``base + len(source.text)`` belong to
    ``source``; bases lie past the end of the including file's text, so
    every span keeps one offset space.  ``directive`` is the span of the
    ``#include`` line (in that same space; None for a prelude).
    """

    base: int
    source: "SourceFile"
    directive: "Span | None"
    kind: str = "include"  # or "prelude"


@record(eq=False)
class SourceFile:
    """The text of one shader and how to turn offsets into locations."""

    path: str
    text: str
    line_directives: list[LineDirective] = field(default_factory=list)
    _line_starts: list[int] | None = field(default=None, repr=False)
    #: files read into this one by the preprocessor (``#include``, preludes), by base
    regions: list[Region] = field(default_factory=list)
    #: for an included file or prelude: the shader whose span space holds its regions
    including: "SourceFile | None" = field(default=None, repr=False)

    def region_at(self, offset: int) -> "Region | None":
        """The included file or prelude that ``offset`` lies in (None: this file)."""
        regions = self.regions
        if not regions or offset <= len(self.text):
            return None
        index = bisect.bisect_right([r.base for r in regions], offset) - 1
        return regions[index] if index >= 0 else None

    def resolve(self, offset: int) -> tuple["SourceFile", int]:
        """The file ``offset`` lies in and the offset within that file."""
        region = self.region_at(offset)
        if region is None:
            return self, offset
        return region.source, offset - region.base

    @classmethod
    def from_bytes(cls, path: str, data: bytes) -> "SourceFile":
        """Decode UTF-8; undecodable bytes become lone surrogates (one code
        point per byte), so nothing is lost and the lexer reports them."""
        return cls(path, data.decode("utf-8", errors="surrogateescape"))

    @property
    def line_starts(self) -> list[int]:
        if self._line_starts is None:
            starts = [0]
            text = self.text
            if "\r" in text:  # a lone carriage return ends a line too (GLSL 1.10 §3.1)
                text = lone_carriage_returns_as_newlines(text)
            find = text.find
            i = find("\n")
            while i != -1:
                starts.append(i + 1)
                i = find("\n", i + 1)
            self._line_starts = starts
        return self._line_starts

    def physical_line_col(self, offset: int) -> tuple[int, int]:
        """1-based physical line and column of ``offset``."""
        starts = self.line_starts
        index = bisect.bisect_right(starts, offset) - 1
        return index + 1, offset - starts[index] + 1

    def location(self, offset: int) -> Location:
        """Location of ``offset``, with ``#line`` directives applied (in the
        included file or prelude when it lies in one)."""
        if self.regions and offset > len(self.text):
            inner, local = self.resolve(offset)
            if inner is not self:
                return inner.location(local)
        line, column = self.physical_line_col(offset)
        source = 0
        presumed = line
        if self.line_directives:
            keys = [d.offset for d in self.line_directives]
            index = bisect.bisect_right(keys, offset) - 1
            if index >= 0:
                for directive in self.line_directives[: index + 1]:
                    if directive.source is not None:
                        source = directive.source
                directive = self.line_directives[index]
                directive_line, _ = self.physical_line_col(directive.offset)
                presumed = directive.line + (line - directive_line)
        return Location(presumed, column, line, source)

    def line_text(self, physical_line: int) -> str:
        """The text of a physical line, without its newline."""
        starts = self.line_starts
        start = starts[physical_line - 1]
        end = starts[physical_line] - 1 if physical_line < len(starts) else len(self.text)
        return self.text[start:end].rstrip("\r")

    def byte_offset(self, offset: int) -> int:
        """Byte offset in the UTF-8 encoding of the text."""
        return len(self.text[:offset].encode("utf-8", errors="surrogateescape"))

    def slice(self, span: Span) -> str:
        if self.regions and span.start > len(self.text):
            inner, local = self.resolve(span.start)
            if inner is not self:
                return inner.text[local : local + len(span)]
        return self.text[span.start : span.end]
