"""Non-overlapping text edits on the original source.

Rewrites return :class:`~glslx.diagnostics.Edit` values whose spans index
the ORIGINAL text, so comments, layout and preprocessor directives that no
rewrite touches come through unchanged.  Two edits may not overlap; two
insertions at one offset are applied in the order given.  An overlap is a
bug in a rewrite, so :func:`apply_edits` raises :class:`OverlappingEdits`.

>>> from glslx.source import Span
>>> apply_edits("a b c", [Edit(Span(2, 3), "x"), Edit(Span(0, 0), "// ")])
'// a x c'
"""

from __future__ import annotations

from ..diagnostics import Edit
from ..source import Span

__all__ = ["Edit", "OverlappingEdits", "apply_edits", "normalise"]


class OverlappingEdits(AssertionError):
    def __init__(self, first: Edit, second: Edit):
        super().__init__(f"edits overlap: {first.span.start}-{first.span.end} {first.replacement!r} "
                         f"and {second.span.start}-{second.span.end} {second.replacement!r}")
        self.first, self.second = first, second


def normalise(edits: list[Edit]) -> list[Edit]:
    """Sorted by position (insertions keep their order), exact duplicates
    dropped; raises :class:`OverlappingEdits`."""
    indexed = sorted(enumerate(edits), key=lambda p: (p[1].span.start, p[1].span.end > p[1].span.start, p[0]))
    out: list[Edit] = []
    seen: set[tuple[int, int, str]] = set()
    for _, edit in indexed:
        key = (edit.span.start, edit.span.end, edit.replacement)
        if key in seen and edit.span.end > edit.span.start:
            continue
        seen.add(key)
        if out:
            last = out[-1]
            if edit.span.start < last.span.end:
                raise OverlappingEdits(last, edit)
            if (edit.span.start == last.span.start and last.span.end > last.span.start
                    and edit.span.end > edit.span.start):
                raise OverlappingEdits(last, edit)
        out.append(edit)
    return out


def apply_edits(text: str, edits: list[Edit]) -> str:
    """``text`` with every edit applied (spans refer to ``text``)."""
    parts: list[str] = []
    position = 0
    for edit in normalise(edits):
        if edit.span.end > len(text):
            raise ValueError(f"edit past the end of the text: {edit.span}")
        parts.append(text[position:edit.span.start])
        parts.append(edit.replacement)
        position = edit.span.end
    parts.append(text[position:])
    return "".join(parts)


def insertion(offset: int, text: str) -> Edit:
    return Edit(Span(offset, offset), text)
