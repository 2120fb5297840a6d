"""The GLSL preprocessor.

GLSL 1.10 §3.3: "There is a preprocessor that processes the source strings
as part of the compilation process.  The complete list of preprocessor
directives is as follows.  # #define #undef #if #ifdef #ifndef #else #elif
#endif #error #pragma #extension #version #line ... Each number sign (#) can
be preceded in its line only by spaces or horizontal tabs.  It may also be
followed by spaces and horizontal tabs, preceding the directive.  Each
directive is terminated by a new-line."

:func:`preprocess` turns a :class:`~glslx.source.SourceFile` into the text
the parser lexes (directives removed, comments replaced by a space, macros
expanded) and a map from that text back to the file.  Text without
directives or macro uses is copied in bulk; only lines that use a macro are
tokenized.  Errors are collected as diagnostics; nothing raises.
"""

from __future__ import annotations

import re

from ..codes import declare
from ..diagnostics import DiagnosticSink
from ..records import record
from ..source import Expansion, SourceFile, Span, lone_carriage_returns_as_newlines
from ..version import GLSL_110, Version
from . import pp_directives, pp_include
from .pp_conditionals import ConditionalStack
from .pp_expr import ExprError, evaluate
from .pp_extensions import supported_extensions
from .pp_lexer import TOKEN, Splicer, Tok, find_identifiers, tokenize_text
from .pp_macros import Expander, LimitExceeded, Macro
from .preprocessed import ExtensionDirective, Piece, Pragma, Preprocessed

CODES: dict[str, tuple[str, str]] = declare(__name__, {
    "P001": ("invalid-character", "a character outside the GLSL character set in active code"),
    "P002": ("unterminated-comment", "a `/*` comment is not closed before the end of the file"),
    "P003": ("misplaced-hash", "`#` or `##` outside a directive or macro body"),
    "P004": ("unknown-directive", "a preprocessor directive that GLSL does not define"),
    "P010": ("missing-macro-name", "a directive needs a macro name"),
    "P011": ("macro-redefined", "a macro is redefined with a different replacement list"),
    "P012": ("reserved-macro-name", "macro names starting with `GL_` (and `defined`) are reserved"),
    "P013": ("double-underscore-macro-name", "macro names containing `__` are reserved"),
    "P014": ("predefined-macro-changed", "a predefined macro is defined or undefined"),
    "P015": ("stringification-unsupported", "GLSL has no `#` stringification operator"),
    "P016": ("invalid-macro-parameters", "a malformed macro parameter list"),
    "P017": ("duplicate-macro-parameter", "a macro parameter name is used twice"),
    "P018": ("wrong-argument-count", "a macro is invoked with the wrong number of arguments"),
    "P019": ("unterminated-macro-call", "a macro argument list is not closed"),
    "P020": ("invalid-token-paste", "`##` does not produce a valid token or is misplaced"),
    "P021": ("extra-directive-tokens", "extra tokens at the end of a directive"),
    "P030": ("unterminated-conditional", "`#if` without a matching `#endif`"),
    "P031": ("unmatched-conditional", "`#elif`, `#else` or `#endif` without `#if`"),
    "P032": ("conditional-after-else", "`#elif` or `#else` after `#else`"),
    "P033": ("invalid-expression", "a malformed preprocessor expression"),
    "P034": ("division-by-zero", "division or modulus by zero in a preprocessor expression"),
    "P035": ("undefined-identifier-in-expression", "an undefined identifier in `#if` (an error in GLSL ES)"),
    "P036": ("missing-expression", "`#if`, `#elif` or `#line` without an expression"),
    "P037": ("directive-integer-out-of-range", "an integer literal in `#if` or `#elif` that needs more than 32 bits"),
    "P040": ("error-directive", "an `#error` directive"),
    "P041": ("invalid-extension-directive", "a malformed `#extension` directive"),
    "P042": ("required-extension-unsupported", "`#extension ... : require` names an unknown extension"),
    "P043": ("invalid-extension-behavior", "an unknown `#extension` behaviour, or `all` with require/enable"),
    "P044": ("extension-after-code", "`#extension` after non-preprocessor tokens"),
    "P045": ("unknown-extension", "`#extension` enables or warns about an unknown extension"),
    "P050": ("version-not-first", "`#version` is not the first thing in the file"),
    "P051": ("version-repeated", "more than one `#version` directive"),
    "P052": ("invalid-version", "an unsupported or malformed `#version` number"),
    "P053": ("invalid-profile", "a `#version` profile that the version does not allow"),
    "P060": ("invalid-line-directive", "a malformed `#line` directive"),
    "P070": ("expansion-too-deep", "macro expansions nest deeper than the limit"),
    "P071": ("expansion-too-large", "macro expansion produces more tokens than the limit"),
    "P072": ("conditional-too-deep", "`#if` groups nest deeper than the limit"),
    "P073": ("expression-too-deep", "a preprocessor expression nests deeper than the limit"),
    "P074": ("too-many-macro-parameters", "a macro has more parameters than the limit"),
    "P090": ("malformed-pragma", "`#pragma optimize` or `#pragma debug` not in the form `(on)` / `(off)`"),
    "P097": ("invariant-all-in-fragment-shader", "`#pragma STDGL invariant(all)` in a GLSL 1.20+ or ES 3.00+ fragment shader"),
})
CODES.update(pp_include.CODES)


@record(frozen=True)
class Limits:
    """Bounds that keep hostile input fast; exceeding one is a diagnostic.

    ``max_expansion_depth`` (P070): nesting of macro expansions and of
    macro calls inside macro arguments; processing stops.
    ``max_expansion_tokens`` (P071): tokens produced or collected as
    arguments by macro expansion in the whole file (catches exponential
    definitions and deeply nested calls); processing stops.  Object-like
    macros whose replacement expands no further are not counted (their
    output is linear in the input).
    ``max_if_depth`` (P072): nesting of ``#if`` groups; processing stops.
    ``max_expression_depth`` (P073): nesting in one ``#if`` expression; the
    expression is rejected.
    ``max_macro_params`` (P074): parameters of one macro (and arguments of one
    call); the definition is rejected.
    ``max_invalid_char_reports``: P001 diagnostics reported (one per run of
    invalid characters) before the rest are counted silently.
    ``max_diagnostics``: diagnostics kept in all.
    """

    max_expansion_depth: int = 200
    max_expansion_tokens: int = 300_000
    max_if_depth: int = 1000
    max_expression_depth: int = 300
    max_macro_params: int = 256
    max_invalid_char_reports: int = 20
    max_diagnostics: int = 1000


_ACTIVE = re.compile(
    r"(?P<nl>\n[ \t\v\f\r]*)"
    r"|(?P<plain>(?:[A-Za-z0-9_.+\-*%<>\[\](){}^|&~=!:;,?]|/(?![/*]))"
    r"(?:[A-Za-z0-9_.+\-*%<>\[\](){}^|&~=!:;,? \t\v\f\r]|/(?![/*]))*)"
    r"|(?P<ws>[ \t\v\f\r]+)"
    r"|(?P<lc>//[^\n]*)"
    r"|(?P<bc>/\*)"
    r"|(?P<hash>\#\#?)"
    r"|(?P<bad>[^A-Za-z0-9_.+\-*%<>\[\](){}^|&~=!:;,? \t\v\f\r/#\n]+)"
)
# Lines of ordinary text (the characters of ``plain``, ``nl`` and ``ws``):
# what ``scan`` steps through match by match, taken at once when no macro is
# named there.
_PLAIN_LINES = re.compile(r"(?:[A-Za-z0-9_.+\-*%<>\[\](){}^|&~=!:;,? \t\v\f\r\n]|/(?![/*]))+")
_SKIPPED = re.compile(r"^[ \t\v\f\r]*#|/\*|//", re.M)
_CONDITIONALS = frozenset(("if", "ifdef", "ifndef", "elif", "else", "endif"))
_FRAGMENT_SUFFIXES = (".frag", ".fs", ".fsh", ".fragment")


_PREDEFINED: dict[tuple[Version, bool], dict[str, Macro]] = {}


def _predefined_macros(version: Version, fragment: bool) -> dict[str, Macro]:
    """The predefined macros of ``version`` (and stage), in definition order.

    Built once per (version, stage) and shared: a :class:`Macro` is never
    changed once made (``#undef`` and ``#define`` replace dictionary entries).
    """
    key = (version, fragment)
    prepared = _PREDEFINED.get(key)
    if prepared is None:
        prepared = {}

        def define(name: str, value: str | None, dynamic: str | None = None) -> None:
            body = [] if value is None else [Tok("num", value, 0, 0)]
            prepared[name] = Macro(name, None, body, None, predefined=True, dynamic=dynamic)

        define("__LINE__", None, "line")
        define("__FILE__", None, "file")
        define("__VERSION__", str(version.number))
        if version.is_es:
            define("GL_ES", "1")
            if fragment:
                define("GL_FRAGMENT_PRECISION_HIGH", "1")
        for name in supported_extensions(version):
            define(name, "1")
        if len(_PREDEFINED) < 256:  # #version numbers are bounded, but stay small anyway
            _PREDEFINED[key] = prepared
    return prepared


#: U+FEFF, the UTF-8 byte-order mark (EF BB BF) once decoded
BOM = "\ufeff"


def preprocess(
    source: SourceFile,
    *,
    defines: dict[str, str] | None = None,
    limits: Limits = Limits(),
    default_version: Version = GLSL_110,
    stage: str | None = None,
    include_dirs: tuple[str, ...] = (),
    preludes: tuple[tuple[str, str], ...] = (),
    undefines: tuple[str, ...] = (),
    read_file=None,
) -> Preprocessed:
    """Preprocess ``source``.

    ``defines`` are object-like macros defined before the first line (value
    text is tokenized).  ``default_version`` applies without ``#version``
    (GLSL 1.10 §3.3: "Shaders that do not include a #version directive will
    be treated as targeting version 1.10").  ``stage`` ("vertex" or
    "fragment") decides ``GL_FRAGMENT_PRECISION_HIGH`` in GLSL ES; by
    default it is taken from the file suffix.  ``#line`` directives are
    recorded in ``source.line_directives`` (replacing earlier ones).

    ``include_dirs`` are searched by ``#include`` (see
    :mod:`glslx.syntax.pp_include`); ``preludes`` (``(name, text)``) are
    processed before the source's first line (after its ``#version``), as
    an engine prepends them; both become ``source.regions``, so locations
    name their own files.  ``undefines`` removes ``defines`` (a later
    ``-U`` wins).  ``read_file(path) -> bytes | None`` reads included files
    (default: the file system).
    """
    defines = {k: v for k, v in (defines or {}).items() if k not in set(undefines)}
    pp = _Preprocessor(source, defines, limits, default_version, stage)
    pp.includes = pp_include.Includes(pp, tuple(include_dirs), tuple(preludes), read_file)
    return pp.run()


class _Preprocessor:
    def __init__(self, source, defines, limits, default_version, stage):
        self.source = source
        self.splicer = Splicer(lone_carriage_returns_as_newlines(source.text))
        self.text = self.splicer.text
        self.limits = limits
        self.sink = DiagnosticSink(source, limit=limits.max_diagnostics)
        self.macros: dict[str, Macro] = {}
        self.expander = Expander(self)
        self.defines = defines
        self.version = default_version
        self.version_span: Span | None = None
        if stage is None:
            stage = "fragment" if source.path.lower().endswith(_FRAGMENT_SUFFIXES) else "vertex"
        self.stage = stage
        self.extensions: list[ExtensionDirective] = []
        self.pragmas: list[Pragma] = []
        self.source_string = 0
        self.conditionals = ConditionalStack(self)
        self.seen_content = False
        self.seen_code = False
        self.bad_reports = 0
        # Output: text parts, raw pieces, the next offset to copy verbatim.
        self.parts: list[str] = []
        self.out_len = 0
        self.raw_pieces: list[tuple] = []
        self.copy_from = 0
        self.cut_index = 0
        self.skipped: list[tuple[int, int]] = []
        # Where the text being scanned lies in the span space: 0 for the
        # source, a region's base inside an included file or prelude.
        self.base = 0
        self.ctx = None  # (splicer, base) of an included text, for final_pieces
        self.includes = None

    # -- helpers used by the expander and the directive handlers -------------

    def orig(self, offset: int) -> int:
        return self.base + self.splicer.orig(offset)

    def orig_end(self, offset: int) -> int:
        return self.base + self.splicer.orig_end(offset)

    def span(self, start: int, end: int) -> Span:
        base = self.base
        if not self.splicer.cuts:
            return Span(base + start, base + end)
        return Span(base + self.splicer.orig(start), base + max(self.splicer.orig(start), self.splicer.orig_end(end)))

    def tok_span(self, tok: Tok) -> Span:
        if tok.exp is None:
            return self.span(tok.start, tok.end)
        exp = tok.exp
        while exp.parent is not None:
            exp = exp.parent
        return Span(exp.invocation.start, exp.invocation.end, tok.exp)

    def error(self, code, span, message, **kw):
        self.sink.error(code, span, message, **kw)

    def warning(self, code, span, message, **kw):
        self.sink.warning(code, span, message, **kw)

    def presumed_line(self, orig_offset: int) -> int:
        return self.source.location(orig_offset).line

    def report_bad_characters(self, start: int, end: int) -> None:
        self.bad_reports += 1
        if self.bad_reports > self.limits.max_invalid_char_reports:
            return
        chars = self.text[start:end]
        shown = " ".join(f"`{c}`" if c.isprintable() and ord(c) < 128 else f"U+{ord(c):04X}" for c in chars[:8])
        if len(chars) > 8:
            shown += " ..."
        if '"' in chars or "'" in chars:
            hint = "GLSL has no string or character literals; remove the quotes"
        elif "\x00" in chars:
            hint = "the file contains NUL bytes; it is probably not a text file"
        else:
            hint = "only ASCII letters, digits, `_`, operators and white space may appear outside comments"
        plural = "s" if len(chars) > 1 else ""
        self.error("P001", self.span(start, end), f"invalid character{plural} {shown}", help=hint)
        if self.bad_reports == self.limits.max_invalid_char_reports:
            self.sink.note("P001", self.span(start, end), "further invalid characters are not reported")

    # -- output --------------------------------------------------------------

    def flush(self, upto: int) -> None:
        start = self.copy_from
        if upto > start:
            segment = self.text[start:upto]
            self.parts.append(segment)
            self.raw_pieces.append((self.out_len, self.out_len + len(segment), start, upto, None, self.ctx))
            self.out_len += len(segment)
            self.copy_from = upto

    def emit(self, text: str) -> None:
        if text:
            self.parts.append(text)
            self.out_len += len(text)

    def emit_simple(self, macro: Macro, start: int, end: int) -> None:
        """An object-like macro whose replacement expands no further."""
        self.flush(start)
        self.copy_from = end
        span = self.span(start, end)
        parts = self.parts
        parts.append(" ")
        begin = self.out_len + 1
        parts.append(macro.plain_text)
        parts.append(" ")
        self.out_len = begin + len(macro.plain_text) + 1
        if macro.plain_text:
            exp = Expansion(macro.name, macro.definition, span)
            self.raw_pieces.append((begin, begin + len(macro.plain_text), span.start, span.end, exp, None))

    def emit_expansion(self, tokens: list[Tok], start: int, end: int) -> None:
        orig_start = self.orig(start)
        orig_end = max(orig_start, self.orig_end(end))
        self.emit(" ")
        group = None  # [out_start, out_end, expansion]
        fallback = next((t.exp for t in tokens if t.exp is not None), None)
        for i, tok in enumerate(tokens):
            if i:
                self.emit(" ")
            begin = self.out_len
            self.emit(tok.text)
            exp = tok.exp or fallback
            if group is not None and group[2] is exp:
                group[1] = self.out_len
            else:
                if group is not None:
                    self.raw_pieces.append((group[0], group[1], orig_start, orig_end, group[2], None))
                group = [begin, self.out_len, exp]
        if group is not None:
            self.raw_pieces.append((group[0], group[1], orig_start, orig_end, group[2], None))
        self.emit(" ")

    # -- driver --------------------------------------------------------------

    def run(self) -> Preprocessed:
        self.source.line_directives.clear()
        self.source.regions.clear()
        self.install_predefined()
        for name, value in self.defines.items():
            self.macros[name] = Macro(name, None, tokenize_text(str(value)), None)
        stopped = False
        try:
            if self.includes is not None:
                self.includes.preludes_before_source()
            self.scan()
        except LimitExceeded as exc:
            stopped = True
            self.error(exc.code, exc.span, exc.message, help="simplify the macros or conditionals; processing stopped here")
        except RecursionError:
            stopped = True
            self.error("P070", Span(0, 0), "input nests too deeply to preprocess", help="reduce nesting")
        if not stopped:
            self.flush(len(self.text))
            self.conditionals.report_unterminated()
        return Preprocessed(
            self.source,
            "".join(self.parts),
            self.final_pieces(),
            self.version,
            self.version_span,
            self.extensions,
            self.pragmas,
            self.sink.items,
            self.skipped,
        )

    def final_pieces(self) -> list[Piece]:
        pieces: list[Piece] = []
        main = self.splicer
        if not main.cuts and not self.source.regions:
            return [Piece(o, e, a, b, exp) if exp is not None else Piece(o, e, a, b) for o, e, a, b, exp, _ in self.raw_pieces]
        for out_start, out_end, a, b, exp, ctx in self.raw_pieces:
            if exp is not None:
                pieces.append(Piece(out_start, out_end, a, b, exp))
                continue
            splicer, base = ctx if ctx is not None else (main, 0)
            if not splicer.cuts:
                pieces.append(Piece(out_start, out_end, base + a, base + b))
                continue
            start = a
            for cut in splicer.cuts_between(a, b) + [b]:
                if cut == start:
                    continue
                o = base + splicer.orig(start)
                pieces.append(Piece(out_start + start - a, out_start + cut - a, o, o + cut - start))
                start = cut
        return pieces

    def install_predefined(self) -> None:
        """GLSL 1.10 §3.3: "__LINE__ will substitute a decimal integer
        constant that is one more than the number of preceding new-lines in
        the current source string.  __FILE__ will substitute a decimal
        integer constant that says which source string number is currently
        being processed.  __VERSION__ will substitute a decimal integer
        reflecting the version number of the OpenGL shading language."
        GLSL ES 1.00 adds ``GL_ES`` (1) and, in fragment shaders with high
        precision, ``GL_FRAGMENT_PRECISION_HIGH`` (1)."""
        macros = self.macros
        for name in [n for n, m in macros.items() if m.predefined]:
            del macros[name]
        macros.update(_predefined_macros(self.version, self.stage == "fragment"))

    def scan(self) -> None:
        text = self.text
        n = len(text)
        pos = 0
        if text.startswith(BOM):
            # Editors on Windows write a UTF-8 byte-order mark, which is not in
            # the GLSL character set (1.10 §3.1) and which drivers reject; it is
            # skipped with a note (offsets still index the file as stored).
            self.sink.note("X007", Span(0, 1), "the file starts with a UTF-8 byte-order mark; it is skipped",
                           help="save the file as UTF-8 without a BOM; drivers reject it")
            self.copy_from = pos = 1
            self.emit(" ")
        at_line_start = True
        match = _ACTIVE.match
        plain_lines = _PLAIN_LINES.match
        macros = self.macros.keys()
        cuts = self.splicer.cuts
        conditionals = self.conditionals
        while pos < n:
            if not conditionals.active:
                pos = self.skip(pos)
                at_line_start = True
                continue
            m = match(text, pos)
            kind = m.lastgroup
            end = m.end()
            if kind == "nl":
                if not cuts:
                    # The following lines of ordinary text at once, when they
                    # use no macro: what the plain/nl/ws steps would do to
                    # ``pos``, ``at_line_start`` and the seen flags.
                    block_end = plain_lines(text, pos).end()
                    if block_end > end and macros.isdisjoint(find_identifiers(text, pos, block_end)):
                        block = text[pos:block_end]
                        if block.strip():
                            self.seen_content = self.seen_code = True
                        at_line_start = block.rstrip(" \t\v\f\r")[-1] == "\n"
                        pos = block_end
                        continue
                at_line_start = True
                if cuts and self.cut_index < len(cuts) and cuts[self.cut_index] <= pos:
                    extra = 0
                    while self.cut_index < len(cuts) and cuts[self.cut_index] <= pos:
                        extra += 1
                        self.cut_index += 1
                    self.flush(pos + 1)
                    self.emit("\n" * extra)
                pos = end
            elif kind == "plain":
                at_line_start = False
                self.seen_content = self.seen_code = True
                if macros.isdisjoint(find_identifiers(text, pos, end)):
                    pos = end
                else:
                    pos = self.expand_run(pos, end)
            elif kind == "ws":
                pos = end
            elif kind == "lc":
                self.flush(pos)
                self.emit(" ")
                self.copy_from = pos = end
            elif kind == "bc":
                close = text.find("*/", end)
                self.flush(pos)
                if close < 0:
                    self.error("P002", self.span(pos, end), "unterminated comment", help="close the comment with `*/`")
                    self.emit(" " + "\n" * text.count("\n", pos))
                    self.copy_from = pos = n
                else:
                    self.emit(" " + "\n" * text.count("\n", pos, close))
                    self.copy_from = pos = close + 2
            elif kind == "hash":
                if at_line_start and end - pos == 1:
                    pos = self.directive(pos)
                    at_line_start = False
                else:
                    self.seen_content = True
                    self.flush(pos)
                    self.emit(" ")
                    self.copy_from = end
                    self.error(
                        "P003",
                        self.span(pos, end),
                        f"`{m.group()}` is only allowed at the start of a directive line or in a macro body",
                        help="start the directive on a line of its own",
                    )
                    at_line_start = False
                    pos = end
            else:  # bad
                self.seen_content = True
                at_line_start = False
                self.report_bad_characters(pos, end)
                self.flush(pos)
                self.emit(" ")
                self.copy_from = pos = end

    def expand_run(self, start: int, end: int) -> int:
        """Expand the macros used in a run of ordinary text; returns where
        scanning continues (after the last invocation, which may extend past
        the run)."""
        text = self.text
        macros = self.macros
        pos = start
        while pos < end:
            m = TOKEN.match(text, pos)
            pos = m.end()
            if m.lastgroup != "id" or m.group() not in macros:
                continue
            macro = macros[m.group()]
            if macro.plain_text is not None and macros.keys().isdisjoint(macro.body_ids):
                self.emit_simple(macro, m.start(), pos)
                continue
            name = Tok("id", m.group(), m.start(), pos)
            result = self.expander.expand_from_text(name, pos)
            if result is None:
                continue
            tokens, after = result
            self.flush(name.start)
            self.emit_expansion(tokens, name.start, after)
            self.emit("\n" * text.count("\n", name.start, after))
            self.copy_from = after
            if after > end:
                return after
            pos = after
        return end

    def skip(self, pos: int) -> int:
        """Skip a group excluded by a conditional: only conditional
        directives are processed (GLSL follows C: other directives and any
        characters there are ignored).  Returns where active text resumes."""
        text = self.text
        n = len(text)
        region = start = pos
        search = _SKIPPED.search
        while True:
            m = search(text, pos)
            if m is None:
                self.emit("\n" * text.count("\n", region, n))
                self.copy_from = n
                self.skipped.append((self.orig(start), self.orig(n) if n else self.base))
                return n
            found = m.group()
            if found == "//":
                newline = text.find("\n", m.end())
                pos = n if newline < 0 else newline
                continue
            if found == "/*":
                close = text.find("*/", m.end())
                if close < 0:
                    self.error("P002", self.span(m.start(), m.end()), "unterminated comment", help="close the comment with `*/`")
                    pos = n
                else:
                    pos = close + 2
                continue
            hash_pos = m.end() - 1
            self.emit("\n" * text.count("\n", region, hash_pos))
            tokens, line_end, newlines, _bad = self.lex_directive(hash_pos + 1)
            if tokens and tokens[0].kind == "id" and tokens[0].text in _CONDITIONALS:
                self.conditionals.handle(tokens, self.span(hash_pos, line_end))
            self.emit("\n" * newlines)
            pos = region = line_end
            if self.conditionals.active:
                self.copy_from = line_end
                self.skipped.append((self.orig(start), self.orig(hash_pos)))
                return line_end

    # -- directives ----------------------------------------------------------

    def lex_directive(self, pos: int) -> tuple[list[Tok], int, int, list[tuple[int, int]]]:
        """Tokens of a directive line from ``pos``; returns the tokens, the
        offset of the terminating newline, the newlines inside block comments
        and the runs of invalid characters."""
        text = self.text
        match = TOKEN.match
        tokens: list[Tok] = []
        bad: list[tuple[int, int]] = []
        newlines = 0
        space = False
        while True:
            m = match(text, pos)
            if m is None:
                return tokens, len(text), newlines, bad
            kind = m.lastgroup
            if kind == "nl":
                return tokens, m.start(), newlines, bad
            if kind == "ws" or kind == "lc":
                space = True
                pos = m.end()
                continue
            if kind == "bc":
                close = text.find("*/", m.end())
                if close < 0:
                    self.error("P002", self.span(m.start(), m.end()), "unterminated comment", help="close the comment with `*/`")
                    return tokens, len(text), newlines + text.count("\n", pos), bad
                newlines += text.count("\n", pos, close)
                pos = close + 2
                space = True
                continue
            if kind == "bad":
                bad.append((m.start(), m.end()))
                pos = m.end()
                space = True
                continue
            tokens.append(Tok(kind, m.group(), m.start(), m.end(), space))
            space = False
            pos = m.end()

    def directive(self, hash_pos: int) -> int:
        """Process the directive whose ``#`` is at ``hash_pos``; returns the
        offset of the newline that ends it."""
        tokens, line_end, newlines, bad = self.lex_directive(hash_pos + 1)
        self.flush(hash_pos)
        self.emit("\n" * newlines)
        self.copy_from = line_end
        span = self.span(hash_pos, line_end)
        name = tokens[0].text if tokens else ""
        # The text of #error, #pragma and #include is free; the characters
        # before the name are not: GLSL 1.10 §3.3, the "#" "may also be
        # followed by spaces and horizontal tabs, preceding the directive".
        name_start = tokens[0].start if tokens else line_end
        free_text = name in ("error", "pragma", "include")
        for start, end in bad:
            if not free_text or start < name_start:
                self.report_bad_characters(start, end)
        first = not self.seen_content
        self.seen_content = True
        if not tokens:
            return line_end  # the null directive
        handler = pp_directives.HANDLERS.get(name) if tokens[0].kind == "id" else None
        if name in _CONDITIONALS:
            self.conditionals.handle(tokens, span)
        elif name == "version":
            pp_directives.version_directive(self, tokens, span, first)
            if self.includes is not None:
                self.includes.preludes_after_version()
        elif name == "include" and self.includes is not None:
            self.includes.directive(hash_pos, line_end, span)
        elif handler is not None:
            handler(self, tokens, span, hash_pos, line_end)
        else:
            self.error(
                "P004",
                self.tok_span(tokens[0]),
                f"unknown preprocessor directive `#{name}`",
                help="GLSL directives are #define #undef #if #ifdef #ifndef #elif #else #endif #error #pragma #extension #version #line",
            )
        return line_end

    # -- expressions -----------------------------------------------------------

    def evaluate_condition(self, tokens: list[Tok], span: Span) -> bool:
        """Value of an ``#if``/``#elif`` expression; errors count as false."""
        value = self.evaluate_expression(tokens, span, "#if")
        return bool(value)

    def evaluate_expression(self, tokens: list[Tok], span: Span, what: str) -> int | None:
        prepared: list[Tok] = []
        i = 0
        n = len(tokens)
        while i < n:
            tok = tokens[i]
            if tok.kind == "id" and tok.text == "defined":
                j = i + 1
                paren = j < n and tokens[j].text == "("
                if paren:
                    j += 1
                if j >= n or tokens[j].kind != "id":
                    self.error("P033", self.tok_span(tok), "`defined` must be followed by a macro name", help="write `defined NAME` or `defined(NAME)`")
                    return None
                value = "1" if tokens[j].text in self.macros else "0"
                j += 1
                if paren:
                    if j >= n or tokens[j].text != ")":
                        self.error("P033", self.tok_span(tok), "missing `)` after `defined(NAME`", help="close it: `defined(NAME)`")
                        return None
                    j += 1
                prepared.append(Tok("num", value, tok.start, tokens[j - 1].end, tok.space))
                i = j
                continue
            prepared.append(tok)
            i += 1
        expanded = self.expander.expand_tokens(prepared)
        es = self.version.is_es

        def undefined(tok: Tok) -> None:
            if es:
                self.error(
                    "P035",
                    self.tok_span(tok),
                    f"undefined identifier `{tok.text}` in {what} expression (not allowed in GLSL ES)",
                    help=f"use `defined({tok.text})` to test whether a macro is defined",
                )

        try:
            return evaluate(expanded, es=es, max_depth=self.limits.max_expression_depth, on_undefined=undefined)
        except ExprError as exc:
            where = self.tok_span(exc.token) if exc.token is not None else span
            helps = {
                "P034": "make sure the divisor cannot be zero",
                "P036": f"write an integer expression after {what}",
                "P037": "use a value at most 4294967295 (0xFFFFFFFF)",
                "P073": "simplify the expression",
            }
            self.error(exc.code, where, exc.message, help=helps.get(exc.code, "use integer literals, `defined` and C operators only"))
            return None


__all__ = ["CODES", "Limits", "preprocess"]
