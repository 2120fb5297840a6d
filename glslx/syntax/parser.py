"""The GLSL parser: preprocessed text -> :class:`~glslx.ast.nodes.TranslationUnit`.

The LALR(1) tables and the contextual lexer's terminal sets are lark's
(compiled from ``grammar/glsl.lark`` by :mod:`glslx.syntax.tables_build`
into :mod:`glslx.syntax._tables`); :mod:`glslx.syntax.lalr_runtime` runs
them without importing lark and builds the AST during parsing with the
callbacks of :class:`~glslx.syntax.to_ast.AstBuilder`, so no parse tree is
made and nothing recurses.  While lexing, words are retyped with the
version's keyword table, tokens and bracket nesting are counted, and tokens
are skipped while recovering from a syntax error.

:func:`glslx.syntax.reference.parse_reference` does the same with lark's own
parser, postlexer and error handler (the tests compare the two).

Limits: brackets ``( [ {`` may nest :data:`MAX_NESTING` deep (``X004``), a
source may have :data:`MAX_TOKENS` tokens (``X006``), and parsing stops after
:data:`MAX_SYNTAX_ERRORS` syntax errors (``S006``); each of these ends the
parse with ``unit`` None.

Error recovery: at an unexpected token the parser reports it, pops its stack
back to the innermost point where a declaration or statement may start (the
enclosing ``{ ... }`` or the translation unit) and skips tokens up to the next
``;`` or the ``}`` closing that block, so several errors are reported.
"""

from __future__ import annotations

import _thread  # the lock alone; `threading` costs the hook start-up time
import re

from ..codes import declare
from ..diagnostics import Diagnostic, DiagnosticSink
from ..records import field, record
from ..source import SourceFile, Span
from ..version import Version
from .keywords import extension_of_type_word, keyword_table
from .lalr_runtime import END, GiveUp, Tables, load_tables, run
from .pp_extensions import enabled_extensions
from .preprocessed import Piece, Preprocessed
from .to_ast import AstBuilder

MAX_NESTING = 256
MAX_TOKENS = 2_000_000
MAX_SYNTAX_ERRORS = 50

CODES: dict[str, tuple[str, str]] = declare(__name__, {
    "S001": ("syntax-error", "a token that the grammar does not allow here"),
    "S002": ("invalid-token", "characters that do not form a GLSL token"),
    "S003": ("reserved-word", "a word the language version reserves for future use"),
    "S004": ("literal-suffix-unsupported", "a literal suffix (`u`, `f`, `lf`) the language version lacks"),
    "S005": ("invalid-octal-literal", "an octal integer literal with the digit 8 or 9"),
    "S006": ("too-many-syntax-errors", "parsing stopped after too many syntax errors"),
    "S007": ("integer-literal-out-of-range", "an integer literal that needs more than 32 bits"),
})

_OPEN = frozenset(("LPAREN", "LSQB", "LBRACE"))
_CLOSE = frozenset(("RPAREN", "RSQB", "RBRACE"))

# Terminal names as the user reads them.
_DISPLAY = {
    "IDENTIFIER": "identifier",
    "INTCONSTANT": "integer",
    "FLOATCONSTANT": "float",
    "BOOLCONSTANT": "`true` or `false`",
    "BUILTIN_TYPE": "type",
    "QUALIFIER": "qualifier",
    "PRECISION_QUALIFIER": "precision qualifier",
    "$END": "end of input",
    "LPAREN": "`(`",
    "RPAREN": "`)`",
    "LSQB": "`[`",
    "RSQB": "`]`",
    "LBRACE": "`{`",
    "RBRACE": "`}`",
    "SEMICOLON": "`;`",
    "COMMA": "`,`",
    "COLON": "`:`",
    "DOT": "`.`",
    "QUESTION": "`?`",
    "EQUAL": "`=`",
    "ASSIGN_OP": "compound assignment",
    "BINARY_OP": "binary operator",
    "ADD_OP": "`+`",
    "INC_OP": "`++`",
    "BANG": "`!`",
    "TILDE": "`~`",
}
# The order in which expected tokens are listed: closers first, operators last.
_EXPECTED_ORDER = [
    "SEMICOLON", "RPAREN", "RSQB", "RBRACE", "COMMA", "COLON", "EQUAL", "IDENTIFIER", "expression",
    "BUILTIN_TYPE", "LPAREN", "LBRACE", "LSQB", "QUALIFIER", "PRECISION_QUALIFIER",
]
_EXPRESSION_STARTS = frozenset(("IDENTIFIER", "INTCONSTANT", "FLOATCONSTANT", "LPAREN"))
_MAX_EXPECTED_SHOWN = 6


TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from ..ast.nodes import TranslationUnit


@record
class ParseResult:
    """The unit (None when parsing stopped at a limit) and the parser's diagnostics."""

    unit: TranslationUnit | None
    diagnostics: list[Diagnostic] = field(default_factory=list)

    @property
    def has_errors(self) -> bool:
        return any(d.is_error for d in self.diagnostics)


class _Abort(Exception):
    """Stops the parse at a limit; the diagnostic is already reported."""


def _user_token(token) -> str:
    kind, text = token[0], token[1]  # a lalr_runtime.Token
    if kind == "$END":
        return "end of input"
    if kind == "IDENTIFIER":
        return f"identifier `{text}`"
    if kind in ("INTCONSTANT", "FLOATCONSTANT"):
        return f"number `{text}`"
    return f"`{text}`"


_WORD_BEFORE = re.compile(r"([A-Za-z_]\w*)[ \t\r\n]*\Z")


def _interpolation_word_help(pp, start: int):
    """Help for ``flat varying ...`` (``noperspective``, ``smooth``) below
    GLSL 1.30, where the word is no keyword: GL_EXT_gpu_shader4 §4.3.8
    makes ``flat`` and ``noperspective`` interpolation qualifiers of
    varyings; core GLSL has them from 1.30."""
    version = pp.version
    if version.is_es or version.number >= 130:
        return None
    found = _WORD_BEFORE.search(pp.text, max(0, start - 64), start)
    if found is None or found.group(1) not in ("flat", "noperspective", "smooth"):
        return None
    word = found.group(1)
    if word == "smooth":
        return "`smooth` is a qualifier from GLSL 1.30: varyings are smoothly interpolated anyway, so remove it"
    return (f"`{word}` is an interpolation qualifier of GL_EXT_gpu_shader4 (core from GLSL 1.30): add "
            "`#extension GL_EXT_gpu_shader4 : enable` after the #version line")


def _expected_text(expected) -> str:
    names = set(expected)
    if _EXPRESSION_STARTS <= names:
        names -= _EXPRESSION_STARTS - {"IDENTIFIER"}
        names -= {"BOOLCONSTANT", "INC_OP", "ADD_OP", "BANG", "TILDE"}
        names.add("expression")
    rank = {name: i for i, name in enumerate(_EXPECTED_ORDER)}
    ordered = sorted(names, key=lambda n: (rank.get(n, len(rank)), n))
    shown = [_DISPLAY.get(n, n if n == "expression" else f"`{n.lower()}`") for n in ordered]
    if len(shown) > _MAX_EXPECTED_SHOWN:
        return ", ".join(shown[:_MAX_EXPECTED_SHOWN]) + ", ..."
    if len(shown) > 1:
        return ", ".join(shown[:-1]) + " or " + shown[-1]
    return shown[0] if shown else "nothing"



class _Session:
    """Per-parse state and the recovery policy, shared by the run-time driver and
    the lark reference (its postlexer and error handler)."""

    def __init__(self, pp: Preprocessed, sink: DiagnosticSink, table: dict[str, str]):
        self.max_nesting = MAX_NESTING  # the module's limits as they are now (tests lower them)
        self.max_tokens = MAX_TOKENS
        self.pp = pp
        self.sink = sink
        self.table = table
        self.depth = 0
        self.tokens = 0
        self.syntax_errors = 0
        self.skipping = False
        self.skip_depth = 0
        self.last_bad_char: Diagnostic | None = None
        self.bad_chars = ""

    # -- reports while lexing
    def reserved_word(self, word: str, start: int, end: int) -> None:
        help, fix = precision_statement_help(self.pp, start) if word in ("precision", "lowp", "mediump", "highp") \
            else (None, None)
        extension = extension_of_type_word(word)
        if extension is not None and help is None:
            help = f"`{word}` is a type of {extension}: add `#extension {extension} : enable` (not `disable`)"
        if word == "unsigned" and help is None:
            version = self.pp.version
            help = ("write `uint`" if version.number >= (300 if version.is_es else 130) else
                    "`unsigned int` is a type of GL_EXT_gpu_shader4: add `#extension GL_EXT_gpu_shader4 : enable`, "
                    "or use `int`")
        self.sink.error("S003", self.pp.span(start, end), f"`{word}` is a reserved word in GLSL {self.pp.version}",
                        help=help, fix=fix)

    def too_deep(self, start: int, end: int) -> None:
        self.sink.error("X004", self.pp.span(start, end), f"brackets nest deeper than {MAX_NESTING} levels")
        raise _Abort

    def too_many_tokens(self, start: int, end: int) -> None:
        self.sink.error("X006", self.pp.span(start, end), f"the source has more than {MAX_TOKENS} tokens")
        raise _Abort

    def bad_character(self, position: int, char: str) -> None:
        pp = self.pp
        sink = self.sink
        span = pp.span(position, position + 1)
        previous = self.last_bad_char
        if previous is not None and sink.items and sink.items[-1] is previous and previous.span.end == span.start:
            previous.span = previous.span.join(span)
            self.bad_chars += char
            previous.message = f"`{self.bad_chars}` is not part of any GLSL token"
            return
        self.bad_chars = char
        self.last_bad_char = sink.error("S002", span, f"`{char}` is not part of any GLSL token")

    # -- recovery
    def skip_ends_before(self, kind: str, actions) -> bool:
        """While skipping: True when the token (of type ``kind``) should reach the
        parser; ``actions`` are those of the parser's current state."""
        if kind == "LBRACE":
            self.skip_depth += 1
        elif kind == "RBRACE":
            if self.skip_depth == 0:
                self.skipping = False
                # The `}` closes the block we resynchronised in, if there is one.
                return "RBRACE" in actions
            self.skip_depth -= 1
            if self.skip_depth == 0:
                self.skipping = False
        elif kind == "SEMICOLON" and self.skip_depth == 0:
            self.skipping = False
        return False

    def unexpected(self, token, kind: str, expected, states, stack: list, values: list) -> bool:
        """Report a token the grammar does not allow and resynchronise the stack;
        True when the token (a ``}``) should be fed to the parser after all."""
        pp = self.pp
        sink = self.sink
        self.syntax_errors += 1
        if self.syntax_errors > MAX_SYNTAX_ERRORS:
            sink.error("S006", pp.span(token[2], token[3]),
                       f"too many syntax errors; stopped after {MAX_SYNTAX_ERRORS}")
            raise _Abort
        if kind == END:
            end = len(pp.text)
            sink.error("S001", pp.span(max(0, end - 1), end) if end else Span(0, 0),
                       f"unexpected end of input; expected {_expected_text(expected)}")
            _pop_to_end(states, stack, values)
            return False
        help, fix = precision_statement_help(pp, token[2])
        if help is None:
            help = _interpolation_word_help(pp, token[2])
        sink.error("S001", pp.span(token[2], token[3]),
                   f"unexpected {_user_token(token)}; expected {_expected_text(expected)}", help=help, fix=fix)
        _sync_states(states, stack, values)
        if kind == "SEMICOLON":
            return False
        if kind == "RBRACE":
            return "RBRACE" in states[stack[-1]]
        self.skipping = True
        self.skip_depth = 1 if kind == "LBRACE" else 0
        return False


_PRECISION_STATEMENT = re.compile(r"\s*precision\s+(lowp|mediump|highp)\s+\w+\s*;")


def precision_statement_help(pp, position: int):
    """``(help, fix)`` when the statement around ``position`` is a
    ``precision`` statement, which desktop GLSL 1.10 does not have (GLSL ES
    1.00 §4.5.3 defines it; desktop GLSL reserves the words in 1.20 and
    defines them in 1.30): the fix removes the statement.  ``(None, None)``
    otherwise."""
    text = pp.text
    start = max(text.rfind(";", 0, position), text.rfind("}", 0, position), text.rfind("{", 0, position)) + 1
    end = text.find(";", position)
    match = _PRECISION_STATEMENT.match(text, start) if end != -1 else None
    if match is None or match.end() != end + 1:
        return None, None
    help = (f"precision statements are GLSL ES (and desktop GLSL 1.30+); this file is desktop GLSL "
            f"{pp.version.number if pp.version else 110}: remove the statement (or guard it with "
            "`#ifdef GL_ES` ... `#endif` when the shader is shared with WebGL)")
    begin = match.start() + len(match.group(0)) - len(match.group(0).lstrip())
    span = pp.span(begin, match.end())
    if span.expansion is not None:
        return help, None
    from ..diagnostics import Edit, Fix
    return help, Fix((Edit(span, ""),), message="remove the precision statement")


def _sync_states(states, stack: list, values: list) -> None:
    """Pop the LALR stack back to where a declaration or statement may start."""
    index = len(stack) - 1
    while index > 0:
        actions = states[stack[index]]
        if "BUILTIN_TYPE" in actions and ("RBRACE" in actions or END in actions):
            break
        index -= 1
    del stack[index + 1 :]
    del values[index:]


def _pop_to_end(states, stack: list, values: list) -> None:
    """Pop the LALR stack back to a state that accepts the end of input."""
    index = len(stack) - 1
    while index > 0 and END not in states[stack[index]]:
        index -= 1
    del stack[index + 1 :]
    del values[index:]


def _new_session(pp: Preprocessed) -> _Session:
    sink = DiagnosticSink(pp.source, limit=10_000)
    extensions = enabled_extensions(pp.extensions, pp.version)
    return _Session(pp, sink, keyword_table(pp.version, extensions))


# -- the run-time parser -----------------------------------------------------------


class _Runtime:
    def __init__(self, tables: Tables):
        self.tables = tables
        self.builder = AstBuilder()
        self.callbacks = tables.bind(self.builder)


_RUNTIME: _Runtime | None = None
_LOCK = _thread.allocate_lock()  # the builder is shared: one parse at a time


def _shared_runtime() -> _Runtime:
    global _RUNTIME
    if _RUNTIME is None:
        _RUNTIME = _Runtime(load_tables())
    return _RUNTIME


def parse(pp: Preprocessed) -> ParseResult:
    """Parse preprocessed text; never raises on any input."""
    session = _new_session(pp)
    sink = session.sink
    with _LOCK:
        runtime = _shared_runtime()
        runtime.builder.begin(pp, sink)
        try:
            unit = run(runtime.tables, runtime.callbacks, pp.text, session)
        except _Abort:
            unit = None
        except GiveUp as error:  # recovery gave up (end of input)
            if not sink.has_errors:
                sink.error("S001", Span(0, 0), f"syntax error: {error.kind}")
            unit = None
        finally:
            runtime.builder.end()
    return ParseResult(unit, sink.items)


def verbatim(source: SourceFile, version: Version = Version(110)) -> Preprocessed:
    """A :class:`Preprocessed` for directive-free text: the text unchanged."""
    text = source.text
    return Preprocessed(source, text, [Piece(0, len(text), 0, len(text))], version)


def parse_text(text: str, path: str = "<string>") -> ParseResult:
    """Preprocess (when :mod:`glslx.syntax.preprocess` is available) and parse.

    The diagnostics are the preprocessor's followed by the parser's.
    """
    source = SourceFile(path, text)
    try:
        from .preprocess import preprocess
    except ImportError:
        pp = verbatim(source)
    else:
        pp = preprocess(source)
    result = parse(pp)
    return ParseResult(result.unit, list(pp.diagnostics) + result.diagnostics)
