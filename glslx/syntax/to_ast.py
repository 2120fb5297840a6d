"""The AST builder: the LALR callbacks that turn a rule's children into a node.

One method per grammar rule or alias of ``grammar/glsl.lark``: children in
(tokens and already built nodes), node out.  A token is the tuple
:data:`glslx.syntax.lalr_runtime.Token`, ``(type, value, start, end)``:
``token[1]`` is its text, ``token[2]`` and ``token[3]`` its offsets in the
lexed text (the reference parser hands lark's tokens over in that form).
"""

from __future__ import annotations

from ..ast.nodes import (
    ArraySpecifier,
    Assignment,
    BinaryOp,
    BoolLiteral,
    BreakStatement,
    Call,
    CaseLabel,
    CompoundStatement,
    Conditional,
    ConditionDeclaration,
    Constructor,
    ContinueStatement,
    DeclarationStatement,
    Declarator,
    DiscardStatement,
    DoWhileStatement,
    EmptyStatement,
    ExpressionStatement,
    FieldAccess,
    FloatLiteral,
    ForStatement,
    FullySpecifiedType,
    FunctionDefinition,
    FunctionPrototype,
    Identifier,
    IfStatement,
    Index,
    InitializerList,
    InterfaceBlock,
    IntLiteral,
    LayoutItem,
    LayoutQualifier,
    MethodCall,
    Node,
    Parameter,
    PostfixOp,
    PrecisionDeclaration,
    Qualifier,
    QualifierDeclaration,
    ReturnStatement,
    Sequence,
    StructMember,
    StructSpecifier,
    SwitchStatement,
    TranslationUnit,
    TypeSpecifier,
    UnaryOp,
    VariableDeclaration,
    WhileStatement,
)
from ..diagnostics import DiagnosticSink
from ..source import Span
from ..version import Version
from .pp_extensions import enabled_extensions
from .preprocessed import Preprocessed

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Any, Callable

# glslx.ast.printer.PRECEDENCE, imported on the first parse (the printer is not
# needed to check a file).
_BINARY_PRECEDENCE: dict[str, int] = {}

# -- building the AST during parsing ---------------------------------------------


_INT_LITERAL_MAX = 0xFFFFFFFF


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


def _identity_tok(token) -> Span:
    """The span of a token when output offsets are original offsets."""
    return Span(token[2], token[3])


def _identity_from(first, last) -> Span:
    """``_join`` of the spans of the first and the last child (tokens or
    nodes) when output offsets are original offsets."""
    if isinstance(first, Node):
        span = first.span
        start = span.start
        expansion = span.expansion
    else:
        start = first[2]
        expansion = None
    if isinstance(last, Node):
        span = last.span
        end = span.end
        expansion = expansion or span.expansion
    else:
        end = last[3]
    return Span(start, end if end >= start else start, expansion)


class AstBuilder:
    """LALR callbacks: one method per grammar rule or alias, children in, node out."""

    def __init__(self) -> None:
        self.pp: Preprocessed | None = None
        self.sink: DiagnosticSink | None = None
        self.version = Version(110)
        self._paren_sequences: set[int] = set()
        self._span: Callable[[int, int], Span] = self._identity_span
        self._tok: Callable[[Any], Span] = _identity_tok
        self._from: Callable[[Any, Any], Span] = _identity_from

    def begin(self, pp: Preprocessed, sink: DiagnosticSink) -> None:
        if not _BINARY_PRECEDENCE:
            from ..ast.printer import PRECEDENCE

            _BINARY_PRECEDENCE.update(PRECEDENCE)
        self.pp = pp
        self.sink = sink
        self.version = pp.version
        # GL_EXT_gpu_shader4 §3.6: "unsigned integer constants ... a u or U
        # suffix"; the checker reports their use under `warn` (E400).
        self.unsigned_literals = "GL_EXT_gpu_shader4" in enabled_extensions(pp.extensions, pp.version)
        self._paren_sequences = set()
        pieces = pp.pieces
        identity = len(pieces) == 1 and pieces[0].expansion is None and pieces[0].out_start == pieces[0].orig_start == 0
        # The span helpers are chosen once per parse (instance attributes
        # shadowing the general methods): a file whose output is its text
        # unchanged needs no offset mapping.
        if identity:
            self._span = self._identity_span
            self._tok = _identity_tok
            self._from = _identity_from
        else:
            self._span = pp.span
            self._tok = self._mapped_tok
            self._from = self._mapped_from

    def end(self) -> None:
        self.pp = None
        self.sink = None
        self._paren_sequences = set()

    @staticmethod
    def _identity_span(start: int, end: int) -> Span:
        return Span(start, end)

    def _mapped_tok(self, token) -> Span:
        """The span of a token (set as ``_tok`` for each parse): ``pp.span``'s,
        its verbatim-window case without the call."""
        start = token[2]
        end = token[3]
        pp = self.pp
        assert pp is not None  # set by begin()
        low, high, delta = pp.verbatim_window
        if low <= start < end <= high:
            return Span(start + delta, end + delta)
        return self._span(start, end)

    def _mapped_from(self, first, last) -> Span:
        """Span from the first to the last child (tokens or nodes); set as ``_from``.

        ``_join`` of the children's spans, without making a span of a token
        that lies in the verbatim piece of :attr:`Preprocessed.verbatim_window`
        (its offsets map by adding the window's delta, as ``pp.span`` maps them).
        """
        pp = self.pp
        assert pp is not None  # set by begin()
        low, high, delta = pp.verbatim_window
        if isinstance(first, Node):
            span = first.span
            start = span.start
            expansion = span.expansion
        else:
            token_start = first[2]
            token_end = first[3]
            if low <= token_start < token_end <= high:
                start = token_start + delta
                expansion = None
            else:
                span = self._span(token_start, token_end)
                start = span.start
                expansion = span.expansion
        if isinstance(last, Node):
            span = last.span
            end = span.end
            expansion = expansion or span.expansion
        else:
            token_start = last[2]
            token_end = last[3]
            if low <= token_start < token_end <= high:
                end = token_end + delta
            else:
                span = self._span(token_start, token_end)
                end = span.end
                expansion = expansion or span.expansion
        return Span(start, end if end >= start else start, expansion)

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
        prototype.span = self._from(prototype, c[1])
        return prototype

    def variable_declaration(self, c):
        declaration = c[0]
        declaration.span = self._from(declaration, c[1])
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
        return PrecisionDeclaration(c[1][1], c[2], self._from(c[0], c[3]))

    def interface_block(self, c):
        instance = c[5][1] if len(c) >= 7 else None
        array = c[6] if len(c) == 8 else None
        return InterfaceBlock(c[0], c[1][1], c[3], instance, array, self._from(c[0][0], c[-1]))

    def qualifier_declaration(self, c):
        names = c[1] if len(c) == 3 else []
        return QualifierDeclaration(c[0], names, self._from(c[0][0], c[-1]))

    def identifier_list_first(self, c):
        return [Identifier(c[0][1], self._tok(c[0]))]

    def identifier_list_append(self, c):
        c[0].append(Identifier(c[2][1], self._tok(c[2])))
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
        return FunctionPrototype(c[0], c[1][1], parameters, void, self._tok(c[1]), self._from(c[0], c[-1]))

    def parameter(self, c):
        name = c[1][1] if len(c) >= 2 else None
        array = c[2] if len(c) == 3 else None
        return Parameter(c[0], name, array, self._from(c[0], c[-1]))

    def declarator(self, c):
        name_span = self._tok(c[0])
        n = len(c)
        array = c[1] if n in (2, 4) else None
        initializer = c[-1] if n >= 3 else None
        return Declarator(c[0][1], array, initializer, name_span, _join(name_span, c[-1].span if n > 1 else name_span))

    def initializer_list(self, c):
        return InitializerList(c[1], self._from(c[0], c[-1]))

    # -- types and qualifiers
    def fully_specified_type(self, c):
        if len(c) == 1:
            return FullySpecifiedType([], c[0], c[0].span)
        return FullySpecifiedType(c[0], c[1], _join(c[0][0].span, c[1].span))

    def bare_type(self, c):
        return self.fully_specified_type(c)

    def qualifier(self, c):
        return Qualifier(c[0][1], self._tok(c[0]))

    def layout_qualifier(self, c):
        return LayoutQualifier(c[2], self._from(c[0], c[3]))

    def layout_item(self, c):
        value = c[2] if len(c) == 3 else None
        return LayoutItem(c[0][1], value, self._from(c[0], c[-1]))

    def keyword_type(self, c):
        if len(c) == 1:  # the span of one token joined with itself is that token's span
            return TypeSpecifier(c[0][1], None, None, self._tok(c[0]))
        return TypeSpecifier(c[0][1], None, c[1], self._from(c[0], c[1]))

    def struct_type(self, c):
        array = c[1] if len(c) == 2 else None
        return TypeSpecifier(c[0].name, c[0], array, _join(c[0].span, c[-1].span))

    def name_type(self, c):
        return TypeSpecifier(c[0][1], None, None, self._tok(c[0]))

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
        return TypeSpecifier(first[1], None, array, _join(self._tok(first), array_span))

    def name_index(self, c):
        head = c[0]
        if isinstance(head, _NameIndex):
            head.sizes.append((c[2], self._tok(c[3])))
            return head
        result = _NameIndex(head[1], self._tok(head), self._tok(c[1]))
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
        array.span = self._from(array, c[-1])
        return array

    def struct_specifier(self, c):
        if len(c) == 5:
            return StructSpecifier(c[1][1], c[3], self._from(c[0], c[4]))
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
        return ConditionDeclaration(c[0], c[1][1], c[3], self._tok(c[1]), _join(c[0].span, c[3].span))

    # -- expressions
    def sequence(self, c):
        left, right = c[0], c[2]
        if isinstance(left, Sequence) and id(left) not in self._paren_sequences:
            left.expressions.append(right)
            left.span = _join(left.span, right.span)
            return left
        return Sequence([left, right], _join(left.span, right.span))

    def assignment(self, c):
        return Assignment(c[1][1], c[0], c[2], _join(c[0].span, c[2].span))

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
            op = items[i][1]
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
        return UnaryOp(c[0][1], c[1], self._from(c[0], c[1]))

    def postfix_op(self, c):
        return PostfixOp(c[1][1], c[0], self._from(c[0], c[1]))

    def identifier(self, c):
        return Identifier(c[0][1], self._tok(c[0]))

    def index(self, c):
        return Index(c[0], c[2], self._from(c[0], c[3]))

    def field_access(self, c):
        return FieldAccess(c[0], c[2][1], self._from(c[0], c[2]))

    def method_call(self, c):
        arguments = c[4] if len(c) == 6 else []
        return MethodCall(c[0], c[2][1], arguments, self._from(c[0], c[-1]))

    def call(self, c):
        callee = Identifier(c[0][1], self._tok(c[0]))
        arguments = c[2] if len(c) == 4 else []
        return Call(callee, arguments, self._from(callee, c[-1]))

    def constructor(self, c):
        arguments = c[2] if len(c) == 4 else []
        return Constructor(c[0], arguments, self._from(c[0], c[-1]))

    def parenthesized(self, c):
        inner = c[1]
        inner.span = self._from(c[0], c[2])
        if isinstance(inner, Sequence):
            self._paren_sequences.add(id(inner))
        return inner

    def bool_literal(self, c):
        return BoolLiteral(c[0][1] == "true", self._tok(c[0]))

    def int_literal(self, c):
        token = c[0]
        text = token[1]
        span = self._tok(token)
        unsigned = text[-1] in "uU"
        digits = text[:-1] if unsigned else text
        version = self.version
        if unsigned and (version.number < 300 if version.is_es else version.number < 130) \
                and not self.unsigned_literals:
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
        if value > _INT_LITERAL_MAX:
            # GLSL 1.10 §4.1.3 gives integers "16 bits of precision plus a sign"
            # at least and no wider than 32; GLSL 4.60 §4.1.3 states the bound:
            # "It is a compile-time error to provide a literal integer whose bit
            # pattern cannot fit in 32 bits." (glslang rejects it in every version.)
            self.sink.error("S007", span, f"integer literal `{text[:40]}` does not fit in 32 bits",
                            help="use a value at most 4294967295 (0xFFFFFFFF), or a float literal")
            value &= _INT_LITERAL_MAX
        return IntLiteral(value, unsigned, text, span)

    def float_literal(self, c):
        token = c[0]
        text = token[1]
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
                    self.sink.warning("S004", span, f"the `f` suffix needs GLSL 1.20, not {version}",
                                      fix=_drop_suffix(span, digits))
        return FloatLiteral(float(digits), text, span)


def _drop_suffix(span, digits: str):
    """The safe fix of S004 in GLSL 1.10: ``1.0f`` -> ``1.0`` (the same value)."""
    from ..diagnostics import Applicability, Edit, Fix

    if span.expansion is not None:
        return None
    return Fix((Edit(span, digits),), Applicability.SAFE, "remove the `f` suffix")
