"""A small LALR(1) driver with a contextual lexer, run from lark's tables.

lark compiles the grammar (:mod:`glslx.syntax.tables_build`); this module
runs the result without importing lark.  The tables come from the generated
module :mod:`glslx.syntax._tables` when its grammar hash matches the grammar
file, else they are built with lark in-process (slow; a grammar edit before
``python -m glslx.syntax.tables_build`` was run).

The driver does what lark's ``Lark.parse`` with the parser's postlexer and
error handler did, step for step, so the AST and every diagnostic are the
same (``tests/test_parser_runtime.py`` compares the two):

* the lexer is one compiled regular expression of the terminals, in lark's
  order (priority, then longest pattern), scanned over the text with one
  ``finditer``; the ignored terminals are skipped.  lark's contextual lexer
  gives every state of this grammar the same lexer, and
  :mod:`glslx.syntax.tables_build` refuses tables that would need more than
  one, so the tokens never depend on the parser state;
* each word is retyped with the version's keyword table, brackets are
  counted, tokens are counted, and while recovering tokens are skipped;
* :meth:`ParserState.feed` (lark's ``feed_token(token, is_end)``) is the one
  shift/reduce loop: per rule (length, callback or None for pass-through,
  goto symbol); a token the state has no action for is handed to the
  session's recovery, an unknown character to its bad-character report.
"""

from __future__ import annotations

import re

from .keywords import RESERVED, UNSIGNED, Joined, join_unsigned

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Any, Callable

END = "$END"


#: A token for the AST builder and the recovery: ``(type, value, start, end)``,
#: offsets into the lexed text.  A plain tuple: CPython builds one about ten
#: times faster than an instance of a class (one per token).
Token = tuple[str, str, int, int]


class GiveUp(Exception):
    """Recovery could not continue (lark would have raised ``kind``)."""

    def __init__(self, kind: str):
        super().__init__(kind)
        self.kind = kind


#: The group of :attr:`Lexer.scan`'s catch-all alternative (terminal names are upper case).
BAD_CHARACTER = "bad_character"


#: The ignored terminal that :class:`Lexer` folds into the match of the token after it.
SPACE = "WHITESPACE"


def _literal_character(pattern: str) -> str | None:
    """The character a terminal's pattern matches when it is one literal character."""
    if len(pattern) == 1 and re.escape(pattern) == pattern:
        return pattern
    if len(pattern) == 2 and pattern[0] == "\\" and not pattern[1].isalnum():
        return pattern[1]
    return None


class Lexer:
    """One compiled alternation of terminals, first alternative wins (as lark's scanner).

    ``scan`` iterates over the matches of the alternation plus a last,
    catch-all alternative (:data:`BAD_CHARACTER`, one character): the
    matches then tile the text, each where the previous one ended, exactly as
    repeated ``match`` calls would find them (no terminal matches the empty
    string).  Three things make the one pass cheaper, none changes a token:

    * a run of :data:`SPACE` (when it is an ignored terminal) is no match of
      its own but the match's first group, which may be empty: the token is
      ``text[m.end(1):m.end()]`` (half the matches were spaces).  No
      terminal starts with a space character (only :data:`SPACE` matches
      there, taking the whole run), and after the run the alternation
      matches what it would match there alone; trailing spaces, with
      nothing after them, still match as :data:`SPACE`;
    * each alternative names its terminal with an empty group *after* its
      pattern (``m.lastgroup``: the last group closed): an alternative that
      starts with a literal or a character set is then skipped by the
      regular expression engine at a character it cannot start with;
    * consecutive terminals that are one literal character each (``;``,
      ``{``, ...) are one character set, retyped by the character as lark's
      ``unless`` strings are (:attr:`unless`): the first of the run that
      matches a character is the one listed for it.
    """

    __slots__ = ("scan", "allowed", "unless")

    def __init__(self, names: tuple[str, ...], patterns: dict[str, str], flags: int, ignore: frozenset[str],
                 unless: dict[str, dict[str, str]]):
        retype = {kind: dict(strings) for kind, strings in unless.items()}
        alternatives: list[str] = []
        characters: dict[str, str] = {}  # a run of one-character terminals: character -> terminal

        def close_run() -> None:
            if len(characters) == 1:
                (name,) = characters.values()
                alternatives.append(f"(?:{patterns[name]})(?P<{name}>)")
            elif characters:
                group = f"characters_{len(alternatives)}"
                alternatives.append(f"[{''.join(re.escape(c) for c in characters)}](?P<{group}>)")
                retype[group] = dict(characters)
            characters.clear()

        for name in names:
            character = _literal_character(patterns[name]) if name not in retype else None
            if character is not None:
                characters.setdefault(character, name)
                continue
            close_run()
            alternatives.append(f"(?:{patterns[name]})(?P<{name}>)")
        close_run()
        alternatives.append(f"(?s:.)(?P<{BAD_CHARACTER}>)")
        space = f"(?:{patterns[SPACE]})?" if SPACE in ignore and SPACE in names else ""
        self.scan = re.compile(f"({space})(?:{'|'.join(alternatives)})", flags).finditer
        self.allowed = frozenset(names) - ignore
        #: group -> {matched text: terminal} for the groups that stand for several terminals
        self.unless = retype

    def tokens(self, text: str):
        """``(terminal, text, start, end)`` of each match of ``text`` (as :func:`run` reads them)."""
        unless = self.unless
        for m in self.scan(text):
            start, end = m.end(1), m.end()
            value = text[start:end]
            kind = m.lastgroup
            if kind in unless:
                kind = unless[kind].get(value, kind)
            yield kind, value, start, end


class Tables:
    """The parse table, the rules and the lexer, ready for :func:`run`."""

    def __init__(self, data: dict):
        symbols = data["symbols"]
        self.actions: list[dict[str, int]] = [
            dict(zip([symbols[k] for k in keys], acts)) for keys, acts in data["states"]
        ]
        rules = data["rules"]
        self.origins: tuple[str, ...] = tuple(origin for origin, _, _ in rules)
        self.sizes: tuple[int, ...] = tuple(size for _, size, _ in rules)
        self.callback_names: tuple[str | None, ...] = tuple(name for _, _, name in rules)
        self.start_state: int = data["start_state"]
        self.end_state: int = data["end_state"]
        terminals = data["terminals"]
        self._names = tuple(name for name, _, _ in terminals)
        self._patterns = {name: pattern for name, pattern, _ in terminals}
        self.ignore = frozenset(data["ignore"])
        self._flags = data["regex_flags"]
        if set(data["state_lexers"]) != {data["root_lexer"]}:
            raise ValueError("the tables give parser states different lexers; the runtime has one "
                             "(rebuild them with python -m glslx.syntax.tables_build, which refuses such a grammar)")
        self._lexer_spec = data["lexers"][data["root_lexer"]]
        self._lexer: Lexer | None = None
        self._chains: tuple = (None, {})

    def chains(self, callbacks: tuple) -> dict[tuple[int, int, str], tuple[int, tuple]]:
        """Memo of one-child reduction chains for ``callbacks``: (state
        below, state, token type) -> (the state after every reduction of a
        one-child rule the token causes there, the callbacks of those rules
        in order, pass-through rules left out).  Such reductions replace the
        top value and the top state and leave the rest of the stacks alone,
        so the chain depends on these three only."""
        owner, memo = self._chains
        if owner is not callbacks:
            memo = {}
            self._chains = (callbacks, memo)
        return memo

    @property
    def lexer(self) -> Lexer:
        """The lexer (compiled on first use)."""
        if self._lexer is None:
            order, unless = self._lexer_spec
            names = self._names
            retype = {
                names[regex]: {self._literal(names[s]): names[s] for s in strings} for regex, strings in unless
            }
            self._lexer = Lexer(tuple(names[i] for i in order), self._patterns, self._flags, self.ignore, retype)
        return self._lexer

    def _literal(self, name: str) -> str:
        # An "unless" string terminal: its pattern is an escaped literal.
        return re.sub(r"\\(.)", r"\1", self._patterns[name])

    def bind(self, builder) -> tuple:
        """Per rule: the builder's bound method, or None for a pass-through rule."""
        callbacks: list[Callable[[list], object] | None] = []
        for name, size in zip(self.callback_names, self.sizes):
            if name is None:
                if size != 1:  # the driver keeps the one child's value as the rule's value
                    raise ValueError("a pass-through grammar rule has more than one child")
                callbacks.append(None)
                continue
            method = getattr(builder, name, None)
            if method is None:
                raise LookupError(f"the AST builder has no method {name} for a grammar rule")
            callbacks.append(method)
        return tuple(callbacks)


def _generated_tables(grammar: bytes) -> dict | None:
    """The generated tables, if they were built from ``grammar``.

    The start-up check compares a CRC-32 of the grammar (the test suite
    checks the SHA-256 too); a stale table falls back to building with lark.
    """
    from zlib import crc32

    try:
        from . import _tables as generated
    except ImportError:
        return None
    # Read as Any: the literal tables' exact types are huge (a compiled
    # build would unpack every tuple of them).
    _tables: Any = generated
    if getattr(_tables, "GRAMMAR_CRC32", None) != crc32(grammar):
        return None
    return {
        "symbols": _tables.SYMBOLS,
        "states": _tables.STATES,
        "rules": _tables.RULES,
        "start_state": _tables.START_STATE,
        "end_state": _tables.END_STATE,
        "terminals": _tables.TERMINALS,
        "ignore": _tables.IGNORE,
        "regex_flags": _tables.REGEX_FLAGS,
        "lexers": _tables.LEXERS,
        "state_lexers": _tables.STATE_LEXERS,
        "root_lexer": _tables.ROOT_LEXER,
    }


def load_tables() -> Tables:
    """The generated tables when they match the grammar file, else lark's, built now."""
    from ..resources import grammar_bytes

    grammar = grammar_bytes()
    data = _generated_tables(grammar)
    if data is None:
        from .tables_build import build_tables

        data = build_tables(grammar)
    return Tables(data)


def _expected(actions: dict[str, int]) -> set[str]:
    return {name for name in actions if name.isupper()}


#: :meth:`ParserState.feed`'s answers.
NO_ACTION, SHIFTED, ACCEPTED = 0, 1, 2


class ParserState:
    """The parser's stacks (states, values) and the one shift/reduce loop,
    :meth:`feed`."""

    __slots__ = ("stack", "values", "feed")

    def __init__(self, tables: Tables, callbacks: tuple):
        self.stack: list[int] = [tables.start_state]
        self.values: list = []
        # ``feed`` is a closure over the tables (cell variables are read
        # faster than attributes: it runs once per token).
        self.feed = _feeder(tables, callbacks, self.stack, self.values)


def _feeder(tables: Tables, callbacks: tuple, stack: list[int], values: list) -> Callable[..., int]:
    actions = tables.actions
    origins = tables.origins
    sizes = tables.sizes
    final_state = tables.end_state
    chains: dict[tuple[int, int, str], tuple[int, tuple]] = tables.chains(callbacks)

    def chain(below: int, state: int, kind: str) -> tuple[int, tuple]:
        # The one-child reductions ``kind`` causes from ``state`` above ``below``.
        below_actions = actions[below]
        steps: list[Callable[[list], object]] = []
        while True:
            act = actions[state].get(kind)
            if act is None or act >= 0 or sizes[~act] != 1:
                return state, tuple(steps)
            callback = callbacks[~act]
            if callback is not None:
                steps.append(callback)
            state = below_actions[origins[~act]]

    def feed(token: Token, is_end: bool = False) -> int:
        """Reduce as the table says for ``token`` (of type ``token[0]``),
        then shift it: :data:`SHIFTED`; at the end of input (``is_end``)
        reduce until the start symbol is accepted: :data:`ACCEPTED`, its
        value on top of ``values``.  :data:`NO_ACTION` when the table has
        no action for it in the state reached (the stacks keep the
        reductions made so far, for the recovery)."""
        kind = token[0]
        end_state = final_state if is_end else -1
        state = stack[-1]
        while True:
            act = actions[state].get(kind)
            if act is None:
                return NO_ACTION
            if act >= 0:
                if is_end:
                    raise AssertionError("the end of input is never shifted")
                stack.append(act)
                values.append(token)
                return SHIFTED
            rule = ~act
            size = sizes[rule]
            if size == 1 and not is_end:  # a memoised chain: the top value and state are replaced
                key = (stack[-2], state, kind)
                known = chains.get(key)
                if known is None:
                    known = chains[key] = chain(stack[-2], state, kind)
                state, steps = known
                if steps:
                    value = values[-1]
                    for callback in steps:
                        value = callback([value])
                    values[-1] = value
                stack[-1] = state
                continue
            callback = callbacks[rule]
            if size == 1:  # at the end: one reduction at a time, the start symbol may be reached
                if callback is not None:
                    values[-1] = callback([values[-1]])
                state = stack[-1] = actions[stack[-2]][origins[rule]]
            else:
                if size:
                    children = values[-size:]
                    del values[-size:]
                    del stack[-size:]
                else:
                    children = []
                values.append(callback(children))
                state = actions[stack[-1]][origins[rule]]
                stack.append(state)
            if state == end_state:
                return ACCEPTED

    return feed


def run(tables: Tables, callbacks: tuple, text: str, session):
    """Lex and parse ``text``; returns the start symbol's value.

    ``session`` supplies the keyword table (``table``), the limits
    (``max_nesting``, ``max_tokens``), the reports that end the parse
    (``too_deep``, ``too_many_tokens``: they raise), ``reserved_word``,
    ``bad_character`` and the recovery: ``unexpected(token, kind, expected,
    states, stack, values)`` (True: feed the token after all), and
    ``skipping``/``skip_ends_before`` while it skips tokens.
    Raises :class:`GiveUp` where lark's recovery would have given up.
    """
    lexer = tables.lexer
    actions = tables.actions
    ignore = tables.ignore
    words: dict[str, str] = session.table
    max_nesting: int = session.max_nesting
    max_tokens: int = session.max_tokens
    unless = lexer.unless
    opens = ("LPAREN", "LSQB", "LBRACE")
    closes = ("RPAREN", "RSQB", "RBRACE")
    bad = BAD_CHARACTER
    identifier = "IDENTIFIER"
    parser = ParserState(tables, callbacks)
    feed = parser.feed
    stack, values = parser.stack, parser.values
    depth = 0
    count = 0
    skipping: bool = False
    last: Token | None = None  # the token $END takes its position from (lark's rule)
    last_lexed: Token | None = None

    matches = lexer.scan(text)
    joining = words.get("unsigned") == UNSIGNED
    if joining:
        matches = join_unsigned(matches, ignore)
    for m in matches:
        # Every alternative is a named group (an annotation, not typing.cast: no call per token).
        kind: str = m.lastgroup  # type: ignore[assignment]
        if kind in ignore:
            continue
        start = m.end(1)  # after the spaces (Lexer)
        if kind == bad:
            session.bad_character(start, text[start])
            last = last_lexed
            continue
        pos = m.end()
        value = m.text if joining and isinstance(m, Joined) else text[start:pos]
        if kind in unless:
            kind = unless[kind].get(value, kind)
        if kind == identifier:
            word = words.get(value)
            if word is not None:
                if word is RESERVED or word is UNSIGNED:
                    session.reserved_word(value, start, pos)
                else:
                    kind = word
        elif kind in opens:
            depth += 1
            if depth > max_nesting:
                session.too_deep(start, pos)
        elif kind in closes:
            if depth:
                depth -= 1
        count += 1
        if count > max_tokens:
            session.too_many_tokens(start, pos)
        token: Token = (kind, value, start, pos)
        last_lexed = token
        if skipping:
            if not session.skip_ends_before(kind, actions[stack[-1]]):
                skipping = session.skipping
                continue
            skipping = session.skipping
        last = token
        if not feed(token):
            if session.unexpected(token, kind, _expected(actions[stack[-1]]), actions, stack, values):
                if not feed(token):
                    raise GiveUp("UnexpectedToken")
            skipping = session.skipping
            last = last_lexed

    # -- the end of input: lark stops at a second error there
    for attempt in range(2):
        end_token: Token = (END, "", last[2], last[3]) if last is not None else (END, "", 0, 0)
        if feed(end_token, is_end=True):
            return values[-1]
        if attempt:
            break
        session.unexpected(end_token, END, _expected(actions[stack[-1]]), actions, stack, values)
        last = last_lexed
    raise GiveUp("UnexpectedToken")
