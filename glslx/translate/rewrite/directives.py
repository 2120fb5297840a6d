"""Preprocessor text the target reads differently from the source.

* ``__VERSION__`` in ``#if``/``#elif``: GLSL 1.10 §3.3 "``__VERSION__``
  will substitute a decimal integer reflecting the version number of the
  OpenGL shading language".  Once ``#version`` is rewritten, a test such as
  ``#if __VERSION__ >= 130`` / ``#error`` would take the other branch, so
  the source's version number is written in its place and the translation
  keeps the branches the source compiled.
* ``GL_ES`` in ``#if``/``#elif``/``#ifdef``/``#ifndef``: ES 1.00 §3.4
  "``GL_ES`` will be defined and set to 1" in GLSL ES and not in desktop
  GLSL, so a translation between them would switch ``#ifdef GL_ES``
  branches; the test is written as the source evaluated it (``#ifdef
  GL_ES`` -> ``#if 0`` for a desktop source, ``defined(GL_ES)`` -> ``0``).
  The same for the macro of an extension that is core in the target: "each
  extension ... the extension name is defined as a macro" where it is
  supported, but once the functionality is core a compiler need not define
  it (ES 3.00 has ``fwidth`` without ``GL_OES_standard_derivatives``), so
  ``#ifdef GL_OES_standard_derivatives`` in an ES 1.00 source becomes
  ``#if 1`` and keeps the derivative branch.
* A number glslang's scanner rejects in a directive or a skipped group:
  an integer literal beyond 32 bits ("numeric literal too big"), ``0x``
  without a digit, an octal literal with an 8 or 9, an exponent without a
  digit (``1e``, ``1.0e+``).  GLSL 1.10 §3.3 has the preprocessor work on
  tokens, and a group a conditional excludes, or a macro body never
  expanded, has no meaning; glslx reports such a number only where it
  reaches the compiler (S001, S007, P033, P037, P060), but glslang rejects
  it anywhere outside a comment, so it becomes ``0``.
* ``#line N``: GLSL 1.10 §3.3 "After processing this directive (including
  its new-line), the implementation will behave as if it is compiling at
  line number line+1"; GLSL 3.30 §3.3 and the ES versions (as glslang reads
  them) "at line number line": a desktop source's ``#line N`` becomes
  ``#line N+1``, so ``__LINE__`` and the driver's line numbers stay those
  of the source.
* Extra tokens after ``#endif``, ``#else``, ``#ifdef NAME``, ``#ifndef
  NAME`` and ``#undef NAME``: glslx warns (P021) as C compilers do, but
  glslang rejects them in 3.30 and later, so they become a comment.
* ``#pragma optimize`` and ``#pragma debug`` in a form other than
  ``(on)``/``(off)``: GLSL 1.10 §3.3 "If an implementation does not
  recognize the tokens following #pragma, then it will ignore that pragma",
  and Mesa does; glslang rejects it, so glslx warns (P090) and the
  translation makes the line a comment, which every compiler ignores.
* ``#pragma STDGL invariant(all)`` in a fragment shader: GLSL ES 1.00
  §4.6.1 allows it, but GLSL 1.20 §4.6.1 and later, and GLSL ES 3.00
  §4.6.1, say "It is an error to use this pragma in a fragment shader"
  (Mesa rejects it; glslang ignores pragmas), so in every target the line
  becomes a comment and the translation notes say so.  The pragma stays in
  a vertex shader, where it is valid in every target.
* Backslash-newline: "line continuation" is in GLSL 4.20 §3.2 and ES 3.00
  §3.1, not in 3.30 or 4.10 (glslang rejects it there).  glslx splices it
  in every version, as C does, so the translation writes the spliced
  meaning out: a continued ``//`` comment goes on as ``//`` on the next
  line, a continued directive is joined into one line (the newlines it
  spanned follow it, so later lines keep their numbers), and elsewhere the
  backslash goes.  Before ``#version`` and inside it this is done for every
  target: "The #version directive must occur in a shader before anything
  else, except for comments and white space" (GLSL 1.10 §3.3), and glslang
  does not splice there (a lone backslash line before ``#version`` is
  "#version must occur first in shader" even in 4.50).
* A UTF-8 byte-order mark opening the file (skipped by the front end with
  note X007) is not written: glslang and drivers reject it.
* Vertical tab and form feed: white space in GLSL 1.10 §3.1 ("the space
  character, horizontal tab, vertical tab, form feed, carriage-return, and
  line-feed"), but glslang rejects them as unexpected tokens outside
  comments, so each becomes a space.
"""

from __future__ import annotations

import re

from ...source import Span, lone_carriage_returns_as_newlines
from ...syntax.pp_directives import invariant_all_is_error_in_fragment, is_invariant_all
from ...syntax.pp_extensions import KNOWN_EXTENSIONS, is_supported
from ..context import ProgramContext, StageContext
from ..edits import insertion
from .extensions import is_core
from .version import leading_comments_end

# GLSL 1.10 §3.1: lines "are terminated by carriage-return or line-feed";
# glslang splices a backslash before a lone carriage return too (glslx's
# front end ends lines at line-feeds only)
_EOL = re.compile(r"\r\n?|\n")
_EXTRA_AFTER = {"endif": 0, "else": 0, "ifdef": 1, "ifndef": 1, "undef": 1}
_WORD = re.compile(r"[A-Za-z_][A-Za-z0-9_]*|[0-9][A-Za-z0-9_]*|\S")


def scan(text: str):
    """``(continuations, comments, directives, odd_spaces)`` of ``text``:
    continuations as ``(offset, eol_length, context)`` with context one of
    "line-comment", "block-comment", "directive", "code"; comments and
    directives as ``(start, end)`` offsets; odd_spaces the offsets of
    vertical tabs and form feeds outside comments."""
    continuations, comments, directives = [], [], []
    odd_spaces: list[int] = []
    i, n = 0, len(text)
    state, comment_start = "code", 0
    at_line_start, directive_start = True, None
    while i < n:
        c = text[i]
        if c == "\\":
            m = _EOL.match(text, i + 1)
            if m:
                context = state if state != "code" else ("directive" if directive_start is not None else "code")
                continuations.append((i, m.end() - i - 1, context))
                i = m.end()
                continue
        if state == "line-comment":
            if c == "\n":
                comments.append((comment_start, i))
                state = "code"
                continue
            i += 1
            continue
        if state == "block-comment":
            if text.startswith("*/", i):
                comments.append((comment_start, i + 2))
                state = "code"
                i += 2
                continue
            i += 1
            continue
        if text.startswith("//", i):
            state, comment_start = "line-comment", i
            i += 2
            continue
        if text.startswith("/*", i):
            state, comment_start = "block-comment", i
            i += 2
            continue
        if c == "\n":
            if directive_start is not None:
                directives.append((directive_start, i))
                directive_start = None
            at_line_start = True
            i += 1
            continue
        if c == "#" and at_line_start:
            directive_start = i
        if c in "\v\f":
            odd_spaces.append(i)
        if not c.isspace():
            at_line_start = False
        i += 1
    if state == "line-comment":
        comments.append((comment_start, n))
    elif state == "block-comment":
        comments.append((comment_start, n))
    if directive_start is not None:
        directives.append((directive_start, n))
    return continuations, comments, directives, odd_spaces


# a preprocessing number (as in C): what glslx's preprocessor reads as one token
_PP_NUMBER = re.compile(r"(?<![A-Za-z0-9_.])\.?[0-9](?:[eE][+-]|[A-Za-z0-9_.])*")
_DIGITS = re.compile(r"([0-9]*)(\.[0-9]*)?")
_EXPONENT = re.compile(r"[eE][+-]?([0-9]*)")
_HEX = re.compile(r"[0-9a-fA-F]*")


def glslang_rejects_number(word: str) -> bool:
    """Whether glslang's scanner rejects the number that ``word`` (a
    preprocessing number) starts with, wherever it stands outside a
    comment (a skipped group and a macro body included): ``0x`` without a
    digit, a hexadecimal, octal or decimal integer beyond 32 bits, an octal
    literal with an 8 or 9, an exponent without a digit."""
    if word[:2] in ("0x", "0X"):
        digits = _HEX.match(word, 2).group()
        return not digits or int(digits, 16) > 0xFFFFFFFF
    m = _DIGITS.match(word)
    whole, fraction = m.group(1), m.group(2)
    if word[m.end():m.end() + 1] in ("e", "E"):
        return not _EXPONENT.match(word, m.end()).group(1)
    if fraction is not None or not whole:
        return False
    if whole.startswith("0"):
        return any(c in "89" for c in whole) or int(whole, 8) > 0xFFFFFFFF
    return int(whole) > 0xFFFFFFFF


def _neutralise_numbers(stage: StageContext, text: str, regions, comments) -> None:
    """Write ``0`` for each number glslang rejects in ``regions`` (directive
    lines and skipped groups, as ``(start, end)`` offsets) outside comments."""
    done = set()
    for start, end in regions:
        for m in _PP_NUMBER.finditer(text, start, end):
            if m.start() in done or any(a <= m.start() < b for a, b in comments):
                continue
            done.add(m.start())
            if glslang_rejects_number(m.group()):
                stage.replace(Span(m.start(), m.end()), "0")


def _tokens(text: str, start: int, end: int, comments, continuations):
    """(offset, word) of the directive's tokens outside comments."""
    skip = [(a, b) for a, b in comments if a < end and b > start]
    skip += [(o, o + 1 + k) for o, k, _ in continuations if start <= o < end]
    out = []
    for m in _WORD.finditer(text, start, end):
        if not any(a <= m.start() < b for a, b in skip):
            out.append((m.start(), m.group()))
    return out


def _macros_as_the_source_saw_them(stage: StageContext, program: ProgramContext) -> dict[str, str]:
    """The predefined macros whose definition the target may not share, as
    the value (``"1"`` defined, ``"0"`` not) each had in the source: ``GL_ES``
    between desktop and ES, and the macro of each extension glslx knows that
    is core in the target (its ``#extension`` line is dropped, and a compiler
    of the target need not define it: ES 3.00 has derivatives without
    GL_OES_standard_derivatives)."""
    fixed = {}
    if stage.language.DEFINES_GL_ES != program.target.DEFINES_GL_ES:
        fixed["GL_ES"] = "1" if stage.language.DEFINES_GL_ES else "0"
    for name in KNOWN_EXTENSIONS:
        if is_core(name, program.target):
            fixed[name] = "1" if is_supported(name, stage.source_version) else "0"
    return fixed


def directives(stage: StageContext, program: ProgramContext) -> None:
    text = stage.text
    # a lone carriage return ends a line (same length: the offsets hold)
    continuations, comments, lines, odd_spaces = scan(lone_carriage_returns_as_newlines(text))
    if text.startswith("\ufeff"):
        stage.replace(Span(0, 1), "")
    for offset in odd_spaces:
        stage.replace(Span(offset, offset + 1), " ")
    source_number = str(stage.source_version.number)
    fixed = _macros_as_the_source_saw_them(stage, program)
    # desktop GLSL before 3.30 numbers the line after `#line N` as N + 1, every target as N
    next_line_rule = not stage.source_version.line_directive_names_next_line
    _neutralise_numbers(stage, text, sorted(lines + list(stage.pp.skipped)), comments)
    for start, end in lines:
        toks = _tokens(text, start, end, comments, continuations)
        if len(toks) < 2 or toks[0][1] != "#":
            continue
        keyword = toks[1][1]
        if keyword in ("if", "elif"):
            rest = toks[2:]
            for k, (offset, word) in enumerate(rest):
                if word == "__VERSION__":
                    stage.replace(Span(offset, offset + len(word)), source_number)
                elif word in fixed:
                    # `defined(NAME)`, `defined NAME` or a bare NAME
                    start, end = offset, offset + len(word)
                    if k >= 1 and rest[k - 1][1] == "defined":
                        start = rest[k - 1][0]
                    elif k >= 2 and rest[k - 1][1] == "(" and rest[k - 2][1] == "defined" \
                            and k + 1 < len(rest) and rest[k + 1][1] == ")":
                        start, end = rest[k - 2][0], rest[k + 1][0] + 1
                    stage.replace(Span(start, end), fixed[word])
        elif keyword in ("ifdef", "ifndef") and len(toks) > 2 and toks[2][1] in fixed:
            name = toks[2][1]
            defined = fixed[name] == "1"
            active = defined if keyword == "ifdef" else not defined
            stage.replace(Span(toks[1][0], toks[2][0] + len(name)), f"if {int(active)}")
        if keyword == "line" and next_line_rule and len(toks) > 2 and toks[2][1].isdigit():
            # 1.10 §3.3: "as if it is compiling at line number line+1"; 3.30 §3.3 and
            # ES: "at line number line": the same next line is one more in the target
            offset, number = toks[2]
            stage.replace(Span(offset, offset + len(number)), str(int(number) + 1))
        if keyword == "pragma" and len(toks) > 2 and toks[2][1] in ("optimize", "debug") and not (
                len(toks) == 6 and toks[3][1] == "(" and toks[5][1] == ")" and (toks[4][1][0].isalpha() or toks[4][1][0] == "_")):
            stage.edits.append(insertion(toks[0][0], "// "))
        if keyword == "pragma" and stage.stage == "fragment" and is_invariant_all([w for _, w in toks[2:]]) \
                and invariant_all_is_error_in_fragment(program.target.VERSION):
            stage.edits.append(insertion(toks[0][0], "// "))
            program.note(f"#pragma STDGL invariant(all) dropped from {stage.name}: an error in a "
                         f"{program.target.name} fragment shader (the fragment outputs are no longer marked invariant)")
        if keyword in _EXTRA_AFTER:
            rest = toks[2 + _EXTRA_AFTER[keyword]:]
            if rest:
                stage.edits.append(insertion(rest[0][0], "// "))
    version = stage.pp.version_span
    if program.target.HAS_LINE_CONTINUATION:
        # glslang does not splice before `#version` ("#version must occur
        # first in shader" after a lone `\` line), so what comes before it,
        # and the directive itself, is written out in every target
        limit = leading_comments_end(text)
        if version is not None:
            end = next((e for s, e in lines if s <= version.start < e), version.end)
            limit = max(version.end, end)
        continuations = [c for c in continuations if c[0] < limit]
    ends = {}
    for offset, eol, context in continuations:
        if version is not None and version.start <= offset < version.end:
            # the version rewrite replaces the directive whole; the newlines
            # it spanned follow it, so later lines keep their numbers
            end = next((e for s, e in lines if s <= offset < e), version.end)
            ends[end] = ends.get(end, "") + text[offset + 1:offset + 1 + eol]
            continue
        if context in ("line-comment", "block-comment"):
            # a run of backslashes (`\\\\` + newline) goes whole: one left at the
            # end of the line would continue it again
            first = offset
            while first > 0 and text[first - 1] == "\\":
                first -= 1
            if context == "block-comment":
                stage.replace(Span(first, offset + 1), "")
                continue
            stage.replace(Span(first, offset + 1 + eol), text[offset + 1:offset + 1 + eol] + "//")
        elif context == "directive":
            stage.replace(Span(offset, offset + 1 + eol), " ")
            end = next((e for s, e in lines if s <= offset < e), None)
            if end is not None:
                end -= end > 0 and text[end - 1] == "\r"  # before a CRLF
                ends[end] = ends.get(end, "") + text[offset + 1:offset + 1 + eol]
        else:
            stage.replace(Span(offset, offset + 1), "")
    for end, eols in ends.items():
        stage.edits.append(insertion(end, eols))
