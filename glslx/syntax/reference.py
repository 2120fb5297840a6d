"""lark's own LALR parser and contextual lexer, driven as :func:`glslx.syntax.parser.parse`
drives the runtime: the reference that ``tests/test_parser_runtime.py`` compares
:mod:`glslx.syntax.lalr_runtime` with, and the parser ``tests/test_grammar_strict.py``
builds with ``strict=True`` so a grammar conflict fails.

Only tests and :mod:`glslx.syntax.tables_build` need lark; the check path never
imports this module.
"""

from __future__ import annotations

import os

from ..records import record
from ..resources import grammar_bytes
from ..source import Span
from .keywords import RESERVED, UNSIGNED
from .lalr_runtime import END
from .parser import _CLOSE, _LOCK, _OPEN, MAX_NESTING, MAX_TOKENS, ParseResult, _Abort, _new_session, _Session
from .preprocessed import Preprocessed
from .to_ast import AstBuilder


def _join_unsigned(stream):
    """lark tokens with ``unsigned`` + ``int`` joined into one ``unsigned
    int`` word (:func:`glslx.syntax.keywords.join_unsigned` for the runtime)."""
    pending = None
    for token in stream:
        if pending is not None:
            if token.type == "IDENTIFIER" and token.value == "int":
                yield _joined(pending, token)
                pending = None
                continue
            yield pending
            pending = None
        if token.type == "IDENTIFIER" and token.value == "unsigned":
            pending = token
            continue
        yield token
    if pending is not None:
        yield pending


def _joined(first, last):
    from lark import Token

    return Token("IDENTIFIER", "unsigned int", start_pos=first.start_pos, line=first.line,
                 column=first.column, end_line=last.end_line, end_column=last.end_column,
                 end_pos=last.end_pos)


class _PostLexer:
    """lark postlexer: retypes words, enforces the limits, drops tokens while recovering."""

    def __init__(self, terminals: tuple[str, ...]):
        # Every terminal in every state: words are retyped here, and C wants maximal munch.
        self.always_accept = terminals
        self.session: _Session | None = None
        self.parser_state = None

    def process(self, stream):
        session = self.session
        table = session.table
        if table.get("unsigned") == UNSIGNED:
            stream = _join_unsigned(stream)
        for token in stream:
            kind = token.type
            if kind == "IDENTIFIER":
                word = table.get(token.value)
                if word is not None:
                    if word is RESERVED or word is UNSIGNED:
                        session.reserved_word(token.value, token.start_pos, token.end_pos)
                    else:
                        token.type = word
            elif kind in _OPEN:
                session.depth += 1
                if session.depth > MAX_NESTING:
                    session.too_deep(token.start_pos, token.end_pos)
            elif kind in _CLOSE:
                if session.depth:
                    session.depth -= 1
            session.tokens += 1
            if session.tokens > MAX_TOKENS:
                session.too_many_tokens(token.start_pos, token.end_pos)
            if session.skipping:
                state = self.parser_state
                if not session.skip_ends_before(token.type, state.parse_conf.states[state.position]):
                    continue
            yield token


def _cache_file(grammar_text: str, strict: bool) -> str | bool:
    """A cache path under the user cache directory, or False when unusable."""
    import lark

    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    import hashlib

    digest = hashlib.sha256(f"{grammar_text}{lark.__version__}{strict}".encode()).hexdigest()[:16]
    from pathlib import Path

    directory = Path(base) / "glslx"
    try:
        directory.mkdir(parents=True, exist_ok=True)
        probe = directory / f".probe-{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError:
        return False
    return str(directory / f"grammar-{digest}.lark-cache")


@record
class _Parser:
    lark: object
    postlexer: _PostLexer
    builder: AstBuilder


def build_parser(strict: bool = False) -> _Parser:
    """Build the lark parser (cached on disk unless ``strict``).

    ``strict=True`` makes lark reject any shift/reduce or reduce/reduce
    conflict (lark >= 1.2); the grammar has none.
    """
    from .tables_build import build_lark, grammar_terminals

    text = grammar_bytes().decode("utf-8")
    postlexer = _PostLexer(grammar_terminals(text))
    builder = AstBuilder()
    cache = False if strict else _cache_file(text, strict)
    instance = build_lark(text, strict=strict, transformer=builder, postlex=postlexer, cache=cache)
    _speed_up_callbacks(instance)
    return _Parser(instance, postlexer, builder)


def _speed_up_callbacks(instance) -> None:
    """Key lark's callback table by the parse table's own rule objects, and pass
    single-child ``?`` rules through (as the run-time driver does)."""
    from operator import itemgetter

    from lark.parsers.lalr_analysis import Reduce

    inner = instance.parser.parser.parser  # lark's layout (the builder needs the tokens as tuples)
    callbacks = inner.callbacks
    rules = {arg for actions in inner.parse_table.states.values() for action, arg in actions.values()
             if action is Reduce}
    first_child = itemgetter(0)
    faster = {}
    for rule in rules:
        if rule.options.expand1 and len(rule.expansion) == 1 and not rule.alias:
            faster[rule] = first_child
        else:
            faster[rule] = _with_plain_tokens(callbacks[rule])
    inner.callbacks = faster


def _plain(token):
    """A lark token as the AST builder reads tokens (:data:`~glslx.syntax.lalr_runtime.Token`)."""
    return (token.type, token.value, token.start_pos, token.end_pos)


def _with_plain_tokens(callback):
    """``callback`` with the lark tokens among its children made plain tuples."""
    from lark import Token

    def call(children):
        return callback([_plain(child) if isinstance(child, Token) else child for child in children])

    return call


_REFERENCE: _Parser | None = None


def _make_error_handler(session: _Session, postlexer: _PostLexer):
    from lark.exceptions import UnexpectedCharacters, UnexpectedToken

    def on_error(error) -> bool:
        if isinstance(error, UnexpectedCharacters):
            session.bad_character(error.pos_in_stream, error.char)
            return True
        if not isinstance(error, UnexpectedToken):
            return False
        token = error.token
        interactive = error.interactive_parser
        state = interactive.parser_state
        if token.type != END:
            postlexer.parser_state = state
        if session.unexpected(_plain(token), token.type, error.expected, state.parse_conf.states,
                              state.state_stack, state.value_stack):
            interactive.feed_token(token)
        return True

    return on_error


def parse_reference(pp: Preprocessed) -> ParseResult:
    """:func:`parse` done by lark's own LALR parser and contextual lexer (for tests)."""
    from lark.exceptions import UnexpectedInput

    global _REFERENCE
    session = _new_session(pp)
    sink = session.sink
    with _LOCK:
        if _REFERENCE is None:
            _REFERENCE = build_parser()
        parser = _REFERENCE
        parser.postlexer.session = session
        parser.builder.begin(pp, sink)
        try:
            unit = parser.lark.parse(pp.text, on_error=_make_error_handler(session, parser.postlexer))
        except _Abort:
            unit = None
        except UnexpectedInput as error:  # recovery gave up (end of input)
            if not sink.has_errors:
                sink.error("S001", Span(0, 0), f"syntax error: {error.__class__.__name__}")
            unit = None
        finally:
            parser.postlexer.session = None
            parser.postlexer.parser_state = None
            parser.builder.end()
    return ParseResult(unit, sink.items)
