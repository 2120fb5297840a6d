"""The GLSL parser: preprocessed text -> :class:`~glslx.ast.nodes.TranslationUnit`.

Lark's LALR(1) parser with the contextual lexer builds the AST during parsing
(the ``transformer=`` of the LALR parser: :class:`AstBuilder`),
so no parse tree is made and nothing recurses.  A postlexer retypes words with
the version's keyword table, counts tokens and bracket nesting, and skips
tokens while recovering from a syntax error.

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

import hashlib
import os
import re
import threading
from dataclasses import dataclass, field
from pathlib import Path

import lark
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken
from lark.parsers.lalr_analysis import Reduce
from operator import itemgetter

from ..ast.printer import PRECEDENCE as _BINARY_PRECEDENCE
from ..ast.nodes import (
    ArraySpecifier, Assignment, BinaryOp, BoolLiteral, BreakStatement, Call, CaseLabel, CompoundStatement,
    ConditionDeclaration, Conditional, Constructor, ContinueStatement, Declarator, DeclarationStatement,
    DiscardStatement, DoWhileStatement, EmptyStatement, ExpressionStatement, FieldAccess, FloatLiteral,
    ForStatement, FullySpecifiedType, FunctionDefinition, FunctionPrototype, Identifier, IfStatement, Index,
    InitializerList, IntLiteral, InterfaceBlock, LayoutItem, LayoutQualifier, MethodCall, Node, Parameter,
    PostfixOp, PrecisionDeclaration, Qualifier, QualifierDeclaration, ReturnStatement, Sequence, StructMember,
    StructSpecifier, SwitchStatement, TranslationUnit, TypeSpecifier, UnaryOp, VariableDeclaration,
    WhileStatement,
)
from ..diagnostics import Diagnostic, DiagnosticSink
from ..resources import grammar_path
from ..source import SourceFile, Span
from ..version import Version
from .keywords import RESERVED, keyword_table
from .preprocessed import Piece, Preprocessed

MAX_NESTING = 256
_first_child = itemgetter(0)
MAX_TOKENS = 2_000_000
MAX_SYNTAX_ERRORS = 50

CODES: dict[str, tuple[str, str]] = {
    "S001": ("syntax-error", "a token that the grammar does not allow here"),
    "S002": ("invalid-character", "characters that do not form a GLSL token"),
    "S003": ("reserved-word", "a word the language version reserves for future use"),
    "S004": ("literal-suffix-unsupported", "a literal suffix (`u`, `f`, `lf`) the language version lacks"),
    "S005": ("invalid-octal-literal", "an octal integer literal with the digit 8 or 9"),
    "S006": ("too-many-syntax-errors", "parsing stopped after too many syntax errors"),
}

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


@dataclass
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
    if token.type == "$END":
        return "end of input"
    text = str(token)
    if token.type == "IDENTIFIER":
        return f"identifier `{text}`"
    if token.type in ("INTCONSTANT", "FLOATCONSTANT"):
        return f"number `{text}`"
    return f"`{text}`"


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
    """Per-parse state shared by the postlexer, the error handler and the builder."""

    def __init__(self, pp: Preprocessed, sink: DiagnosticSink, table: dict[str, str]):
        self.pp = pp
        self.sink = sink
        self.table = table
        self.depth = 0
        self.tokens = 0
        self.syntax_errors = 0
        self.skipping = False
        self.skip_depth = 0
        self.parser_state = None
        self.last_bad_char: Diagnostic | None = None
        self.bad_chars = ""


class _PostLexer:
    """Retypes words, enforces the limits, and drops tokens while recovering."""

    def __init__(self, terminals: tuple[str, ...]):
        # Every terminal in every state: words are retyped here, and C wants maximal munch.
        self.always_accept = terminals
        self.session: _Session | None = None

    def process(self, stream):
        session = self.session
        table = session.table
        sink = session.sink
        for token in stream:
            kind = token.type
            if kind == "IDENTIFIER":
                word = table.get(token.value)
                if word is not None:
                    if word is RESERVED:
                        sink.error("S003", session.pp.span(token.start_pos, token.end_pos),
                                   f"`{token.value}` is a reserved word in GLSL {session.pp.version}")
                    else:
                        token.type = word
            elif kind in _OPEN:
                session.depth += 1
                if session.depth > MAX_NESTING:
                    sink.error("X004", session.pp.span(token.start_pos, token.end_pos),
                               f"brackets nest deeper than {MAX_NESTING} levels")
                    raise _Abort
            elif kind in _CLOSE:
                if session.depth:
                    session.depth -= 1
            session.tokens += 1
            if session.tokens > MAX_TOKENS:
                sink.error("X006", session.pp.span(token.start_pos, token.end_pos),
                           f"the source has more than {MAX_TOKENS} tokens")
                raise _Abort
            if session.skipping and not self._skip_ends_before(session, token):
                continue
            yield token

    @staticmethod
    def _skip_ends_before(session: _Session, token) -> bool:
        """While skipping: True when ``token`` should reach the parser."""
        kind = token.type
        if kind == "LBRACE":
            session.skip_depth += 1
        elif kind == "RBRACE":
            if session.skip_depth == 0:
                session.skipping = False
                # The `}` closes the block we resynchronised in, if there is one.
                state = session.parser_state
                return "RBRACE" in state.parse_conf.states[state.position]
            session.skip_depth -= 1
            if session.skip_depth == 0:
                session.skipping = False
        elif kind == "SEMICOLON" and session.skip_depth == 0:
            session.skipping = False
        return False


# -- building the AST during parsing ---------------------------------------------


class _NameIndex:
    """``IDENTIFIER [e] [e] ...`` before the parser knows whether it is a type or an index."""

    __slots__ = ("name", "name_span", "first_bracket", "sizes")

    def __init__(self, name: str, name_span: Span, first_bracket: Span):
        self.name = name
        self.name_span = name_span
        self.first_bracket = first_bracket
        self.sizes: list[tuple[object, Span]] = []  # (expression, span of its `]`)


def _join(first: Span, last: Span) -> Span:
    end = last.end if last.end >= first.start else first.start
    return Span(first.start, end, first.expansion or last.expansion)


class AstBuilder:
    """LALR callbacks: one method per grammar rule or alias, children in, node out."""

    def __init__(self):
        self.pp: Preprocessed | None = None
        self.sink: DiagnosticSink | None = None
        self.version = Version(110)
        self._paren_sequences: set[int] = set()
        self._span = self._identity_span

    def begin(self, pp: Preprocessed, sink: DiagnosticSink) -> None:
        self.pp = pp
        self.sink = sink
        self.version = pp.version
        self._paren_sequences = set()
        pieces = pp.pieces
        identity = len(pieces) == 1 and pieces[0].expansion is None and pieces[0].out_start == pieces[0].orig_start == 0
        self._span = self._identity_span if identity else pp.span

    def end(self) -> None:
        self.pp = None
        self.sink = None
        self._paren_sequences = set()

    @staticmethod
    def _identity_span(start: int, end: int) -> Span:
        return Span(start, end)

    def _tok(self, token) -> Span:
        return self._span(token.start_pos, token.end_pos)

    def _from(self, first, last) -> Span:
        """Span from the first to the last child (tokens or nodes)."""
        a = first.span if isinstance(first, Node) else self._tok(first)
        b = last.span if isinstance(last, Node) else self._tok(last)
        return _join(a, b)

    # -- lists
    @staticmethod
    def list_first(c):
        return [c[0]]

    @staticmethod
    def list_append(c):
        items = c[0]
        items.append(c[-1])
        return items

    def nothing(self, c):
        return None

    def translation_unit(self, c):
        return TranslationUnit(c[0] if c else [], Span(0, len(self.pp.source.text)))

    # -- declarations
    def function_definition(self, c):
        return FunctionDefinition(c[0], c[1], _join(c[0].span, c[1].span))

    def function_declaration(self, c):
        prototype = c[0]
        prototype.span = _join(prototype.span, self._tok(c[1]))
        return prototype

    def variable_declaration(self, c):
        declaration = c[0]
        declaration.span = _join(declaration.span, self._tok(c[1]))
        return declaration

    def declaration_with_declarator(self, c):
        return VariableDeclaration(c[0], [c[1]], _join(c[0].span, c[1].span))

    def declaration_without_declarator(self, c):
        return VariableDeclaration(c[0], [], c[0].span)

    def add_declarator(self, c):
        declaration = c[0]
        declaration.declarators.append(c[2])
        declaration.span = _join(declaration.span, c[2].span)
        return declaration

    def precision_declaration(self, c):
        return PrecisionDeclaration(c[1].value, c[2], self._from(c[0], c[3]))

    def interface_block(self, c):
        instance = c[5].value if len(c) >= 7 else None
        array = c[6] if len(c) == 8 else None
        return InterfaceBlock(c[0], c[1].value, c[3], instance, array, self._from(c[0][0], c[-1]))

    def qualifier_declaration(self, c):
        names = c[1] if len(c) == 3 else []
        return QualifierDeclaration(c[0], names, self._from(c[0][0], c[-1]))

    def identifier_list_first(self, c):
        return [Identifier(c[0].value, self._tok(c[0]))]

    def identifier_list_append(self, c):
        c[0].append(Identifier(c[2].value, self._tok(c[2])))
        return c[0]

    def function_prototype(self, c):
        parameters = c[3] if len(c) == 5 else []
        void = False
        if len(parameters) == 1:
            only = parameters[0]
            spec = only.type.specifier
            if (only.name is None and not only.type.qualifiers and spec.name == "void"
                    and spec.array is None and spec.struct is None):
                parameters, void = [], True
        return FunctionPrototype(c[0], c[1].value, parameters, void, self._tok(c[1]), self._from(c[0], c[-1]))

    def parameter(self, c):
        name = c[1].value if len(c) >= 2 else None
        array = c[2] if len(c) == 3 else None
        return Parameter(c[0], name, array, self._from(c[0], c[-1]))

    def declarator(self, c):
        name_span = self._tok(c[0])
        n = len(c)
        array = c[1] if n in (2, 4) else None
        initializer = c[-1] if n >= 3 else None
        return Declarator(c[0].value, array, initializer, name_span, _join(name_span, c[-1].span if n > 1 else name_span))

    def initializer_list(self, c):
        return InitializerList(c[1], self._from(c[0], c[-1]))

    # -- types and qualifiers
    def fully_specified_type(self, c):
        if len(c) == 1:
            return FullySpecifiedType([], c[0], c[0].span)
        return FullySpecifiedType(c[0], c[1], _join(c[0][0].span, c[1].span))

    bare_type = fully_specified_type

    def qualifier(self, c):
        return Qualifier(c[0].value, self._tok(c[0]))

    def layout_qualifier(self, c):
        return LayoutQualifier(c[2], self._from(c[0], c[3]))

    def layout_item(self, c):
        value = c[2] if len(c) == 3 else None
        return LayoutItem(c[0].value, value, self._from(c[0], c[-1]))

    def keyword_type(self, c):
        array = c[1] if len(c) == 2 else None
        return TypeSpecifier(c[0].value, None, array, self._from(c[0], c[-1]))

    def struct_type(self, c):
        array = c[1] if len(c) == 2 else None
        return TypeSpecifier(c[0].name, c[0], array, _join(c[0].span, c[-1].span))

    def name_type(self, c):
        return TypeSpecifier(c[0].value, None, None, self._tok(c[0]))

    def name_array_type(self, c):
        first = c[0]
        if isinstance(first, _NameIndex):
            sizes = [size for size, _ in first.sizes]
            array_span = _join(first.first_bracket, first.sizes[-1][1])
            if len(c) == 2:
                sizes.extend(c[1].sizes)
                array_span = _join(array_span, c[1].span)
            array = ArraySpecifier(sizes, array_span)
            return TypeSpecifier(first.name, None, array, _join(first.name_span, array_span))
        sizes = [None]
        array_span = self._from(c[1], c[2])
        if len(c) == 4:
            sizes.extend(c[3].sizes)
            array_span = _join(array_span, c[3].span)
        array = ArraySpecifier(sizes, array_span)
        return TypeSpecifier(first.value, None, array, _join(self._tok(first), array_span))

    def name_index(self, c):
        head = c[0]
        if isinstance(head, _NameIndex):
            head.sizes.append((c[2], self._tok(c[3])))
            return head
        result = _NameIndex(head.value, self._tok(head), self._tok(c[1]))
        result.sizes.append((c[2], self._tok(c[3])))
        return result

    def name_index_expression(self, c):
        head = c[0]
        node = Identifier(head.name, head.name_span)
        for index, bracket in head.sizes:
            node = Index(node, index, _join(head.name_span, bracket))
        return node

    def array_first(self, c):
        size = c[1] if len(c) == 3 else None
        return ArraySpecifier([size], self._from(c[0], c[-1]))

    def array_append(self, c):
        array = c[0]
        array.sizes.append(c[2] if len(c) == 4 else None)
        array.span = _join(array.span, self._tok(c[-1]))
        return array

    def struct_specifier(self, c):
        if len(c) == 5:
            return StructSpecifier(c[1].value, c[3], self._from(c[0], c[4]))
        return StructSpecifier(None, c[2], self._from(c[0], c[3]))

    def struct_member(self, c):
        return StructMember(c[0], c[1], self._from(c[0], c[2]))

    # -- statements
    def compound_statement(self, c):
        statements = c[1] if len(c) == 3 else []
        return CompoundStatement(statements, self._from(c[0], c[-1]))

    def declaration_statement(self, c):
        return DeclarationStatement(c[0], c[0].span)

    def expression_statement(self, c):
        return ExpressionStatement(c[0], self._from(c[0], c[1]))

    def empty_statement(self, c):
        return EmptyStatement(self._tok(c[0]))

    def if_statement(self, c):
        return IfStatement(c[2], c[4], None, self._from(c[0], c[4]))

    def if_else_statement(self, c):
        return IfStatement(c[2], c[4], c[6], self._from(c[0], c[6]))

    def while_statement(self, c):
        return WhileStatement(c[2], c[4], self._from(c[0], c[4]))

    def for_statement(self, c):
        step = c[5] if len(c) == 8 else None
        return ForStatement(c[2], c[3], step, c[-1], self._from(c[0], c[-1]))

    def do_while_statement(self, c):
        return DoWhileStatement(c[1], c[4], self._from(c[0], c[6]))

    def switch_statement(self, c):
        statements = c[5] if len(c) == 7 else []
        return SwitchStatement(c[2], statements, self._from(c[0], c[-1]))

    def case_label(self, c):
        value = c[1] if len(c) == 3 else None
        return CaseLabel(value, self._from(c[0], c[-1]))

    def break_statement(self, c):
        return BreakStatement(self._from(c[0], c[1]))

    def continue_statement(self, c):
        return ContinueStatement(self._from(c[0], c[1]))

    def discard_statement(self, c):
        return DiscardStatement(self._from(c[0], c[1]))

    def return_statement(self, c):
        value = c[1] if len(c) == 3 else None
        return ReturnStatement(value, self._from(c[0], c[-1]))

    def condition_declaration(self, c):
        return ConditionDeclaration(c[0], c[1].value, c[3], self._tok(c[1]), _join(c[0].span, c[3].span))

    # -- expressions
    def sequence(self, c):
        left, right = c[0], c[2]
        if isinstance(left, Sequence) and id(left) not in self._paren_sequences:
            left.expressions.append(right)
            left.span = _join(left.span, right.span)
            return left
        return Sequence([left, right], _join(left.span, right.span))

    def assignment(self, c):
        return Assignment(c[1].value, c[0], c[2], _join(c[0].span, c[2].span))

    def conditional(self, c):
        return Conditional(c[0], c[2], c[4], _join(c[0].span, c[4].span))

    def operator_chain(self, c):
        head = c[0]
        if type(head) is list:
            head.append(c[1])
            head.append(c[2])
            return head
        return c

    def binary_op(self, c):
        """Operands and operators of a chain -> BinaryOp tree, by precedence (left-associative)."""
        items = c[0]
        operands = [items[0]]
        operators: list[str] = []
        strengths: list[int] = []
        for i in range(1, len(items), 2):
            op = items[i].value
            strength = _BINARY_PRECEDENCE[op]
            while strengths and strengths[-1] >= strength:
                right = operands.pop()
                left = operands.pop()
                strengths.pop()
                operands.append(BinaryOp(operators.pop(), left, right, _join(left.span, right.span)))
            operators.append(op)
            strengths.append(strength)
            operands.append(items[i + 1])
        while operators:
            right = operands.pop()
            left = operands.pop()
            operands.append(BinaryOp(operators.pop(), left, right, _join(left.span, right.span)))
        return operands[0]

    def unary_op(self, c):
        return UnaryOp(c[0].value, c[1], _join(self._tok(c[0]), c[1].span))

    def postfix_op(self, c):
        return PostfixOp(c[1].value, c[0], _join(c[0].span, self._tok(c[1])))

    def identifier(self, c):
        return Identifier(c[0].value, self._tok(c[0]))

    def index(self, c):
        return Index(c[0], c[2], _join(c[0].span, self._tok(c[3])))

    def field_access(self, c):
        return FieldAccess(c[0], c[2].value, _join(c[0].span, self._tok(c[2])))

    def method_call(self, c):
        arguments = c[4] if len(c) == 6 else []
        return MethodCall(c[0], c[2].value, arguments, _join(c[0].span, self._tok(c[-1])))

    def call(self, c):
        callee = Identifier(c[0].value, self._tok(c[0]))
        arguments = c[2] if len(c) == 4 else []
        return Call(callee, arguments, _join(callee.span, self._tok(c[-1])))

    def constructor(self, c):
        arguments = c[2] if len(c) == 4 else []
        return Constructor(c[0], arguments, _join(c[0].span, self._tok(c[-1])))

    def parenthesized(self, c):
        inner = c[1]
        inner.span = self._from(c[0], c[2])
        if isinstance(inner, Sequence):
            self._paren_sequences.add(id(inner))
        return inner

    def bool_literal(self, c):
        return BoolLiteral(c[0].value == "true", self._tok(c[0]))

    def int_literal(self, c):
        token = c[0]
        text = token.value
        span = self._tok(token)
        unsigned = text[-1] in "uU"
        digits = text[:-1] if unsigned else text
        version = self.version
        if unsigned and (version.number < 300 if version.is_es else version.number < 130):
            self.sink.error("S004", span, f"unsigned integer literals need GLSL 1.30 or ES 3.00, not {version}")
        if digits[:2] in ("0x", "0X"):
            value = int(digits[2:], 16)
        elif len(digits) > 1 and digits[0] == "0":
            if "8" in digits or "9" in digits:
                self.sink.error("S005", span, f"`{text}` is not an octal number (digits 8 and 9)")
                value = int(digits, 10)
            else:
                value = int(digits, 8)
        else:
            value = int(digits)
        return IntLiteral(value, unsigned, text, span)

    def float_literal(self, c):
        token = c[0]
        text = token.value
        span = self._tok(token)
        digits = text
        last = text[-1]
        if last in "fF":
            if text[-2:] in ("lf", "LF"):
                digits = text[:-2]
                version = self.version
                if version.is_es or version.number < 400:
                    self.sink.error("S004", span, f"the `lf` suffix needs GLSL 4.00, not {version}")
            else:
                digits = text[:-1]
                version = self.version
                if version.is_es and version.number < 300:
                    self.sink.error("S004", span, f"the `f` suffix needs GLSL ES 3.00, not {version}")
                elif version.is_desktop and version.number < 120:
                    # Drivers accept it in 1.10 (piglit relies on that), so only warn.
                    self.sink.warning("S004", span, f"the `f` suffix needs GLSL 1.20, not {version}")
        return FloatLiteral(float(digits), text, span)


def _grammar_terminals(text: str) -> tuple[str, ...]:
    names = set(re.findall(r"^([A-Z_][A-Z0-9_]*)(?:\.\d+)?\s*:", text, re.MULTILINE))
    for line in re.findall(r"^%declare(.*)$", text, re.MULTILINE):
        names.update(line.split())
    return tuple(sorted(names))


def _cache_file(grammar_text: str, strict: bool) -> str | bool:
    """A cache path under the user cache directory, or False when unusable."""
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    digest = hashlib.sha256(f"{grammar_text}{lark.__version__}{strict}".encode()).hexdigest()[:16]
    directory = Path(base) / "glslx"
    try:
        directory.mkdir(parents=True, exist_ok=True)
        probe = directory / f".probe-{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError:
        return False
    return str(directory / f"grammar-{digest}.lark-cache")


@dataclass
class _Parser:
    lark: lark.Lark
    postlexer: _PostLexer
    builder: AstBuilder


def build_parser(strict: bool = False) -> _Parser:
    """Build the lark parser (cached on disk unless ``strict``).

    ``strict=True`` makes lark reject any shift/reduce or reduce/reduce
    conflict (lark >= 1.2); the grammar has none.
    """
    path = grammar_path()
    text = path.read_text(encoding="utf-8")
    postlexer = _PostLexer(_grammar_terminals(text))
    builder = AstBuilder()
    options = dict(
        parser="lalr",
        lexer="contextual",
        start="translation_unit",
        transformer=builder,
        postlex=postlexer,
        maybe_placeholders=False,
    )
    if strict:
        instance = lark.Lark(text, strict=True, **options)
    else:
        cache = _cache_file(text, strict)
        try:
            instance = lark.Lark(text, cache=cache, **options)
        except (OSError, EOFError, ValueError):
            instance = lark.Lark(text, **options)
    _speed_up_callbacks(instance)
    return _Parser(instance, postlexer, builder)


def _speed_up_callbacks(instance: lark.Lark) -> None:
    """Key lark's callback table by the parse table's own rule objects (a dict
    hit on identity skips ``Rule.__eq__``), and pass single-child ``?`` rules
    through with a C-level ``itemgetter(0)``."""
    try:
        inner = instance.parser.parser.parser
        callbacks = inner.callbacks
        rules = {arg for actions in inner.parse_table.states.values() for action, arg in actions.values()
                 if action is Reduce}
    except AttributeError:  # another lark layout: keep lark's own table
        return
    faster = {}
    for rule in rules:
        if rule.options.expand1 and len(rule.expansion) == 1 and not rule.alias:
            faster[rule] = _first_child
        else:
            faster[rule] = callbacks[rule]
    inner.callbacks = faster


_PARSER: _Parser | None = None
_LOCK = threading.Lock()


def _shared_parser() -> _Parser:
    global _PARSER
    if _PARSER is None:
        _PARSER = build_parser()
    return _PARSER


def _sync_states(parser_state) -> None:
    """Pop the LALR stack back to where a declaration or statement may start."""
    states = parser_state.parse_conf.states
    stack = parser_state.state_stack
    values = parser_state.value_stack
    index = len(stack) - 1
    while index > 0:
        actions = states[stack[index]]
        if "BUILTIN_TYPE" in actions and ("RBRACE" in actions or "$END" in actions):
            break
        index -= 1
    del stack[index + 1 :]
    del values[index:]


def _pop_to_end(parser_state) -> None:
    """Pop the LALR stack back to a state that accepts the end of input."""
    states = parser_state.parse_conf.states
    stack = parser_state.state_stack
    values = parser_state.value_stack
    index = len(stack) - 1
    while index > 0 and "$END" not in states[stack[index]]:
        index -= 1
    del stack[index + 1 :]
    del values[index:]


def _make_error_handler(session: _Session):
    pp = session.pp
    sink = session.sink

    def on_error(error: UnexpectedInput) -> bool:
        if isinstance(error, UnexpectedCharacters):
            position = error.pos_in_stream
            span = pp.span(position, position + 1)
            previous = session.last_bad_char
            if previous is not None and sink.items and sink.items[-1] is previous and previous.span.end == span.start:
                previous.span = previous.span.join(span)
                session.bad_chars += error.char
                previous.message = f"`{session.bad_chars}` is not part of any GLSL token"
                return True
            session.bad_chars = error.char
            session.last_bad_char = sink.error("S002", span, f"`{error.char}` is not part of any GLSL token")
            return True
        if not isinstance(error, UnexpectedToken):
            return False
        token = error.token
        session.syntax_errors += 1
        if session.syntax_errors > MAX_SYNTAX_ERRORS:
            sink.error("S006", pp.span(token.start_pos, token.end_pos),
                       f"too many syntax errors; stopped after {MAX_SYNTAX_ERRORS}")
            raise _Abort
        if token.type == "$END":
            end = len(pp.text)
            sink.error("S001", pp.span(max(0, end - 1), end) if end else Span(0, 0),
                       f"unexpected end of input; expected {_expected_text(error.expected)}")
            state = error.interactive_parser.parser_state
            _pop_to_end(state)
            return True
        sink.error("S001", pp.span(token.start_pos, token.end_pos),
                   f"unexpected {_user_token(token)}; expected {_expected_text(error.expected)}")
        interactive = error.interactive_parser
        state = interactive.parser_state
        session.parser_state = state
        _sync_states(state)
        kind = token.type
        if kind == "SEMICOLON":
            return True
        if kind == "RBRACE":
            if "RBRACE" in state.parse_conf.states[state.position]:
                interactive.feed_token(token)
            return True
        session.skipping = True
        session.skip_depth = 1 if kind == "LBRACE" else 0
        return True

    return on_error


def parse(pp: Preprocessed) -> ParseResult:
    """Parse preprocessed text; never raises on any input."""
    sink = DiagnosticSink(pp.source, limit=10_000)
    extensions = frozenset(e.name for e in pp.extensions if e.behavior != "disable")
    session = _Session(pp, sink, keyword_table(pp.version, extensions))
    with _LOCK:
        parser = _shared_parser()
        parser.postlexer.session = session
        parser.builder.begin(pp, sink)
        try:
            unit = parser.lark.parse(pp.text, on_error=_make_error_handler(session))
        except _Abort:
            unit = None
        except UnexpectedInput as error:  # recovery gave up (end of input)
            if not sink.has_errors:
                sink.error("S001", Span(0, 0), f"syntax error: {error.__class__.__name__}")
            unit = None
        finally:
            parser.postlexer.session = None
            parser.builder.end()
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
