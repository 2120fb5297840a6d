"""A small LALR(1) driver with a contextual lexer, run from lark's tables.

lark compiles the grammar (:mod:`glslx.syntax.tables_build`); this module
runs the result without importing lark.  The tables come from the generated
module :mod:`glslx.syntax._tables` when its grammar hash matches the grammar
file, else they are built with lark in-process (slow; a grammar edit before
``python -m glslx.syntax.tables_build`` was run).

The driver does what lark's ``Lark.parse`` with the parser's postlexer and
error handler did, step for step, so the AST and every diagnostic are the
same (``tests/test_parser_runtime.py`` compares the two):

* the lexer of the current parser state matches one compiled regular
  expression of that state's terminals, in lark's order (priority, then
  longest pattern); the ignored terminals are skipped;
* each word is retyped with the version's keyword table, brackets are
  counted, tokens are counted, and while recovering tokens are skipped;
* shift/reduce with per-rule (length, callback or None for pass-through,
  goto symbol); a token the state has no action for is handed to the
  session's recovery, an unknown character to its bad-character report.
"""

from __future__ import annotations

import re

from .keywords import RESERVED

END = "$END"


class Token:
    """A token for the AST builder: what lark's token offers the callbacks."""

    __slots__ = ("type", "value", "start_pos", "end_pos")

    def __init__(self, type: str, value: str, start_pos: int, end_pos: int):
        self.type = type
        self.value = value
        self.start_pos = start_pos
        self.end_pos = end_pos

    def __str__(self) -> str:
        return self.value

    def __repr__(self) -> str:
        return f"Token({self.type!r}, {self.value!r}, {self.start_pos}, {self.end_pos})"


class GiveUp(Exception):
    """Recovery could not continue (lark would have raised ``kind``)."""

    def __init__(self, kind: str):
        super().__init__(kind)
        self.kind = kind


#: The group of :attr:`Lexer.scan`'s catch-all alternative (terminal names are upper case).
BAD_CHARACTER = "bad_character"


class Lexer:
    """One compiled alternation of terminals, first alternative wins (as lark's scanner).

    ``scan`` iterates over the matches of the same alternation plus a last,
    catch-all alternative (group :data:`BAD_CHARACTER`, one character): the
    matches then tile the text, each where the previous one ended, exactly as
    repeated ``match`` calls would find them (no terminal matches the empty
    string).
    """

    __slots__ = ("match", "scan", "allowed", "unless")

    def __init__(self, names: tuple[str, ...], patterns: dict[str, str], flags: int, ignore: frozenset[str],
                 unless: dict[str, dict[str, str]]):
        alternation = "|".join(f"(?P<{name}>{patterns[name]})" for name in names)
        self.match = re.compile(alternation, flags).match
        self.scan = re.compile(f"{alternation}|(?P<{BAD_CHARACTER}>(?s:.))", flags).finditer
        self.allowed = frozenset(names) - ignore
        self.unless = unless


class Tables:
    """The parse table, the rules and the lexers, ready for :func:`run`."""

    def __init__(self, data: dict):
        symbols = data["symbols"]
        self.actions: list[dict[str, int]] = [
            dict(zip([symbols[k] for k in keys], acts)) for keys, acts in data["states"]
        ]
        rules = data["rules"]
        self.origins = tuple(origin for origin, _, _ in rules)
        self.sizes = tuple(size for _, size, _ in rules)
        self.callback_names = tuple(name for _, _, name in rules)
        self.start_state = data["start_state"]
        self.end_state = data["end_state"]
        terminals = data["terminals"]
        self._names = tuple(name for name, _, _ in terminals)
        self._patterns = {name: pattern for name, pattern, _ in terminals}
        self.ignore = frozenset(data["ignore"])
        self._flags = data["regex_flags"]
        self._lexer_specs = data["lexers"]
        self.state_lexers = data["state_lexers"]
        self.root_lexer = data["root_lexer"]
        self._compiled: dict[tuple, Lexer] = {}  # by terminal set (and "unless" map)
        self._lexers: list[Lexer | None] = [None] * len(self._lexer_specs)
        self.single_lexer = len(set(self.state_lexers)) == 1
        self._chains: tuple = (None, {})

    def chains(self, callbacks) -> dict:
        """Memo of pass-through chains for ``callbacks``: (state below, state,
        token type) -> the state after every pass-through reduction the token
        causes there (they replace the top state and leave the rest alone, so
        the result depends on these three only)."""
        owner, memo = self._chains
        if owner is not callbacks:
            memo = {}
            self._chains = (callbacks, memo)
        return memo

    def lexer(self, index: int) -> Lexer:
        lexer = self._lexers[index]
        if lexer is None:
            order, unless = self._lexer_specs[index]
            key = (order, unless)
            lexer = self._compiled.get(key)
            if lexer is None:
                names = self._names
                retype = {
                    names[regex]: {self._literal(names[s]): names[s] for s in strings} for regex, strings in unless
                }
                lexer = Lexer(tuple(names[i] for i in order), self._patterns, self._flags, self.ignore, retype)
                self._compiled[key] = lexer
            self._lexers[index] = lexer
        return lexer

    def _literal(self, name: str) -> str:
        # An "unless" string terminal: its pattern is an escaped literal.
        return re.sub(r"\\(.)", r"\1", self._patterns[name])

    def bind(self, builder) -> tuple:
        """Per rule: the builder's bound method, or None for a pass-through rule."""
        callbacks = []
        for name in self.callback_names:
            if name is None:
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
        from . import _tables
    except ImportError:
        return None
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


def _feed_one(tables: Tables, callbacks, stack: list, values: list, token: Token, kind: str) -> bool:
    """Shift ``token`` (after its reductions); False when the table has no action."""
    actions = tables.actions
    origins = tables.origins
    sizes = tables.sizes
    while True:
        act = actions[stack[-1]].get(kind)
        if act is None:
            return False
        if act >= 0:
            stack.append(act)
            values.append(token)
            return True
        rule = ~act
        callback = callbacks[rule]
        if callback is None:
            stack[-1] = actions[stack[-2]][origins[rule]]
            continue
        size = sizes[rule]
        if size:
            children = values[-size:]
            del values[-size:]
            del stack[-size:]
        else:
            children = []
        values.append(callback(children))
        stack.append(actions[stack[-1]][origins[rule]])


def _feed_end(tables: Tables, callbacks, stack: list, values: list):
    """Reduce at the end of input; (True, unit) on accept, (False, None) on an error."""
    actions = tables.actions
    origins = tables.origins
    sizes = tables.sizes
    end_state = tables.end_state
    while True:
        act = actions[stack[-1]].get(END)
        if act is None:
            return False, None
        if act >= 0:
            raise AssertionError("the end of input is never shifted")
        rule = ~act
        callback = callbacks[rule]
        if callback is None:
            stack[-1] = actions[stack[-2]][origins[rule]]
        else:
            size = sizes[rule]
            if size:
                children = values[-size:]
                del values[-size:]
                del stack[-size:]
            else:
                children = []
            values.append(callback(children))
            stack.append(actions[stack[-1]][origins[rule]])
        if stack[-1] == end_state:
            return True, values[-1]


def run(tables: Tables, callbacks, text: str, session):
    """Lex and parse ``text``; returns the start symbol's value.

    ``session`` supplies the keyword table (``table``), the limits
    (``max_nesting``, ``max_tokens``), the reports that end the parse
    (``too_deep``, ``too_many_tokens``: they raise), ``reserved_word``,
    ``bad_character`` and the recovery: ``unexpected(token, kind, expected,
    states, stack, values)`` (True: feed the token after all), and
    ``skipping``/``skip_ends_before`` while it skips tokens.
    Raises :class:`GiveUp` where lark's recovery would have given up.
    """
    start_lexer = tables.lexer(tables.state_lexers[tables.start_state])
    if tables.single_lexer and start_lexer is tables.lexer(tables.root_lexer):
        return _run_one_lexer(tables, callbacks, text, session, start_lexer)
    actions = tables.actions
    origins = tables.origins
    sizes = tables.sizes
    ignore = tables.ignore
    state_lexers = tables.state_lexers
    words = session.table
    max_nesting = session.max_nesting
    max_tokens = session.max_tokens
    opens = ("LPAREN", "LSQB", "LBRACE")
    closes = ("RPAREN", "RSQB", "RBRACE")
    single = tables.single_lexer
    lexer_index = state_lexers[tables.start_state]
    lexer = tables.lexer(lexer_index)
    match = lexer.match
    unless = lexer.unless

    stack = [tables.start_state]
    values: list = []
    pos = 0
    end = len(text)
    depth = 0
    count = 0
    skipping = False
    last = None  # the token $END takes its position from (lark's rule)
    last_lexed = None
    end_errors = 0

    while pos < end:
        if not single and state_lexers[stack[-1]] != lexer_index:
            lexer_index = state_lexers[stack[-1]]
            lexer = tables.lexer(lexer_index)
            match = lexer.match
            unless = lexer.unless
        m = match(text, pos)
        if m is None:
            root = tables.lexer(tables.root_lexer)
            found = None
            probe = pos
            while probe < end:
                r = root.match(text, probe)
                if r is None:
                    break
                if r.lastgroup not in ignore:
                    found = r
                    break
                probe = r.end()
            if found is None:
                session.bad_character(pos, text[pos])
                pos += 1
                last = last_lexed
                continue
            # A terminal this state's lexer lacks: lark reports the root lexer's token as is.
            token = Token(found.lastgroup, found.group(), found.start(), found.end())
            pos = found.end()
            last_lexed = token
            if session.unexpected(token, token.type, set(lexer.allowed), actions, stack, values):
                if not _feed_one(tables, callbacks, stack, values, token, token.type):
                    raise GiveUp("UnexpectedToken")
            skipping = session.skipping
            last = last_lexed
            continue
        kind = m.lastgroup
        if kind in ignore:
            pos = m.end()
            continue
        value = m.group()
        start = pos
        pos = m.end()
        if unless and kind in unless:
            kind = unless[kind].get(value, kind)
        if kind == "IDENTIFIER":
            word = words.get(value)
            if word is not None:
                if word is RESERVED:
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
        token = Token(kind, value, start, pos)
        last_lexed = token
        if skipping:
            if not session.skip_ends_before(kind, actions[stack[-1]]):
                skipping = session.skipping
                continue
            skipping = session.skipping
        last = token

        # -- feed the token: reduce as the table says, then shift
        state = stack[-1]
        while True:
            act = actions[state].get(kind)
            if act is None:
                if session.unexpected(token, kind, _expected(actions[state]), actions, stack, values):
                    if not _feed_one(tables, callbacks, stack, values, token, kind):
                        raise GiveUp("UnexpectedToken")
                skipping = session.skipping
                last = last_lexed
                break
            if act >= 0:
                stack.append(act)
                values.append(token)
                break
            rule = ~act
            callback = callbacks[rule]
            if callback is None:  # a pass-through ?rule: the value stays, the state changes
                state = stack[-1] = actions[stack[-2]][origins[rule]]
                continue
            size = sizes[rule]
            if size:
                children = values[-size:]
                del values[-size:]
                del stack[-size:]
            else:
                children = []
            values.append(callback(children))
            state = actions[stack[-1]][origins[rule]]
            stack.append(state)

    # -- the end of input
    while True:
        accepted, unit = _feed_end(tables, callbacks, stack, values)
        if accepted:
            return unit
        if end_errors:
            raise GiveUp("UnexpectedToken")  # lark stops at a second error at the end
        end_errors += 1
        if last is not None:
            end_token = Token(END, "", last.start_pos, last.end_pos)
        else:
            end_token = Token(END, "", 0, 0)
        session.unexpected(end_token, END, _expected(actions[stack[-1]]), actions, stack, values)
        last = last_lexed


def _run_one_lexer(tables: Tables, callbacks, text: str, session, lexer: Lexer):
    """:func:`run` for tables whose every state has the root lexer: the tokens
    do not depend on the parser state, so the text is scanned with one
    ``finditer``.  Step for step what :func:`run`'s general loop does (a
    character no terminal matches is a bad character: the root lexer, tried
    next there, is this lexer)."""
    actions = tables.actions
    origins = tables.origins
    sizes = tables.sizes
    ignore = tables.ignore
    words = session.table
    max_nesting = session.max_nesting
    max_tokens = session.max_tokens
    unless = lexer.unless
    opens = ("LPAREN", "LSQB", "LBRACE")
    closes = ("RPAREN", "RSQB", "RBRACE")
    bad = BAD_CHARACTER
    identifier = "IDENTIFIER"
    chains = tables.chains(callbacks)

    stack = [tables.start_state]
    values: list = []
    append_value = values.append
    append_state = stack.append
    depth = 0
    count = 0
    skipping = False
    last = None  # the token $END takes its position from (lark's rule)
    last_lexed = None
    end_errors = 0

    for m in lexer.scan(text):
        kind = m.lastgroup
        if kind in ignore:
            continue
        if kind == bad:
            start = m.start()
            session.bad_character(start, text[start])
            last = last_lexed
            continue
        value = m.group()
        start, pos = m.span()
        if unless and kind in unless:
            kind = unless[kind].get(value, kind)
        if kind == identifier:
            word = words.get(value)
            if word is not None:
                if word is RESERVED:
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
        token = Token(kind, value, start, pos)
        last_lexed = token
        if skipping:
            if not session.skip_ends_before(kind, actions[stack[-1]]):
                skipping = session.skipping
                continue
            skipping = session.skipping
        last = token

        # -- feed the token: reduce as the table says, then shift
        state = stack[-1]
        while True:
            act = actions[state].get(kind)
            if act is None:
                if session.unexpected(token, kind, _expected(actions[state]), actions, stack, values):
                    if not _feed_one(tables, callbacks, stack, values, token, kind):
                        raise GiveUp("UnexpectedToken")
                skipping = session.skipping
                last = last_lexed
                break
            if act >= 0:
                append_state(act)
                append_value(token)
                break
            rule = ~act
            callback = callbacks[rule]
            if callback is None:  # pass-through ?rules: the value stays, the top state changes
                below = stack[-2]
                key = (below, state, kind)
                target = chains.get(key)
                if target is None:
                    below_actions = actions[below]
                    target = below_actions[origins[rule]]
                    while True:
                        follow = actions[target].get(kind)
                        if follow is None or follow >= 0 or callbacks[~follow] is not None:
                            break
                        target = below_actions[origins[~follow]]
                    chains[key] = target
                state = stack[-1] = target
                continue
            size = sizes[rule]
            if size == 1:  # the value and the top state are replaced in place
                values[-1] = callback([values[-1]])
                state = stack[-1] = actions[stack[-2]][origins[rule]]
                continue
            if size:
                children = values[-size:]
                del values[-size:]
                del stack[-size:]
            else:
                children = []
            append_value(callback(children))
            state = actions[stack[-1]][origins[rule]]
            append_state(state)

    # -- the end of input
    while True:
        accepted, unit = _feed_end(tables, callbacks, stack, values)
        if accepted:
            return unit
        if end_errors:
            raise GiveUp("UnexpectedToken")  # lark stops at a second error at the end
        end_errors += 1
        if last is not None:
            end_token = Token(END, "", last.start_pos, last.end_pos)
        else:
            end_token = Token(END, "", 0, 0)
        session.unexpected(end_token, END, _expected(actions[stack[-1]]), actions, stack, values)
        last = last_lexed
