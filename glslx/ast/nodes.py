"""The GLSL abstract syntax tree: one small dataclass per construct.

Every node has a ``span`` in original-file coordinates (see
:meth:`glslx.syntax.preprocessed.Preprocessed.span`).  The parser builds
syntax only: a struct name is an :class:`Identifier` or the ``name`` of a
:class:`TypeSpecifier`, and a struct constructor ``S(1.0)`` is a
:class:`Call` whose callee names the struct; the checker decides.

Grammar rules are the snake_case of these class names (``binary_op`` builds
:class:`BinaryOp`).  Fields are compared structurally by
:func:`glslx.ast.compare.structurally_equal`, which ignores spans.

Tree depth is bounded only by bracket nesting; operator chains
(``a + a + ... + a``), ``else if`` chains and unbraced nested statements can
be arbitrarily deep, so walks should be iterative
(:func:`glslx.ast.visit.walk`) or trampolined like the printer.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

from ..source import Span


class Node:
    """Base of every AST node."""

    __slots__ = ()
    span: Span


class Expr(Node):
    """Base of expressions."""

    __slots__ = ()


class Stmt(Node):
    """Base of statements."""

    __slots__ = ()


class Declaration(Node):
    """Base of declarations: external declarations and the declaration of a
    :class:`DeclarationStatement`."""

    __slots__ = ()


# -- qualifiers and types -------------------------------------------------


@dataclass(eq=False, slots=True)
class Qualifier(Node):
    """One keyword qualifier: storage (``const attribute varying uniform in
    out inout buffer shared``), ``centroid``, ``sample``, ``patch``,
    interpolation (``flat smooth noperspective``), ``invariant``,
    ``precise``, precision (``highp mediump lowp``) or memory
    (``coherent volatile restrict readonly writeonly``)."""

    word: str
    span: Span


@dataclass(eq=False, slots=True)
class LayoutItem(Node):
    """``location = 0`` or ``std140`` inside ``layout(...)``."""

    name: str
    value: Expr | None
    span: Span


@dataclass(eq=False, slots=True)
class LayoutQualifier(Node):
    """``layout(location = 0, std140)``."""

    items: list[LayoutItem]
    span: Span


AnyQualifier = Union[Qualifier, LayoutQualifier]


@dataclass(eq=False, slots=True)
class ArraySpecifier(Node):
    """``[3]``, ``[]`` or ``[2][3]``; an unsized dimension is ``None``."""

    sizes: list[Expr | None]
    span: Span


@dataclass(eq=False, slots=True)
class TypeSpecifier(Node):
    """A type: a built-in type keyword (``vec4``), a struct name (``S``) or a
    struct definition (``struct S { ... }``, then ``name`` is the struct's
    name, ``None`` when anonymous), with an optional array part
    (``float[3]``, GLSL 1.20)."""

    name: str | None
    struct: StructSpecifier | None
    array: ArraySpecifier | None
    span: Span


@dataclass(eq=False, slots=True)
class FullySpecifiedType(Node):
    """Qualifiers in source order, then the type: ``centroid varying highp vec4``."""

    qualifiers: list[AnyQualifier]
    specifier: TypeSpecifier
    span: Span

    @property
    def words(self) -> tuple[str, ...]:
        """The keyword qualifiers, in order (layouts left out)."""
        qualifiers = self.qualifiers
        if not qualifiers:
            return ()
        return tuple([q.word for q in qualifiers if isinstance(q, Qualifier)])

    @property
    def layout_items(self) -> list[LayoutItem]:
        """All ``layout(...)`` items, in order."""
        return [item for q in self.qualifiers if isinstance(q, LayoutQualifier) for item in q.items]


@dataclass(eq=False, slots=True)
class Declarator(Node):
    """``name``, ``name[3]`` or ``name = initializer`` in a declaration or
    struct member list (members never have an initializer)."""

    name: str
    array: ArraySpecifier | None
    initializer: Expr | None
    name_span: Span
    span: Span


@dataclass(eq=False, slots=True)
class StructMember(Node):
    """``vec3 a, b[2];`` inside a struct or interface block."""

    type: FullySpecifiedType
    declarators: list[Declarator]
    span: Span


@dataclass(eq=False, slots=True)
class StructSpecifier(Node):
    """``struct S { ... }``; ``name`` is ``None`` for an anonymous struct."""

    name: str | None
    members: list[StructMember]
    span: Span


# -- declarations ---------------------------------------------------------


@dataclass(eq=False, slots=True)
class VariableDeclaration(Declaration):
    """``uniform float a = 1.0, b[3], c;`` and ``struct S { ... };`` (no
    declarators)."""

    type: FullySpecifiedType
    declarators: list[Declarator]
    span: Span


@dataclass(eq=False, slots=True)
class QualifierDeclaration(Declaration):
    """Qualifiers applied to names declared elsewhere, or to a whole stage:
    ``invariant gl_Position;``, ``precise x, y;``, ``layout(std140) uniform;``,
    ``layout(local_size_x = 8) in;`` (no names)."""

    qualifiers: list[AnyQualifier]
    names: list[Identifier]
    span: Span


@dataclass(eq=False, slots=True)
class PrecisionDeclaration(Declaration):
    """``precision highp float;``."""

    precision: str
    type: TypeSpecifier
    span: Span


@dataclass(eq=False, slots=True)
class InterfaceBlock(Declaration):
    """``uniform Block { vec4 a; } inst[2];``; ``instance`` is ``None``
    without an instance name."""

    qualifiers: list[AnyQualifier]
    name: str
    members: list[StructMember]
    instance: str | None
    array: ArraySpecifier | None
    span: Span


@dataclass(eq=False, slots=True)
class Parameter(Node):
    """``const in vec3 n``, ``out float v[2]`` or unnamed ``float``."""

    type: FullySpecifiedType
    name: str | None
    array: ArraySpecifier | None
    span: Span


@dataclass(eq=False, slots=True)
class FunctionPrototype(Declaration):
    """``vec4 f(in vec3 a, float);``; ``void_parameters`` records
    ``f(void)``, whose ``parameters`` is empty."""

    return_type: FullySpecifiedType
    name: str
    parameters: list[Parameter]
    void_parameters: bool
    name_span: Span
    span: Span


@dataclass(eq=False, slots=True)
class FunctionDefinition(Declaration):
    """A prototype with a body: ``vec4 f(vec3 n) { ... }``."""

    prototype: FunctionPrototype
    body: CompoundStatement
    span: Span


@dataclass(eq=False, slots=True)
class TranslationUnit(Node):
    """A whole shader: external declarations in order."""

    declarations: list[Declaration]
    span: Span


# -- statements -----------------------------------------------------------


@dataclass(eq=False, slots=True)
class CompoundStatement(Stmt):
    """``{ statements }``; opens a scope."""

    statements: list[Stmt]
    span: Span


@dataclass(eq=False, slots=True)
class DeclarationStatement(Stmt):
    """A declaration used as a statement: ``float x = 1.0;`` in a body."""

    declaration: Declaration
    span: Span


@dataclass(eq=False, slots=True)
class ExpressionStatement(Stmt):
    """An expression followed by ``;``."""

    expression: Expr
    span: Span


@dataclass(eq=False, slots=True)
class EmptyStatement(Stmt):
    """A lone ``;``."""

    span: Span


@dataclass(eq=False, slots=True)
class ConditionDeclaration(Node):
    """``bool b = x`` as the condition of ``while`` or ``for`` (GLSL 1.10
    grammar ``condition``)."""

    type: FullySpecifiedType
    name: str
    initializer: Expr
    name_span: Span
    span: Span


@dataclass(eq=False, slots=True)
class IfStatement(Stmt):
    """``if (condition) then_statement [else else_statement]``."""

    condition: Expr
    then_statement: Stmt
    else_statement: Stmt | None
    span: Span


@dataclass(eq=False, slots=True)
class ForStatement(Stmt):
    """``init`` is an :class:`ExpressionStatement`,
    :class:`DeclarationStatement` or :class:`EmptyStatement`."""

    init: Stmt
    condition: Expr | ConditionDeclaration | None
    step: Expr | None
    body: Stmt
    span: Span


@dataclass(eq=False, slots=True)
class WhileStatement(Stmt):
    """``while (condition) body``."""

    condition: Expr | ConditionDeclaration
    body: Stmt
    span: Span


@dataclass(eq=False, slots=True)
class DoWhileStatement(Stmt):
    """``do body while (condition);``."""

    body: Stmt
    condition: Expr
    span: Span


@dataclass(eq=False, slots=True)
class SwitchStatement(Stmt):
    """``switch (selector) { statements }``; labels are :class:`CaseLabel`
    statements in ``statements``."""

    selector: Expr
    statements: list[Stmt]
    span: Span


@dataclass(eq=False, slots=True)
class CaseLabel(Stmt):
    """``case value:``, or ``default:`` when ``value`` is ``None``."""

    value: Expr | None
    span: Span


@dataclass(eq=False, slots=True)
class BreakStatement(Stmt):
    """``break;``."""

    span: Span


@dataclass(eq=False, slots=True)
class ContinueStatement(Stmt):
    """``continue;``."""

    span: Span


@dataclass(eq=False, slots=True)
class DiscardStatement(Stmt):
    """``discard;`` (fragment shaders only)."""

    span: Span


@dataclass(eq=False, slots=True)
class ReturnStatement(Stmt):
    """``return;`` or ``return value;``."""

    value: Expr | None
    span: Span


# -- expressions ----------------------------------------------------------


@dataclass(eq=False, slots=True)
class Identifier(Expr):
    """A name used in an expression: a variable, a function or a struct."""

    name: str
    span: Span


@dataclass(eq=False, slots=True)
class IntLiteral(Expr):
    """``42``, ``052``, ``0x2A``, ``42u``; ``text`` is the spelling."""

    value: int
    unsigned: bool
    text: str
    span: Span


@dataclass(eq=False, slots=True)
class FloatLiteral(Expr):
    """``1.0``, ``.5e3``, ``2.0f``, ``1.0lf``; ``text`` is the spelling."""

    value: float
    text: str
    span: Span


@dataclass(eq=False, slots=True)
class BoolLiteral(Expr):
    """``true`` or ``false``."""

    value: bool
    span: Span


@dataclass(eq=False, slots=True)
class UnaryOp(Expr):
    """Prefix ``+ - ! ~ ++ --``."""

    op: str
    operand: Expr
    span: Span


@dataclass(eq=False, slots=True)
class PostfixOp(Expr):
    """Postfix ``++ --``."""

    op: str
    operand: Expr
    span: Span


@dataclass(eq=False, slots=True)
class BinaryOp(Expr):
    """``* / % + - << >> < > <= >= == != & ^ | && ^^ ||``."""

    op: str
    left: Expr
    right: Expr
    span: Span


@dataclass(eq=False, slots=True)
class Assignment(Expr):
    """``= += -= *= /= %= <<= >>= &= ^= |=``."""

    op: str
    target: Expr
    value: Expr
    span: Span


@dataclass(eq=False, slots=True)
class Conditional(Expr):
    """``condition ? if_true : if_false``."""

    condition: Expr
    if_true: Expr
    if_false: Expr
    span: Span


@dataclass(eq=False, slots=True)
class Sequence(Expr):
    """The comma operator: ``a, b, c`` (two or more expressions)."""

    expressions: list[Expr]
    span: Span


@dataclass(eq=False, slots=True)
class FieldAccess(Expr):
    """``base.field``: a struct member or a swizzle (``v.xyz``)."""

    base: Expr
    field: str
    span: Span


@dataclass(eq=False, slots=True)
class Index(Expr):
    """``base[index]``."""

    base: Expr
    index: Expr
    span: Span


@dataclass(eq=False, slots=True)
class Call(Expr):
    """``f(a, b)``: a function call, or a struct constructor ``S(a, b)``."""

    callee: Identifier
    arguments: list[Expr]
    span: Span


@dataclass(eq=False, slots=True)
class Constructor(Expr):
    """``vec4(...)``, ``mat2x3(...)``, ``float[3](...)``, ``float[](...)``,
    ``S[2](...)``: a constructor named by a type keyword or an array type."""

    type: TypeSpecifier
    arguments: list[Expr]
    span: Span


@dataclass(eq=False, slots=True)
class MethodCall(Expr):
    """``base.method(arguments)``: ``a.length()``."""

    base: Expr
    method: str
    arguments: list[Expr]
    span: Span


@dataclass(eq=False, slots=True)
class InitializerList(Expr):
    """``{a, b, c}`` (GLSL 4.20 initializer lists)."""

    items: list[Expr]
    span: Span


ExternalDeclaration = Union[
    VariableDeclaration, QualifierDeclaration, PrecisionDeclaration, InterfaceBlock, FunctionPrototype, FunctionDefinition
]
