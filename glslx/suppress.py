"""Inline suppressions: comments that silence diagnostics.

======================================  =============================================
comment                                 silences
======================================  =============================================
``// glslx: ignore[W007, E102]``        those codes on this line
``// glslx: ignore-next-line[W007]``    those codes on the next line
``// glslx: disable[W007]``             those codes from here to a matching
``// glslx: enable[W007]``              ``enable`` (or to the end of the file)
``// glslx: file-ignore[W007]``         those codes in the whole file
``// noqa: W007, W001``                 an alias of ``glslx: ignore[...]``
``// noqa``                             every code on this line
======================================  =============================================

Codes may also be given by name (``ignore[bool-uniform]``).  A directive
starts a comment (``//`` or ``/* */``), or follows another ``//`` inside one
(``// set with glUniform1i // glslx: ignore[W007]``); text after the closing
``]`` is free.  A diagnostic is matched by the *physical* line of its span's
start, whatever ``#line`` says.

The preprocessor drops comments, so the raw text is scanned here.
Suppressions that silence nothing, name unknown codes, or cannot be parsed
are reported with the codes in :data:`CODES`.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable

from .codes import declare
from .diagnostics import Diagnostic, Severity
from .records import field, record
from .source import SourceFile, Span

CODES: dict[str, tuple[str, str]] = declare(__name__, {
    "W090": ("unused-suppression", "a suppression comment that silences nothing"),
    "W091": ("unknown-suppression-code", "a suppression comment names a code glslx does not have"),
    "W092": ("malformed-suppression", "a `glslx:` or `noqa` comment that cannot be parsed"),
    "W093": ("unmatched-enable", "`glslx: enable[...]` for a code that no `disable` turned off"),
    "W094": ("silenced-error", "an error of compilation or linking is silenced by an ignore or a suppression comment (note)"),
})

KINDS = ("ignore", "ignore-next-line", "disable", "enable", "file-ignore")

_GLSLX = re.compile(r"glslx\s*:\s*(?P<rest>.*)", re.DOTALL)
_GLSLX_DIRECTIVE = re.compile(r"(?P<kind>[a-z-]+)\s*\[(?P<codes>[^\]\n]*)\]")
_NOQA = re.compile(r"noqa\b(?P<colon>\s*:\s*(?P<codes>[A-Za-z0-9_,\s-]*))?", re.IGNORECASE)
_CODE_LIST_ITEM = re.compile(r"[A-Za-z][A-Za-z0-9-]*")


@record(frozen=True)
class Comment:
    """A comment's body (without ``//``, ``/*``, ``*/``) and where it starts."""

    text: str
    start: int  # offset of the body in the file
    block: bool


def comments(text: str) -> list[Comment]:
    """The ``//`` and ``/* */`` comments of ``text``, in order.

    GLSL has no string literals, so a ``//`` starts a comment anywhere
    outside a block comment.  A backslash-newline continues a ``//``
    comment onto the next line, as in C.
    """
    found: list[Comment] = []
    i, n = 0, len(text)
    while i < n:
        slash = text.find("/", i)
        if slash == -1 or slash + 1 >= n:
            break
        follower = text[slash + 1]
        if follower == "/":
            end = slash + 2
            while True:
                newline = text.find("\n", end)
                if newline == -1:
                    end = n
                    break
                if text[newline - 1] == "\\" or text[newline - 2 : newline] == "\\\r":
                    end = newline + 1
                    continue
                end = newline
                break
            found.append(Comment(text[slash + 2 : end], slash + 2, False))
            i = end
        elif follower == "*":
            close = text.find("*/", slash + 2)
            end = n if close == -1 else close
            found.append(Comment(text[slash + 2 : end], slash + 2, True))
            i = n if close == -1 else close + 2
        else:
            i = slash + 1
    return found


@record(eq=False)
class Suppression:
    """One parsed directive.  ``codes`` are resolved codes; an empty tuple
    with kind ``ignore`` is a blanket ``// noqa``.  ``lines`` is the range
    of physical lines it covers (inclusive; None: the whole file)."""

    kind: str
    codes: tuple[str, ...]
    span: Span
    line: int
    lines: tuple[int, int] | None = None
    used: set[str] = field(default_factory=set)

    @property
    def blanket(self) -> bool:
        return not self.codes

    def covers(self, line: int) -> bool:
        return self.lines is None or self.lines[0] <= line <= self.lines[1]


@record(frozen=True)
class _Directive:
    kind: str
    names: tuple[tuple[str, Span], ...]
    span: Span


def _directives(comment: Comment, problems: list[tuple[str, Span, str]]) -> list[_Directive]:
    """The directives in one comment; malformed ones go to ``problems``."""
    found: list[_Directive] = []
    body = comment.text
    offset = 0
    for segment in body.split("//") if not comment.block else [body]:
        stripped = segment.lstrip(" \t*")
        start = comment.start + offset + (len(segment) - len(stripped))
        offset += len(segment) + 2
        if stripped.lower().startswith("glslx") and _GLSLX.match(stripped):
            rest = _GLSLX.match(stripped).group("rest")
            rest_start = start + (len(stripped) - len(rest))
            match = _GLSLX_DIRECTIVE.match(rest)
            if match is None or match.group("kind") not in KINDS:
                end = rest.find("\n")
                shown = (rest if end == -1 else rest[:end]).strip()
                span = Span(start, rest_start + len(shown))
                problems.append(("W092", span, f"cannot parse the suppression `glslx: {shown}`; "
                                 f"use one of {', '.join(k + '[CODE]' for k in KINDS)}"))
                continue
            span = Span(start, rest_start + match.end())
            names = _names(match.group("codes"), rest_start + match.start("codes"))
            if not names:
                problems.append(("W092", span, f"`glslx: {match.group('kind')}[]` names no code"))
                continue
            found.append(_Directive(match.group("kind"), names, span))
        elif stripped[:4].lower() == "noqa":
            match = _NOQA.match(stripped)
            if match is None:
                continue  # "noqaxyz": prose, not a directive
            span = Span(start, start + match.end())
            if match.group("colon"):
                names = _names(match.group("codes"), start + match.start("codes"))
                if not names:
                    problems.append(("W092", span, "`noqa:` names no code; write `// noqa: CODE` or a bare `// noqa`"))
                    continue
                found.append(_Directive("ignore", names, span))
            else:
                found.append(_Directive("ignore", (), span))
    return found


def _names(text: str, start: int) -> tuple[tuple[str, Span], ...]:
    return tuple(
        (m.group(0), Span(start + m.start(), start + m.end()))
        for m in _CODE_LIST_ITEM.finditer(text)
    )


@record(eq=False)
class Suppressions:
    """The suppressions of one file, and the problems found in them."""

    source: SourceFile
    items: list[Suppression]
    problems: list[Diagnostic]

    def suppresses(self, diagnostic: Diagnostic) -> bool:
        """Whether ``diagnostic`` is silenced (and mark the suppression used)."""
        if diagnostic.source is not self.source and (
            diagnostic.source is None or diagnostic.source.path != self.source.path
        ):
            return False
        line, _ = self.source.physical_line_col(diagnostic.span.start)
        silenced = False
        for item in self.items:
            if item.kind == "enable" or not item.covers(line):
                continue
            if item.blanket:
                item.used.add("*")
                silenced = True
            elif diagnostic.code in item.codes:
                item.used.add(diagnostic.code)
                silenced = True
        return silenced


def parse_suppressions(source: SourceFile, table: dict[str, tuple[str, str]]) -> Suppressions:
    """Every suppression in ``source``; ``table`` maps known codes to (name, summary)."""
    names_to_codes = {name: code for code, (name, _) in table.items()}
    raw: list[tuple[str, Span, str]] = []
    items: list[Suppression] = []
    open_regions: dict[str, Suppression] = {}
    for comment in comments(source.text):
        if "glslx" not in comment.text.lower() and "noqa" not in comment.text.lower():
            continue
        for directive in _directives(comment, raw):
            codes: list[str] = []
            for name, span in directive.names:
                code = name.upper() if name.upper() in table else names_to_codes.get(name.lower())
                if code is None:
                    raw.append(("W091", span, _unknown(name, table)))
                elif code not in codes:
                    codes.append(code)
            if directive.names and not codes:
                continue
            line, _ = source.physical_line_col(directive.span.start)
            item = Suppression(directive.kind, tuple(codes), directive.span, line)
            if directive.kind == "ignore":
                item.lines = (line, line)
            elif directive.kind == "ignore-next-line":
                item.lines = (line + 1, line + 1)
            elif directive.kind == "disable":
                item.lines = (line, len(source.line_starts))
                for code in codes:
                    open_regions.setdefault(code, item)
            elif directive.kind == "enable":
                for code in codes:
                    region = open_regions.pop(code, None)
                    if region is None:
                        raw.append(("W093", directive.span, f"`enable[{code}]` without an earlier `disable[{code}]`"))
                    else:
                        _close(region, code, line, items)
            items.append(item)
    problems = [Diagnostic(code, Severity.WARNING, message, span, source) for code, span, message in raw]
    return Suppressions(source, items, problems)


def _close(region: Suppression, code: str, line: int, items: list[Suppression]) -> None:
    """End ``region``'s cover of ``code`` at ``line``.  A region that
    disabled several codes is split so each code ends where it is enabled."""
    if region.codes == (code,):
        region.lines = (region.lines[0], line)
        return
    region.codes = tuple(c for c in region.codes if c != code)
    items.append(Suppression("disable", (code,), region.span, region.line, (region.line, line)))


def _unknown(name: str, table: dict[str, tuple[str, str]]) -> str:
    words = list(table) + [n for n, _ in table.values()]
    import difflib  # only for a suggestion on an unknown code

    close = difflib.get_close_matches(name, words, n=2, cutoff=0.6)
    hint = f"; did you mean {' or '.join(close)}?" if close else ""
    return f"the suppression names an unknown code `{name}`{hint}"


def apply_suppressions(
    source: SourceFile,
    diagnostics: Iterable[Diagnostic],
    *,
    table: dict[str, tuple[str, str]],
    is_enabled: Callable[[str], bool] = lambda code: True,
    report_unused: Callable[[str], bool] = lambda code: True,
) -> tuple[list[Diagnostic], int]:
    """Drop the suppressed diagnostics and add the suppressions' own.

    ``is_enabled(code)`` says whether a code is selected: a suppression of an
    unselected code silences nothing but is not reported as unused, and the
    suppressions' own diagnostics are only added when their code is
    selected.  ``report_unused(code)`` says whether a code *could* have been
    reported in this file (lint codes cannot when the file has errors).
    Returns the remaining diagnostics and how many were suppressed.
    """
    suppressions = parse_suppressions(source, table)
    kept: list[Diagnostic] = []
    silenced = 0
    for diagnostic in diagnostics:
        if suppressions.suppresses(diagnostic):
            silenced += 1
        else:
            kept.append(diagnostic)
    own = list(suppressions.problems)
    for item in suppressions.items:
        if item.kind == "enable":
            continue
        if item.blanket:
            if not item.used:
                own.append(Diagnostic("W090", Severity.WARNING, "unused `noqa`: nothing on this line is reported",
                                      item.span, source, help="remove the comment",
                                      fix=unused_suppression_fix(source, item, item.codes, table)))
            continue
        unused = [c for c in item.codes if c not in item.used and is_enabled(c) and report_unused(c)]
        if unused:
            listed = ", ".join(f"{c} ({table[c][0]})" if c in table else c for c in unused)
            where = {"file-ignore": "in this file", "disable": "in this region",
                     "ignore-next-line": "on the next line"}.get(item.kind, "on this line")
            own.append(Diagnostic("W090", Severity.WARNING, f"unused suppression: no {listed} {where}",
                                  item.span, source, help="remove the code from the comment",
                                  fix=unused_suppression_fix(source, item, unused, table)))
    # The suppressions' own findings obey the selection and `file-ignore` (only).
    file_wide = {c for item in suppressions.items if item.kind == "file-ignore" for c in item.codes}
    for diagnostic in own:
        if is_enabled(diagnostic.code) and diagnostic.code not in file_wide:
            kept.append(diagnostic)
    return kept, silenced


def unused_suppression_fix(source: SourceFile, item: Suppression, unused, table):
    """W090's safe fix: drop the unused codes from the directive, or the
    directive when none is left (the whole comment, or the whole line when
    the comment is alone on it)."""
    from .fix.suppression import remove_codes

    return remove_codes(source, item.span, set(unused), table)
