"""Evaluation of ``#if`` / ``#elif`` (and ``#line``) integer expressions.

GLSL 1.10 §3.3: "Expressions following #if and #elif are restricted to
expressions operating on literal integer constants, plus identifiers
consumed by the defined operator."  The operators, by precedence, are
``defined``, unary ``+ - ~ !``, ``* / %``, ``+ -``, ``<< >>``,
``< > <= >=``, ``== !=``, ``&``, ``^``, ``|``, ``&&``, ``||``; "the
semantics of applying operators in the preprocessor match those standard in
the C++ preprocessor".  Arithmetic is on 64-bit signed integers (as C's
``intmax_t``); ``&&`` and ``||`` short-circuit, so ``0 && (1/0)`` is fine.

Identifiers left after macro expansion evaluate to 0 on desktop GLSL (as in
C); GLSL ES forbids them ("undefined macro in expression").
"""

from __future__ import annotations

import re

from .pp_lexer import Tok

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Callable

_INT = re.compile(r"(?:0[xX]([0-9a-fA-F]+)|(0[0-7]*)|([1-9][0-9]*))[uU]?\Z")

_BINARY_PRECEDENCE = {
    "||": 1,
    "&&": 2,
    "|": 3,
    "^": 4,
    "&": 5,
    "==": 6,
    "!=": 6,
    "<": 7,
    ">": 7,
    "<=": 7,
    ">=": 7,
    "<<": 8,
    ">>": 8,
    "+": 9,
    "-": 9,
    "*": 10,
    "/": 10,
    "%": 10,
}

_MASK = (1 << 64) - 1


def _wrap(value: int) -> int:
    value &= _MASK
    return value - (1 << 64) if value >> 63 else value


def parse_int(text: str) -> int | None:
    """Value of an integer literal (decimal, octal, hex), or None."""
    m = _INT.match(text)
    if m is None:
        return None
    if m.group(1) is not None:
        return int(m.group(1), 16)
    if m.group(2) is not None:
        return int(m.group(2), 8)
    return int(m.group(3))


class ExprError(Exception):
    """A malformed expression; ``token`` is where (None: at the end)."""

    def __init__(self, code: str, message: str, token: Tok | None):
        super().__init__(message)
        self.code = code
        self.message = message
        self.token = token


class _Evaluator:
    def __init__(self, tokens: list[Tok], *, es: bool, max_depth: int, on_undefined: Callable[[Tok], None]):
        self.tokens = tokens
        self.i = 0
        self.es = es
        self.max_depth = max_depth
        self.depth = 0
        self.on_undefined = on_undefined

    def peek(self) -> Tok | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def fail(self, message: str, code: str = "P033") -> ExprError:
        return ExprError(code, message, self.peek())

    # ``live`` is False inside the unevaluated side of && / ||: errors that
    # depend on values (division by zero, undefined names in ES) are not
    # reported there.
    def binary(self, min_prec: int, live: bool) -> int:
        self.depth += 1
        try:
            return self._binary(min_prec, live)
        finally:
            self.depth -= 1

    def _binary(self, min_prec: int, live: bool) -> int:
        left = self.unary(live)
        while True:
            tok = self.peek()
            if tok is None or tok.kind != "op":
                return left
            prec = _BINARY_PRECEDENCE.get(tok.text)
            if prec is None or prec < min_prec:
                return left
            self.i += 1
            op = tok.text
            if op == "&&":
                right = self.binary(prec + 1, live and left != 0)
                left = int(left != 0 and right != 0)
            elif op == "||":
                right = self.binary(prec + 1, live and left == 0)
                left = int(left != 0 or right != 0)
            else:
                right = self.binary(prec + 1, live)
                left = self.apply(op, left, right, tok, live)

    def apply(self, op: str, a: int, b: int, tok: Tok, live: bool) -> int:
        if op in ("/", "%"):
            if b == 0:
                if live:
                    raise ExprError("P034", "division by zero in preprocessor expression" if op == "/" else "modulus by zero in preprocessor expression", tok)
                return 0
            q = abs(a) // abs(b)
            if (a < 0) != (b < 0):
                q = -q
            return _wrap(q) if op == "/" else _wrap(a - q * b)
        if op == "+":
            return _wrap(a + b)
        if op == "-":
            return _wrap(a - b)
        if op == "*":
            return _wrap(a * b)
        if op == "<<":
            if b < 0:
                return self.apply(">>", a, -b, tok, live)
            return 0 if b >= 64 else _wrap(a << b)
        if op == ">>":
            if b < 0:
                return self.apply("<<", a, -b, tok, live)
            return (-1 if a < 0 else 0) if b >= 64 else a >> b
        if op == "<":
            return int(a < b)
        if op == ">":
            return int(a > b)
        if op == "<=":
            return int(a <= b)
        if op == ">=":
            return int(a >= b)
        if op == "==":
            return int(a == b)
        if op == "!=":
            return int(a != b)
        if op == "&":
            return a & b
        if op == "^":
            return a ^ b
        return a | b

    def unary(self, live: bool) -> int:
        self.depth += 1
        if self.depth > self.max_depth:
            raise ExprError("P073", f"preprocessor expression nests deeper than {self.max_depth}", self.peek())
        try:
            tok = self.peek()
            if tok is None:
                raise self.fail("expected a value at the end of the expression")
            if tok.kind == "op" and tok.text in ("+", "-", "~", "!"):
                self.i += 1
                value = self.unary(live)
                if tok.text == "-":
                    return _wrap(-value)
                if tok.text == "~":
                    return ~value
                if tok.text == "!":
                    return int(value == 0)
                return value
            if tok.kind == "op" and tok.text == "(":
                self.i += 1
                value = self.binary(1, live)
                close = self.peek()
                if close is None or close.text != ")":
                    raise self.fail("expected `)` in preprocessor expression")
                self.i += 1
                return value
            if tok.kind == "num":
                value = parse_int(tok.text)
                if value is None:
                    raise self.fail(f"`{tok.text}` is not an integer constant")
                if value > 0xFFFFFFFF:
                    # the literal rules of the language hold here too (GLSL 4.60
                    # §4.1.3: a literal integer "whose bit pattern cannot fit in
                    # 32 bits" is an error; glslang: "numeric literal too big")
                    raise self.fail(f"integer literal `{tok.text[:40]}` does not fit in 32 bits", "P037")
                self.i += 1
                return _wrap(value)
            if tok.kind == "id":
                self.i += 1
                if live:
                    self.on_undefined(tok)
                return 0
            raise self.fail(f"unexpected `{tok.text}` in preprocessor expression")
        finally:
            self.depth -= 1


def evaluate(tokens: list[Tok], *, es: bool, max_depth: int, on_undefined: Callable[[Tok], None]) -> int:
    """Value of a fully macro-expanded expression; raises :class:`ExprError`.

    ``on_undefined`` is called for each identifier that is evaluated (it is
    an error in GLSL ES, 0 elsewhere).
    """
    if not tokens:
        raise ExprError("P036", "missing expression", None)
    ev = _Evaluator(tokens, es=es, max_depth=max_depth, on_undefined=on_undefined)
    value = ev.binary(1, True)
    if ev.peek() is not None:
        raise ev.fail(f"unexpected `{ev.peek().text}` after the expression")
    return value
