"""The non-conditional directives: ``#define #undef #error #pragma
#extension #version #line``.

Each handler takes the preprocessor, the directive's tokens (the first is
the directive name), the span of the whole directive line, and the offsets
of its ``#`` and of its terminating newline.
"""

from __future__ import annotations

from ..diagnostics import Label
from ..source import LineDirective, Span
from ..version import DESKTOP_VERSIONS, ES_VERSIONS, Version
from .pp_expr import parse_int
from .pp_extensions import BEHAVIORS, is_supported, other_dialect_reason
from .pp_include import INCLUDE_EXTENSIONS
from .pp_lexer import Tok
from .pp_macros import Macro
from .preprocessed import ExtensionDirective, Pragma

_PREDEFINED_NAMES = frozenset(("__LINE__", "__FILE__", "__VERSION__"))


def _check_name(pp, tok: Tok, what: str) -> bool:
    """GLSL 1.10 §3.3: "All macro names containing two consecutive
    underscores ( __ ) are reserved for use by underlying software layers.
    Defining such a name in a shader does not itself result in an error,
    but may result in unintended behaviors that stem from having multiple
    definitions of the same name.  All macro names prefixed with "GL_" ...
    are also reserved" (an error, as GLSL ES 1.00 §3.4 states).  Returns
    False when the name must not be (un)defined."""
    name = tok.text
    span = pp.tok_span(tok)
    existing = pp.macros.get(name)
    if name in _PREDEFINED_NAMES or (existing is not None and existing.predefined):
        pp.error("P014", span, f"predefined macro `{name}` cannot be {what}", help="use a different macro name")
        return False
    if name == "defined":
        pp.error("P012", span, f"`defined` cannot be {what} as a macro", help="use a different macro name")
        return False
    if name.startswith("GL_"):
        pp.error("P012", span, f"macro names starting with `GL_` are reserved: `{name}`", help="rename the macro; `GL_` names belong to OpenGL")
        return False
    if "__" in name:
        pp.warning("P013", span, f"macro names containing `__` are reserved: `{name}`", help="rename the macro without a double underscore")
    return True


def define_directive(pp, tokens: list[Tok], span: Span, hash_pos: int, line_end: int) -> None:
    if len(tokens) < 2 or tokens[1].kind != "id":
        pp.error("P010", span, "#define needs a macro name", help="write `#define NAME replacement`")
        return
    name_tok = tokens[1]
    if not _check_name(pp, name_tok, "defined"):
        return
    params: tuple[str, ...] | None = None
    body_start = 2
    if len(tokens) > 2 and tokens[2].text == "(" and not tokens[2].space:
        parsed = _parameters(pp, tokens, span)
        if parsed is None:
            return
        params, body_start = parsed
    body: list[Tok] = []
    for tok in tokens[body_start:]:
        if tok.text == "#":
            pp.error(
                "P015",
                pp.tok_span(tok),
                "`#` in a macro body: GLSL has no stringification",
                help="GLSL has no strings; remove the `#`",
            )
            return
        if tok.text == "##":
            tok = Tok("paste", "##", tok.start, tok.end, tok.space)
        body.append(tok)
    if body and (body[0].kind == "paste" or body[-1].kind == "paste"):
        where = body[0] if body[0].kind == "paste" else body[-1]
        pp.error("P020", pp.tok_span(where), "`##` cannot be at either end of a macro body", help="put a token on both sides of `##`")
        return
    macro = Macro(name_tok.text, params, body, pp.span(name_tok.start, line_end))
    existing = pp.macros.get(name_tok.text)
    if existing is not None and not existing.same_definition(macro):
        labels = [Label(existing.definition, "previous definition")] if existing.definition else []
        pp.error(
            "P011",
            pp.tok_span(name_tok),
            f"macro `{name_tok.text}` redefined differently",
            labels=labels,
            help="#undef the macro first, or give both definitions the same replacement",
        )
        return
    if existing is None:
        pp.macros[name_tok.text] = macro


def _parameters(pp, tokens: list[Tok], span: Span) -> tuple[tuple[str, ...], int] | None:
    params: list[str] = []
    i = 3
    n = len(tokens)
    if i < n and tokens[i].text == ")":
        return (), i + 1
    while True:
        if i >= n or tokens[i].kind != "id":
            where = pp.tok_span(tokens[i]) if i < n else span
            pp.error("P016", where, "expected a parameter name in the macro parameter list", help="write `#define NAME(a, b) ...`")
            return None
        name = tokens[i].text
        if name in params:
            pp.error("P017", pp.tok_span(tokens[i]), f"duplicate macro parameter `{name}`", help="give each parameter a distinct name")
            return None
        params.append(name)
        if len(params) > pp.limits.max_macro_params:
            pp.error("P074", span, f"macro has more than {pp.limits.max_macro_params} parameters", help="use fewer parameters")
            return None
        i += 1
        if i < n and tokens[i].text == ")":
            return tuple(params), i + 1
        if i < n and tokens[i].text == ",":
            i += 1
            continue
        where = pp.tok_span(tokens[i]) if i < n else span
        pp.error("P016", where, "expected `,` or `)` in the macro parameter list", help="separate parameters with commas and close with `)`")
        return None


def undef_directive(pp, tokens: list[Tok], span: Span, hash_pos: int, line_end: int) -> None:
    if len(tokens) < 2 or tokens[1].kind != "id":
        pp.error("P010", span, "#undef needs a macro name", help="write `#undef NAME`")
        return
    if len(tokens) > 2:
        pp.warning("P021", pp.span(tokens[2].start, tokens[-1].end), "extra tokens at the end of #undef", help="remove them")
    if _check_name(pp, tokens[1], "undefined"):
        pp.macros.pop(tokens[1].text, None)


def _rest_text(pp, tokens: list[Tok], line_end: int) -> str:
    if len(tokens) < 2:
        return ""
    return pp.text[tokens[1].start : line_end].strip()


def error_directive(pp, tokens: list[Tok], span: Span, hash_pos: int, line_end: int) -> None:
    """GLSL 1.10 §3.3: "#error will cause the implementation to put a
    diagnostic message into the shader object's information log"; the
    shader fails to compile."""
    message = _rest_text(pp, tokens, line_end)
    pp.error("P040", span, f"#error {message}".rstrip(), help="the shader asked for this error; check the condition around it")


def pragma_directive(pp, tokens: list[Tok], span: Span, hash_pos: int, line_end: int) -> None:
    """GLSL 1.10 §3.3: "#pragma allows implementation dependent compiler
    control.  Tokens following #pragma are not subject to preprocessor macro
    expansion.  If an implementation does not recognize the tokens following
    #pragma, then it will ignore that pragma."  All pragmas are recorded.

    The language defines "#pragma optimize(on)", "#pragma optimize(off)",
    "#pragma debug(on)" and "#pragma debug(off)" (§3.3).  Any other form of
    those two is one the implementation does not recognise: Mesa ignores it,
    as the spec says, but glslang rejects it ("optimize pragma syntax is
    incorrect"), so glslx warns (P090)."""
    pp.pragmas.append(Pragma(_rest_text(pp, tokens, line_end), span))
    if len(tokens) >= 2 and tokens[1].text in ("optimize", "debug") and not _pragma_well_formed(tokens):
        pp.warning(
            "P090",
            span,
            f"malformed `#pragma {tokens[1].text}`: the language defines only `{tokens[1].text}(on)` and "
            f"`{tokens[1].text}(off)`",
            help=f"write `#pragma {tokens[1].text}(on)` or `#pragma {tokens[1].text}(off)`, or remove the line "
                 "(some compilers reject this form, others ignore it)",
        )
    if pp.stage == "fragment" and is_invariant_all(tokens[1:]) and invariant_all_is_error_in_fragment(pp.version):
        pp.error(
            "P097",
            span,
            f"`#pragma STDGL invariant(all)` cannot be used in a `#version {pp.version}` fragment shader",
            help="remove the line: invariance is set by the shader that writes an output "
                 "(put the pragma, or `invariant` declarations, in the vertex shader)",
        )


def is_invariant_all(words) -> bool:
    """True for the words after ``#pragma`` that spell ``STDGL invariant(all)``
    (white space between the tokens is free, as in Mesa's lexer)."""
    return [w if isinstance(w, str) else w.text for w in words] == ["STDGL", "invariant", "(", "all", ")"]


def invariant_all_is_error_in_fragment(version: Version) -> bool:
    """GLSL 1.20 §4.6.1 (The Invariant Qualifier): "To force all output
    variables to be invariant, use the pragma ``#pragma STDGL
    invariant(all)`` before all declarations in a shader. ... It is an
    error to use this pragma in a fragment shader."  GLSL 1.30 and later,
    and GLSL ES 3.00 §4.6.1, keep the sentence; Mesa reports it as a compile
    error ("pragma `invariant(all)' cannot be used in a fragment shader")
    for desktop 1.20+ and ES 3.00+.  GLSL ES 1.00 §4.6.1 has no such
    sentence: there the pragma is allowed in a fragment shader (whose
    outputs, gl_FragColor and gl_FragData, may be invariant), and GLSL 1.10
    has no invariance at all (Mesa warns that the pragma is not supported
    and ignores it)."""
    return version.number >= 300 if version.is_es else version.number >= 120


def _pragma_well_formed(tokens: list[Tok]) -> bool:
    """``NAME ( WORD )`` after ``pragma``, with nothing after it (the form
    glslang accepts)."""
    return len(tokens) == 5 and tokens[2].text == "(" and tokens[3].kind == "id" and tokens[4].text == ")"


def extension_directive(pp, tokens: list[Tok], span: Span, hash_pos: int, line_end: int) -> None:
    """``#extension name : behavior``; "Macro expansion is not done on lines
    containing #extension and #version directives" (GLSL 1.10 §3.3)."""
    if len(tokens) != 4 or tokens[1].kind != "id" or tokens[2].text != ":" or tokens[3].kind != "id":
        where = pp.tok_span(tokens[4]) if len(tokens) > 4 else span
        pp.error(
            "P041",
            where,
            "malformed #extension directive",
            help="write `#extension NAME : require|enable|warn|disable` with nothing after it",
        )
        return
    name, behavior = tokens[1].text, tokens[3].text
    if behavior not in BEHAVIORS:
        pp.error("P043", pp.tok_span(tokens[3]), f"unknown #extension behavior `{behavior}`", help="use require, enable, warn or disable (macros are not expanded here)")
        return
    if name == "all" and behavior in ("require", "enable"):
        pp.error("P043", pp.tok_span(tokens[3]), f"`#extension all : {behavior}` is not allowed", help="`all` only takes warn or disable")
        return
    if pp.seen_code:
        pp.warning("P044", span, "#extension after non-preprocessor tokens", help="move #extension directives before any declarations")
    if name != "all" and name not in INCLUDE_EXTENSIONS and not is_supported(name, pp.version):
        # an extension of the other dialect says so (a WebGL header read as desktop GLSL)
        why = other_dialect_reason(name, pp.version, pp.version_span is not None)
        if behavior == "require":
            message, fix = why or (f"required extension `{name}` is not supported",
                                   "check the spelling, or use `enable` with an #ifdef fallback")
            pp.error("P042", pp.tok_span(tokens[1]), message, help=fix)
        elif behavior in ("enable", "warn"):
            message, fix = why or (f"extension `{name}` is not supported", "check the spelling of the extension name")
            pp.warning("P045", pp.tok_span(tokens[1]), message, help=fix)
    pp.extensions.append(ExtensionDirective(name, behavior, span))


def version_directive(pp, tokens: list[Tok], span: Span, first: bool) -> None:
    """GLSL 1.10 §3.3: "The #version directive must occur in a shader before
    anything else, except for comments and white space."  Accepted: 100
    (GLSL ES 1.00), the desktop versions 110 to 460 (``core`` or
    ``compatibility`` from 150), and ``300 es``, ``310 es``, ``320 es``."""
    if not first:
        if pp.version_span is not None:
            pp.error("P051", span, "#version appears more than once", help="keep only the first #version")
        else:
            pp.error("P050", span, "#version must come before anything else except comments and white space", help="move #version to the top of the file")
        return
    if len(tokens) < 2 or tokens[1].kind != "num" or not tokens[1].text.isdigit():
        pp.error("P052", span, "#version needs a version number", help="write for example `#version 110`")
        return
    number = int(tokens[1].text) if len(tokens[1].text) < 12 else -1
    profile = tokens[2].text if len(tokens) > 2 else ""
    if len(tokens) > 3:
        pp.error("P053", pp.tok_span(tokens[3]), "unexpected tokens after the #version profile", help="write `#version NUMBER [PROFILE]`")
        return
    if number not in DESKTOP_VERSIONS and number not in ES_VERSIONS:
        pp.error("P052", pp.tok_span(tokens[1]), f"unsupported GLSL version {tokens[1].text[:20]}", help="use 100, 110, 120, ... 460, or 300 es / 310 es / 320 es")
        return
    es_only = number in ES_VERSIONS
    if es_only and number != 100 and profile != "es":
        pp.error("P053", span, f"#version {number} needs the `es` profile", help=f"write `#version {number} es`")
        return
    if profile == "es" and number == 100:
        pp.error("P053", pp.tok_span(tokens[2]), "#version 100 takes no profile", help="write `#version 100`")
        return
    if profile == "es" and not es_only:
        pp.error("P053", pp.tok_span(tokens[2]), f"GLSL {number} has no `es` profile", help="use 100, 300 es, 310 es or 320 es for GLSL ES")
        return
    if profile in ("core", "compatibility") and number < 150:
        pp.error("P053", pp.tok_span(tokens[2]), f"profiles start with GLSL 1.50; `#version {number}` takes none", help=f"write `#version {number}`")
        return
    if profile not in ("", "es", "core", "compatibility"):
        pp.error("P053", pp.tok_span(tokens[2]), f"unknown profile `{profile}`", help="use core, compatibility or es")
        return
    pp.version = Version(number, "es" if es_only else profile)
    pp.version_span = span
    pp.install_predefined()


def line_directive(pp, tokens: list[Tok], span: Span, hash_pos: int, line_end: int) -> None:
    """GLSL 1.10 §3.3: "#line must have, after macro substitution, one of
    the following two forms: #line line / #line line source-string-number
    ... After processing this directive (including its new-line), the
    implementation will behave as if it is compiling at line number line+1
    and source string number source-string-number."  From GLSL 3.30 (and in
    every ES version) the following line is numbered ``line`` itself."""
    expanded = pp.expander.expand_tokens(tokens[1:])
    values: list[int] = []
    if 1 <= len(expanded) <= 2 and all(t.kind == "num" and parse_int(t.text) is not None for t in expanded):
        values = [parse_int(t.text) for t in expanded]
    elif expanded:
        value = pp.evaluate_expression(expanded, span, "#line")
        if value is None:
            return
        values = [value]
    else:
        pp.error("P036", span, "#line needs a line number", help="write `#line LINE [SOURCE]`")
        return
    if any(v < 0 or v > 2**31 - 1 for v in values):
        pp.error("P060", span, "#line numbers must be non-negative 32-bit integers", help="use a smaller line number")
        return
    line = values[0]
    source = values[1] if len(values) > 1 else None
    if not pp.version.line_directive_names_next_line:
        line += 1
    next_line = pp.orig(line_end + 1) if line_end < len(pp.text) else pp.base + len(pp.text)
    # In an included file or prelude the directive numbers that file's lines.
    region = pp.source.region_at(next_line) if pp.base else None
    if region is not None:
        region.source.line_directives.append(LineDirective(next_line - region.base, line, source))
    else:
        pp.source.line_directives.append(LineDirective(next_line, line, source))
    if source is not None:
        pp.source_string = source


HANDLERS = {
    "define": define_directive,
    "undef": undef_directive,
    "error": error_directive,
    "pragma": pragma_directive,
    "extension": extension_directive,
    "line": line_directive,
}
