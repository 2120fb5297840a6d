"""``#version``: set the target's version line.

GLSL 1.10 §3.3: "The #version directive must occur in a shader before
anything else, except for comments and white space."  A missing directive
means 1.10, so one is inserted after the leading comments; an existing one
is replaced in place (a trailing comment on its line stays).  GLSL ES 3.00
§3.4 allows comments before it too, but ES implementations (WebGL 2,
glslang) require the very first line, so for ES it goes to offset 0.  The header of
generated declarations goes on the line after it.
"""

from __future__ import annotations

from ..context import ProgramContext, StageContext
from ..edits import insertion


def leading_comments_end(text: str) -> int:
    """Offset just past the comments and white space that open ``text``."""
    i, n = 0, len(text)
    while i < n:
        j = i
        while j < n and text[j] in " \t\r\n":
            j += 1
        if text.startswith("//", j):
            k = text.find("\n", j)
            while k > 0 and text[k - 1 - (text[k - 1] == "\r")] == "\\":
                k = text.find("\n", k + 1)  # a backslash-newline continues the comment
            i = n if k < 0 else k + 1
        elif text.startswith("/*", j):
            k = text.find("*/", j + 2)
            i = n if k < 0 else k + 2
        else:
            return i
    return i


def _line_end(text: str, offset: int) -> int:
    """The newline that ends the (logical) line at ``offset``: a
    backslash-newline continues it (``#version 120\\``)."""
    end = text.find("\n", offset)
    while end > 0 and text[end - 1 - (text[end - 1] == "\r")] == "\\":
        end = text.find("\n", end + 1)
    return end


def set_version(stage: StageContext, program: ProgramContext) -> None:
    _set_version(stage, program)
    _past_extension_directives(stage)


def _past_extension_directives(stage: StageContext) -> None:
    """Generated declarations go after the ``#extension`` lines that open the
    shader: GLSL ES 3.00 §3.4 "extension directives must occur before any
    non-preprocessor tokens" (GLSL 1.10 §3.3 likewise expects them first),
    so a directive the translation keeps must stay above them."""
    text = stage.text
    first_at = stage.header_at
    for directive in sorted(stage.pp.extensions, key=lambda d: d.span.start):
        start = directive.span.start
        if start < stage.header_at:
            continue
        between = [ln.strip() for ln in text[stage.header_at:start].splitlines()]
        if any(ln and not ln.startswith(("#", "//")) for ln in between):
            break
        end = _line_end(text, start)
        stage.header_at = len(text) if end < 0 else end + 1
    if stage.header_at != first_at and stage.prefix.strip():
        # the #version line the source lacked stays where it was written, above
        # the #extension lines: "The #version directive must occur in a shader
        # before anything else, except for comments and white space" (GLSL 1.10 §3.3)
        stage.edits.append(insertion(first_at, stage.prefix))
        stage.prefix = ""


def _set_version(stage: StageContext, program: ProgramContext) -> None:
    line = program.target.version_line
    span = stage.pp.version_span
    text = stage.text
    if span is not None and program.target.VERSION_ON_FIRST_LINE and text[:span.start].strip():
        # GLSL ES 3.00 implementations (WebGL 2, glslang) want it on the first line
        stage.replace(span, "")
        stage.edits.append(insertion(0, line + "\n"))
        end = _line_end(text, span.end)
        stage.header_at = len(text) if end < 0 else end + 1
        return
    if span is not None:
        if stage.slice(span).split() != line.split():
            stage.replace(span, line)
        end = _line_end(text, span.end)
        stage.header_at = len(text) if end < 0 else end + 1
        if end < 0:
            stage.prefix = "\n"
        return
    at = 0 if program.target.VERSION_ON_FIRST_LINE else leading_comments_end(text)
    stage.header_at = at
    stage.prefix = ("" if at == 0 or text[at - 1] == "\n" else "\n") + line + "\n"
