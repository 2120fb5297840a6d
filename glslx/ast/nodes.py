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

from ..codecache import compile_cached
from ..source import Span

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import ClassVar


def node(cls):
    """Make ``cls`` a slotted AST node whose ``__init__`` takes its annotated
    fields in order, like ``@dataclass(eq=False, slots=True)``.

    Equality stays identity (nodes are dictionary keys of the analysis) and
    :func:`glslx.ast.compare.structurally_equal` compares structure.  The
    constructors are generated in one batch by :func:`_build_constructors`
    at the end of the module: dataclasses cost the lint path's start-up
    several milliseconds for these fifty classes.
    """
    names = tuple(cls.__dict__.get("__annotations__", {}))
    namespace = {k: v for k, v in cls.__dict__.items() if k not in ("__dict__", "__weakref__")}
    namespace["__slots__"] = names
    namespace["_fields"] = names
    new = type(cls)(cls.__name__, cls.__bases__, namespace)
    new.__qualname__ = cls.__qualname__
    _PENDING.append(new)
    return new


_PENDING: list[type] = []


def _node_repr(self) -> str:
    fields = ", ".join(f"{name}={getattr(self, name)!r}" for name in self._fields)
    return f"{type(self).__name__}({fields})"


def _build_constructors() -> None:
    source = []
    for index, cls in enumerate(_PENDING):
        params = "".join(f", {name}" for name in cls._fields)
        body = "".join(f"\n    self.{name} = {name}" for name in cls._fields) or "\n    pass"
        source.append(f"def init_{index}(self{params}):{body}\n")
    namespace: dict = {}
    code = compile_cached("".join(source), __name__, "constructors of glslx.ast.nodes")
    exec(code, {}, namespace)  # one compile for every constructor (cached as byte code is)
    for index, cls in enumerate(_PENDING):
        init = namespace[f"init_{index}"]
        init.__qualname__ = f"{cls.__qualname__}.__init__"
        cls.__init__ = init
        cls.__repr__ = _node_repr
    _PENDING.clear()


class Node:
    """Base of every AST node."""

    __slots__ = ()
    #: the annotated fields, in order (set by :func:`node`)
    _fields: ClassVar[tuple[str, ...]]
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


@node
class Qualifier(Node):
    """One keyword qualifier: storage (``const attribute varying uniform in
    out inout buffer shared``), ``centroid``, ``sample``, ``patch``,
    interpolation (``flat smooth noperspective``), ``invariant``,
    ``precise``, precision (``highp mediump lowp``) or memory
    (``coherent volatile restrict readonly writeonly``)."""

    word: str
    span: Span


@node
class LayoutItem(Node):
    """``location = 0`` or ``std140`` inside ``layout(...)``."""

    name: str
    value: Expr | None
    span: Span


@node
class LayoutQualifier(Node):
    """``layout(location = 0, std140)``."""

    items: list[LayoutItem]
    span: Span


AnyQualifier = Qualifier | LayoutQualifier


@node
class ArraySpecifier(Node):
    """``[3]``, ``[]`` or ``[2][3]``; an unsized dimension is ``None``."""

    sizes: list[Expr | None]
    span: Span


@node
class TypeSpecifier(Node):
    """A type: a built-in type keyword (``vec4``), a struct name (``S``) or a
    struct definition (``struct S { ... }``, then ``name`` is the struct's
    name, ``None`` when anonymous), with an optional array part
    (``float[3]``, GLSL 1.20)."""

    name: str | None
    struct: StructSpecifier | None
    array: ArraySpecifier | None
    span: Span


@node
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


@node
class Declarator(Node):
    """``name``, ``name[3]`` or ``name = initializer`` in a declaration or
    struct member list (members never have an initializer)."""

    name: str
    array: ArraySpecifier | None
    initializer: Expr | None
    name_span: Span
    span: Span


@node
class StructMember(Node):
    """``vec3 a, b[2];`` inside a struct or interface block."""

    type: FullySpecifiedType
    declarators: list[Declarator]
    span: Span


@node
class StructSpecifier(Node):
    """``struct S { ... }``; ``name`` is ``None`` for an anonymous struct."""

    name: str | None
    members: list[StructMember]
    span: Span


# -- declarations ---------------------------------------------------------


@node
class VariableDeclaration(Declaration):
    """``uniform float a = 1.0, b[3], c;`` and ``struct S { ... };`` (no
    declarators)."""

    type: FullySpecifiedType
    declarators: list[Declarator]
    span: Span


@node
class QualifierDeclaration(Declaration):
    """Qualifiers applied to names declared elsewhere, or to a whole stage:
    ``invariant gl_Position;``, ``precise x, y;``, ``layout(std140) uniform;``,
    ``layout(local_size_x = 8) in;`` (no names)."""

    qualifiers: list[AnyQualifier]
    names: list[Identifier]
    span: Span


@node
class PrecisionDeclaration(Declaration):
    """``precision highp float;``."""

    precision: str
    type: TypeSpecifier
    span: Span


@node
class InterfaceBlock(Declaration):
    """``uniform Block { vec4 a; } inst[2];``; ``instance`` is ``None``
    without an instance name."""

    qualifiers: list[AnyQualifier]
    name: str
    members: list[StructMember]
    instance: str | None
    array: ArraySpecifier | None
    span: Span


@node
class Parameter(Node):
    """``const in vec3 n``, ``out float v[2]`` or unnamed ``float``."""

    type: FullySpecifiedType
    name: str | None
    array: ArraySpecifier | None
    span: Span


@node
class FunctionPrototype(Declaration):
    """``vec4 f(in vec3 a, float);``; ``void_parameters`` records
    ``f(void)``, whose ``parameters`` is empty."""

    return_type: FullySpecifiedType
    name: str
    parameters: list[Parameter]
    void_parameters: bool
    name_span: Span
    span: Span


@node
class FunctionDefinition(Declaration):
    """A prototype with a body: ``vec4 f(vec3 n) { ... }``."""

    prototype: FunctionPrototype
    body: CompoundStatement
    span: Span


@node
class TranslationUnit(Node):
    """A whole shader: external declarations in order."""

    declarations: list[Declaration]
    span: Span


# -- statements -----------------------------------------------------------


@node
class CompoundStatement(Stmt):
    """``{ statements }``; opens a scope."""

    statements: list[Stmt]
    span: Span


@node
class DeclarationStatement(Stmt):
    """A declaration used as a statement: ``float x = 1.0;`` in a body."""

    declaration: Declaration
    span: Span


@node
class ExpressionStatement(Stmt):
    """An expression followed by ``;``."""

    expression: Expr
    span: Span


@node
class EmptyStatement(Stmt):
    """A lone ``;``."""

    span: Span


@node
class ConditionDeclaration(Node):
    """``bool b = x`` as the condition of ``while`` or ``for`` (GLSL 1.10
    grammar ``condition``)."""

    type: FullySpecifiedType
    name: str
    initializer: Expr
    name_span: Span
    span: Span


@node
class IfStatement(Stmt):
    """``if (condition) then_statement [else else_statement]``."""

    condition: Expr
    then_statement: Stmt
    else_statement: Stmt | None
    span: Span


@node
class ForStatement(Stmt):
    """``init`` is an :class:`ExpressionStatement`,
    :class:`DeclarationStatement` or :class:`EmptyStatement`."""

    init: Stmt
    condition: Expr | ConditionDeclaration | None
    step: Expr | None
    body: Stmt
    span: Span


@node
class WhileStatement(Stmt):
    """``while (condition) body``."""

    condition: Expr | ConditionDeclaration
    body: Stmt
    span: Span


@node
class DoWhileStatement(Stmt):
    """``do body while (condition);``."""

    body: Stmt
    condition: Expr
    span: Span


@node
class SwitchStatement(Stmt):
    """``switch (selector) { statements }``; labels are :class:`CaseLabel`
    statements in ``statements``."""

    selector: Expr
    statements: list[Stmt]
    span: Span


@node
class CaseLabel(Stmt):
    """``case value:``, or ``default:`` when ``value`` is ``None``."""

    value: Expr | None
    span: Span


@node
class BreakStatement(Stmt):
    """``break;``."""

    span: Span


@node
class ContinueStatement(Stmt):
    """``continue;``."""

    span: Span


@node
class DiscardStatement(Stmt):
    """``discard;`` (fragment shaders only)."""

    span: Span


@node
class ReturnStatement(Stmt):
    """``return;`` or ``return value;``."""

    value: Expr | None
    span: Span


# -- expressions ----------------------------------------------------------


@node
class Identifier(Expr):
    """A name used in an expression: a variable, a function or a struct."""

    name: str
    span: Span


@node
class IntLiteral(Expr):
    """``42``, ``052``, ``0x2A``, ``42u``; ``text`` is the spelling."""

    value: int
    unsigned: bool
    text: str
    span: Span


@node
class FloatLiteral(Expr):
    """``1.0``, ``.5e3``, ``2.0f``, ``1.0lf``; ``text`` is the spelling."""

    value: float
    text: str
    span: Span


@node
class BoolLiteral(Expr):
    """``true`` or ``false``."""

    value: bool
    span: Span


@node
class UnaryOp(Expr):
    """Prefix ``+ - ! ~ ++ --``."""

    op: str
    operand: Expr
    span: Span


@node
class PostfixOp(Expr):
    """Postfix ``++ --``."""

    op: str
    operand: Expr
    span: Span


@node
class BinaryOp(Expr):
    """``* / % + - << >> < > <= >= == != & ^ | && ^^ ||``."""

    op: str
    left: Expr
    right: Expr
    span: Span


@node
class Assignment(Expr):
    """``= += -= *= /= %= <<= >>= &= ^= |=``."""

    op: str
    target: Expr
    value: Expr
    span: Span


@node
class Conditional(Expr):
    """``condition ? if_true : if_false``."""

    condition: Expr
    if_true: Expr
    if_false: Expr
    span: Span


@node
class Sequence(Expr):
    """The comma operator: ``a, b, c`` (two or more expressions)."""

    expressions: list[Expr]
    span: Span


@node
class FieldAccess(Expr):
    """``base.field``: a struct member or a swizzle (``v.xyz``)."""

    base: Expr
    field: str
    span: Span


@node
class Index(Expr):
    """``base[index]``."""

    base: Expr
    index: Expr
    span: Span


@node
class Call(Expr):
    """``f(a, b)``: a function call, or a struct constructor ``S(a, b)``."""

    callee: Identifier
    arguments: list[Expr]
    span: Span


@node
class Constructor(Expr):
    """``vec4(...)``, ``mat2x3(...)``, ``float[3](...)``, ``float[](...)``,
    ``S[2](...)``: a constructor named by a type keyword or an array type."""

    type: TypeSpecifier
    arguments: list[Expr]
    span: Span


@node
class MethodCall(Expr):
    """``base.method(arguments)``: ``a.length()``."""

    base: Expr
    method: str
    arguments: list[Expr]
    span: Span


@node
class InitializerList(Expr):
    """``{a, b, c}`` (GLSL 4.20 initializer lists)."""

    items: list[Expr]
    span: Span


ExternalDeclaration = (
    VariableDeclaration | QualifierDeclaration | PrecisionDeclaration | InterfaceBlock | FunctionPrototype | FunctionDefinition
)


_build_constructors()
