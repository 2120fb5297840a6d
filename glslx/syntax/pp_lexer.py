"""Preprocessing tokens, line splicing and the character set.

GLSL 1.10 §3.1: "The source character set used for the OpenGL shading
languages is a subset of ASCII.  It includes the following characters: the
letters a-z, A-Z, and the underscore (_); the numbers 0-9; the symbols
period (.), plus (+), dash (-), slash (/), asterisk (*), percent (%), angled
brackets (< and >), square brackets ([ and ]), parentheses (( and )), braces
({ and }), caret (^), vertical bar (|), ampersand (&), tilde (~), equals
(=), exclamation point (!), colon (:), semicolon (;), comma (,), and
question mark (?); the number sign (#) for preprocessor use; white space:
the space character, horizontal tab, vertical tab, form feed,
carriage-return, and line-feed."  There are no strings, so ``"`` and ``'``
are invalid outside comments.

Line continuation (backslash-newline) is not in the GLSL 1.10, 1.20 or
ES 1.00 specifications, but widely supported (as in C, it is removed before
anything else); :class:`Splicer` removes it and maps offsets back.
"""

from __future__ import annotations

import bisect
import re

# Characters that may appear in active text, except "/", "#" and newline,
# which the scanners handle themselves.
_PUNCT = r".+\-*%<>\[\](){}^|&~=!:;,?"
_WORD = r"A-Za-z0-9_"
_SPACE = r" \t\v\f\r"
ALLOWED_CHARS = _WORD + _PUNCT + _SPACE + r"/#\n"

find_identifiers = re.compile(r"[A-Za-z_][A-Za-z0-9_]*").findall

# One preprocessing token (or a piece of white space / comment) at a time.
TOKEN = re.compile(
    r"(?P<ws>[" + _SPACE + r"]+)"
    r"|(?P<nl>\n)"
    r"|(?P<lc>//[^\n]*)"
    r"|(?P<bc>/\*)"
    r"|(?P<num>\.?[0-9](?:[eE][+-]|[A-Za-z0-9_.])*)"
    r"|(?P<id>[A-Za-z_][A-Za-z0-9_]*)"
    r"|(?P<op><<=|>>=|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||\^\^|\+=|-=|\*=|/=|%=|&=|\^=|\|="
    r"|\#\#|[" + _PUNCT + r"/#])"
    r"|(?P<bad>[^" + ALLOWED_CHARS + r"]+)"
)

#: Exactly one token, used to validate the result of ``##``.
SINGLE_TOKEN = re.compile(
    r"(?:\.?[0-9](?:[eE][+-]|[A-Za-z0-9_.])*|[A-Za-z_][A-Za-z0-9_]*"
    r"|<<=|>>=|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||\^\^|\+=|-=|\*=|/=|%=|&=|\^=|\|=|[" + _PUNCT + r"/])\Z"
)


class Tok:
    """A preprocessing token.

    ``start``/``end`` are offsets in the spliced text (for tokens of a macro
    body, where the ``#define`` wrote them).  ``space`` says white space came
    before it; ``hide`` is the set of macro names that must not expand it
    (C's "painted blue" rule); ``exp`` the expansion that produced it.
    """

    __slots__ = ("kind", "text", "start", "end", "space", "hide", "exp", "depth")

    def __init__(self, kind, text, start, end, space=False, hide=frozenset(), exp=None, depth=0):
        self.kind = kind
        self.text = text
        self.start = start
        self.end = end
        self.space = space
        self.hide = hide
        self.exp = exp
        self.depth = depth  # nesting of ``exp`` (0: not from an expansion)

    def copy(self, hide, exp, space=None, depth=0) -> "Tok":
        return Tok(self.kind, self.text, self.start, self.end, self.space if space is None else space, hide, exp, depth)

    def __repr__(self) -> str:
        return f"Tok({self.kind}, {self.text!r}@{self.start})"


def tokenize_text(text: str) -> list[Tok]:
    """Tokens of a short free-standing text (a ``defines`` value)."""
    out: list[Tok] = []
    space = False
    for m in TOKEN.finditer(text):
        kind = m.lastgroup
        if kind in ("ws", "nl", "lc", "bc"):
            space = True
            continue
        out.append(Tok(kind, m.group(), 0, 0, space))
        space = False
    return out


_SPLICE = re.compile(r"\\\r?\n")
class Splicer:
    """Removes backslash-newline and maps spliced offsets back to the file."""

    def __init__(self, text: str):
        self.cuts: list[int] = []  # spliced offsets where a splice was removed
        self.removed: list[int] = []  # characters removed up to and including each cut
        if "\\" not in text:
            self.text = text
            return
        parts: list[str] = []
        last = 0
        total = 0
        for m in _SPLICE.finditer(text):
            parts.append(text[last : m.start()])
            total_before = m.start() - total
            total += m.end() - m.start()
            self.cuts.append(total_before)
            self.removed.append(total)
            last = m.end()
        parts.append(text[last:])
        self.text = "".join(parts) if self.cuts else text

    def orig(self, offset: int) -> int:
        """Original offset of the character at spliced ``offset``."""
        if not self.cuts:
            return offset
        k = bisect.bisect_right(self.cuts, offset)
        return offset + (self.removed[k - 1] if k else 0)

    def orig_end(self, offset: int) -> int:
        """Original offset for an exclusive end at spliced ``offset``."""
        if not self.cuts or offset <= 0:
            return offset
        return self.orig(offset - 1) + 1

    def cuts_between(self, start: int, end: int) -> list[int]:
        """Cut points strictly inside ``(start, end)``."""
        if not self.cuts:
            return []
        lo = bisect.bisect_right(self.cuts, start)
        hi = bisect.bisect_left(self.cuts, end)
        return self.cuts[lo:hi]
