"""Turn a stage's recorded rewrites into its translated text.

Besides the rewrites' own edits this:

* rewrites macro text token by token with the stage's spellings (GLSL 1.10
  §3.4: a macro body is a token sequence; the expansion's span points at the
  ``#define``): every ``#define`` body, and the arguments of each invocation
  a rewritten name came through;
* scans the text the preprocessor skipped (inactive ``#if`` branches) for
  legacy names: those with a spelling are rewritten like macro bodies, any
  other is reported (M002), never left silently;
* inserts the header (``#version`` when missing, declarations, helpers),
  the prologue statements at the start of the user's ``main`` and the
  epilogue ``main`` that runs statements after it.
"""

from __future__ import annotations

import re

from ..ast import nodes as ast
from ..builtins.variables import lookup_variable, variable_rows
from ..diagnostics import Edit
from ..source import Span
from .context import StageContext
from .edits import apply_edits
from .rewrite.texture_calls import LEGACY as LEGACY_TEXTURE

_TOKENS = re.compile(r"//[^\n]*|/\*.*?(?:\*/|$)|[A-Za-z_][A-Za-z_0-9]*|\d[\w.]*|\S", re.S)
_LEGACY_WORDS = {"attribute", "varying", "ftransform"}


def _is_legacy(stage: StageContext, word: str) -> bool:
    if word in _LEGACY_WORDS or LEGACY_TEXTURE.match(word):
        return True
    if word.startswith("gl_") and variable_rows(word):
        return lookup_variable(word, stage.target.version, stage.stage) is None
    return False


def _gaps(stage: StageContext) -> list[tuple[int, int]]:
    """Original-text ranges no output piece came from: directives, comments,
    inactive branches."""
    covered = sorted((p.orig_start, p.orig_end) for p in stage.pp.pieces if p.orig_end > p.orig_start)
    gaps, position = [], 0
    for start, end in covered:
        if start > position:
            gaps.append((position, start))
        position = max(position, end)
    if position < len(stage.text):
        gaps.append((position, len(stage.text)))
    return gaps


def _line_start(text: str, offset: int) -> int:
    """Start of the logical line (backslash continuations joined) holding ``offset``."""
    start = text.rfind("\n", 0, offset) + 1
    while start > 0:
        previous = text.rfind("\n", 0, start - 1) + 1
        if text[previous:start - 1].rstrip("\r").endswith("\\"):
            start = previous
        else:
            break
    return start


_DEFINE = re.compile(r"\s*#\s*define\s+[A-Za-z_][A-Za-z_0-9]*(\([^)]*\))?")
_DIRECTIVE = re.compile(r"\s*#")


def macro_and_inactive_edits(stage: StageContext) -> list[Edit]:
    """Token edits in ``#define`` bodies, skipped branches and macro
    invocations; unknown legacy names there are reported."""
    edits: list[Edit] = []
    text = stage.text
    missing: dict[tuple[int, str], set[str]] = {}
    line_kind: dict[int, tuple[str, int]] = {}

    def kind_of(offset: int) -> tuple[str, int]:
        start = _line_start(text, offset)
        if start not in line_kind:
            m = _DEFINE.match(text, start)
            if m:
                line_kind[start] = ("define", m.end())
            elif _DIRECTIVE.match(text, start):
                line_kind[start] = ("directive", 0)
            else:
                line_kind[start] = ("code", 0)
        return line_kind[start]

    def respell(start: int, end: int) -> None:
        for m in _TOKENS.finditer(text, start, end):
            word = m.group(0)
            if not (word[0].isalpha() or word[0] == "_"):
                continue
            at = m.start()
            line = _line_start(text, at)
            kind, body = kind_of(at)
            if kind == "directive" or kind == "define" and at < body:
                continue
            code = "M003" if kind == "define" else "M002"
            new = stage.tokens.get(word)
            if new is not None and new != word:
                edits.append(Edit(Span(at, m.end()), new))
            elif new is None and _is_legacy(stage, word):
                missing.setdefault((line, code), set()).add(word)

    for start, end in _gaps(stage):
        respell(start, end)
    for start, end in sorted(stage.regions):
        edits += respelled(stage, start, end)
    for (line, code), words in sorted(missing.items()):
        end = text.find("\n", line)
        end = len(text) if end < 0 else end
        what = ("not translated: inactive #if branch" if code == "M002"
                else "not translated: legacy name in a macro that is never expanded")
        stage.error(code, Span(line, end), f"{what}: {', '.join(sorted(words))}",
                    help="make the branch active and translate again, or translate it by hand")
    return edits


def respelled(stage: StageContext, start: int, end: int) -> list[Edit]:
    """Edits spelling each name of ``text[start:end]`` (a macro invocation)
    as the stage's rewrites spell it."""
    edits = []
    for m in _TOKENS.finditer(stage.text, start, end):
        word = m.group(0)
        if word[0].isalpha() or word[0] == "_":
            new = stage.tokens.get(word)
            if new is not None and new != word:
                edits.append(Edit(Span(m.start(), m.end()), new))
    return edits


def _merge_regions(regions: set[tuple[int, int]]) -> set[tuple[int, int]]:
    out: list[list[int]] = []
    for start, end in sorted(regions):
        if out and start < out[-1][1]:
            out[-1][1] = max(out[-1][1], end)
        else:
            out.append([start, end])
    return {(a, b) for a, b in out}


def prologue_edits(stage: StageContext) -> list[Edit]:
    """The prologue statements inserted after the ``{`` of ``main``, indented
    like its first statement."""
    if not stage.prologue_lines:
        return []
    bodies = [d.body for d in stage.unit.declarations
              if isinstance(d, ast.FunctionDefinition) and d.prototype.name == "main"]
    if not bodies:
        stage.error("M013", Span(0, 0), "this shader defines no `main` to run the moved statements in",
                    help="translate the shaders of this stage together (merge_stages, --merge)")
        return []
    body = bodies[0]
    if body.span.expansion is not None or stage.text[body.span.start:body.span.start + 1] != "{":
        stage.error("M010", body.span, "the body of `main` comes from a macro; cannot add statements to it")
        return []
    indent, at, end, tail = "    ", body.span.start + 1, body.span.start + 1, ""
    if body.statements and body.statements[0].span.expansion is None:
        first = body.statements[0].span.start
        line_start = stage.text.rfind("\n", 0, first) + 1
        if line_start > body.span.start and not stage.text[line_start:first].strip():
            indent = stage.text[line_start:first]
        elif line_start <= body.span.start and not stage.text[at:first].strip():
            end, tail = first, f"\n{indent}"  # ``{ stmt; }``: the statements go on lines of their own
    text = "".join(f"\n{indent}{line}" for line in stage.prologue_lines) + tail
    return [Edit(Span(at, end), text)]


def epilogue_edits(stage: StageContext) -> list[Edit]:
    if not stage.epilogue_lines:
        return []
    mains = [d for d in stage.unit.declarations
             if isinstance(d, (ast.FunctionDefinition, ast.FunctionPrototype))
             and (d.prototype if isinstance(d, ast.FunctionDefinition) else d).name == "main"]
    if not mains:
        return []
    inner = stage.program.fresh("glx_main")
    edits = []
    for d in mains:
        proto = d.prototype if isinstance(d, ast.FunctionDefinition) else d
        if proto.name_span.expansion is not None:
            stage.error("M010", proto.name_span, "`main` comes from a macro; cannot add the epilogue")
            return []
        edits.append(Edit(proto.name_span, inner))
    body = "".join(f"    {line}\n" for line in stage.epilogue_lines)
    tail = "" if stage.text.endswith("\n") else "\n"
    wrapper = f"void main()\n{{\n    {inner}();\n{body}}}\n"
    edits.append(Edit(Span(len(stage.text), len(stage.text)), f"{tail}\n{_undefine_for(stage.text, wrapper)}{wrapper}"))
    return edits


_DEFINE = re.compile(r"^[ \t]*#[ \t]*define[ \t]+([A-Za-z_][A-Za-z0-9_]*)", re.M)
_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def _undefine_for(source: str, appended: str) -> str:
    """``#undef`` lines for the source's macros that the appended text names:
    a shader that ends with ``#define main(a, b) ...`` would otherwise turn
    the generated ``void main()`` into a macro call.  The generated code
    comes after all of the source, so the source is unaffected (predefined
    ``GL_``/``__`` names cannot be undefined and are not user macros)."""
    used = set(_IDENTIFIER.findall(appended)) | _GLSLANG_APPENDS
    names = sorted({m for m in _DEFINE.findall(source) if m in used and not m.startswith(("GL_", "__"))})
    return "".join(f"#undef {name}\n" for name in names)


#: names that glslangValidator's own text after the shader's spells: a
#: source that leaves ``int`` defined as a macro gets "syntax error,
#: unexpected INTCONSTANT" at the end of its input there (Mesa compiles it;
#: GLSL 1.10 §3.3 lets a macro take any identifier's name), so a translation
#: ends with ``#undef int``.
_GLSLANG_APPENDS = frozenset({"int"})


def _closing_undefines(stage: StageContext, edits: list) -> list:
    """The ``#undef`` lines of :func:`_undefine_for` at the end of a stage
    that gets no generated ``main`` (which writes its own before it)."""
    end = len(stage.text)
    if any(e.span.start == end == e.span.end for e in edits):
        return []
    lines = _undefine_for(stage.text, "")
    if not lines:
        return []
    return [Edit(Span(end, end), ("" if stage.text.endswith(("\n", "\r")) else "\n") + lines)]


def header_text(stage: StageContext) -> str:
    lines = [line for _, line in sorted(stage.header, key=lambda e: e[0])]
    text = "".join(line + "\n" for line in lines)
    if stage.helpers:
        text += "".join(stage.helpers)
    if text and stage.header_at < len(stage.text) and stage.text[stage.header_at] not in "\r\n":
        text += "\n"
    return stage.prefix + text


def finish(stage: StageContext) -> str:
    stage.regions = _merge_regions(stage.regions)
    edits = list(stage.edits)
    edits += macro_and_inactive_edits(stage)
    edits += prologue_edits(stage)
    edits += epilogue_edits(stage)
    edits += _closing_undefines(stage, edits)
    edits = _own_edits(stage, edits)
    stage.body_edits = list(edits)
    header = header_text(stage)
    if header:
        edits.insert(0, Edit(Span(stage.header_at, stage.header_at), header))
    return apply_edits(stage.text, edits)


def _own_edits(stage: StageContext, edits: list) -> list:
    """The edits inside this file's own text; an edit inside a prelude goes
    to that prelude's translation (:mod:`.preludes`), one inside an
    included file (a :class:`~glslx.source.Region`) is reported (M019),
    once per file, and dropped."""
    from .preludes import split_prelude_edits

    edits = split_prelude_edits(stage, edits)
    limit = len(stage.text)
    outside = [e for e in edits if e.span.start > limit]
    reported = set()
    for edit in outside:
        region = stage.source.region_at(edit.span.start)
        name = region.source.path if region is not None else "?"
        if name not in reported:
            reported.add(name)
            stage.error("M019", edit.span, f"`{stage.source.slice(edit.span)}` in {name} needs translating, "
                        f"but {name} is read in by the preprocessor",
                        help=f"translate {name} as well (or expand it into this file)")
    return [e for e in edits if e.span.start <= limit]
