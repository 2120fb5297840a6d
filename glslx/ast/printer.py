"""Print an AST as GLSL source (pycparser's generator, made iterative).

Each ``visit_<Node>`` returns the node's text.  Composite nodes are written
as generators that ``yield`` a child node and receive its text, and
:meth:`Printer.print` runs them with an explicit stack, so deep trees
(``a + a + ... + a``, long ``else if`` chains) never hit Python's recursion
limit.  Parentheses come from one :data:`PRECEDENCE` table and appear only
where the tree needs them; ``parse(print(ast))`` is structurally equal to
``ast``.

>>> from glslx.syntax.parser import parse_text
>>> print_unit(parse_text("float a = (1.0 + 2.0) * b;").unit)
'float a = (1.0 + 2.0) * b;\\n'
"""

from __future__ import annotations

from types import GeneratorType

from . import nodes as n
from .visit import method_for

# Binding strength: higher binds tighter.  Matches the expression chain of
# grammar/glsl.lark (GLSL 1.10 §5.1 operator table).
PRECEDENCE: dict[str, int] = {
    "sequence": 1,
    "assignment": 2,
    "conditional": 3,
    "||": 4,
    "^^": 5,
    "&&": 6,
    "|": 7,
    "^": 8,
    "&": 9,
    "==": 10,
    "!=": 10,
    "<": 11,
    ">": 11,
    "<=": 11,
    ">=": 11,
    "<<": 12,
    ">>": 12,
    "+": 13,
    "-": 13,
    "*": 14,
    "/": 14,
    "%": 14,
    "unary": 15,
    "postfix": 16,
    "primary": 17,
}
_UNARY = PRECEDENCE["unary"]
_POSTFIX = PRECEDENCE["postfix"]
_ASSIGNMENT = PRECEDENCE["assignment"]
_CONDITIONAL = PRECEDENCE["conditional"]

_NODE_PRECEDENCE: dict[type, int] = {
    n.Sequence: PRECEDENCE["sequence"],
    n.Assignment: _ASSIGNMENT,
    n.Conditional: _CONDITIONAL,
    n.UnaryOp: _UNARY,
    n.PostfixOp: _POSTFIX,
    n.FieldAccess: _POSTFIX,
    n.Index: _POSTFIX,
    n.Call: _POSTFIX,
    n.Constructor: _POSTFIX,
    n.MethodCall: _POSTFIX,
}


def precedence(node: n.Node) -> int:
    if type(node) is n.BinaryOp:
        return PRECEDENCE[node.op]
    return _NODE_PRECEDENCE.get(type(node), PRECEDENCE["primary"])


def _parenthesize_if(text: str, condition: bool) -> str:
    return f"({text})" if condition else text


def _ends_open(statement: n.Stmt) -> bool:
    """True when ``statement`` ends in an ``if`` without ``else`` (it would take a following ``else``)."""
    while True:
        kind = type(statement)
        if kind is n.IfStatement:
            if statement.else_statement is None:
                return True
            statement = statement.else_statement
        elif kind is n.WhileStatement or kind is n.ForStatement:
            statement = statement.body
        else:
            return False


#: Statements nested deeper than this are indented no further, so the
#: output grows linearly with the nesting depth (each line's indentation
#: is bounded), not quadratically.
MAX_INDENT_LEVELS = 32


class Rope(tuple):
    """Text as a tree of pieces (``str`` or ``Rope``), joined once at the end.

    Statements are built from their children's text at every nesting level;
    joining strings there would copy the inner text once per level (quadratic
    in the depth), so statement visitors return ropes and :meth:`Printer.print`
    flattens the result in one pass.

    >>> str(Rope(("a", Rope(("b", "c")), "d")))
    'abcd'
    """

    __slots__ = ()

    def __str__(self) -> str:
        out: list[str] = []
        stack = [iter(self)]
        while stack:
            for piece in stack[-1]:
                if isinstance(piece, Rope):
                    stack.append(iter(piece))
                    break
                out.append(piece)
            else:
                stack.pop()
        return "".join(out)


def _text(value) -> str:
    return str(value) if isinstance(value, Rope) else value


class Printer:
    """GLSL text for any node; statements are indented by ``indent`` (at
    most :data:`MAX_INDENT_LEVELS` levels)."""

    def __init__(self, indent: str = "    "):
        self.indent_unit = indent
        self.level = 0

    # -- driver
    def print(self, node: n.Node) -> str:
        return _text(self._print(node))

    def _print(self, node: n.Node):
        value = self._start(node)
        if not isinstance(value, GeneratorType):
            return value
        stack = [value]
        sent = None
        while stack:
            try:
                child = stack[-1].send(sent)
            except StopIteration as stop:
                stack.pop()
                sent = stop.value
                continue
            result = self._start(child)
            if isinstance(result, GeneratorType):
                stack.append(result)
                sent = None
            else:
                sent = result
        return sent

    def _start(self, node: n.Node):
        method = method_for(type(self), type(node), "visit_")
        if method is None:
            raise AttributeError(f"{type(self).__name__} has no visit_{type(node).__name__}")
        return method(self, node)

    @property
    def indent(self) -> str:
        return self.indent_unit * min(self.level, MAX_INDENT_LEVELS)

    # -- helpers (generators: `text = yield from self._x(...)`)
    def _operand(self, node: n.Node, needs_parens: bool):
        text = yield node
        return _parenthesize_if(text, needs_parens)

    def _arguments(self, arguments: list[n.Expr]):
        parts = []
        for argument in arguments:
            text = yield argument
            parts.append(_parenthesize_if(text, precedence(argument) < _ASSIGNMENT))
        return ", ".join(parts)

    def _body(self, statement: n.Stmt):
        """A controlled statement: ` {...}` on the same line, or indented on the next."""
        if type(statement) is n.CompoundStatement:
            text = yield from self._block(statement.statements)
            return Rope((" ", text))
        self.level += 1
        text = yield statement
        self.level -= 1
        return Rope(("\n", text))

    def _block(self, statements: list[n.Stmt]):
        """``{``, the statements one level deeper, ``}`` at the current level."""
        if not statements:
            return "{\n" + self.indent + "}"
        closing = self.indent
        self.level += 1
        pieces = ["{\n"]
        for statement in statements:
            pieces.append((yield statement))
            pieces.append("\n")
        self.level -= 1
        pieces += [closing, "}"]
        return Rope(pieces)

    def _members(self, members: list[n.StructMember]):
        closing = self.indent
        self.level += 1
        lines = []
        for member in members:
            lines.append(self.indent + (yield member))
        self.level -= 1
        return "{\n" + "\n".join(lines) + "\n" + closing + "}"

    def _qualifiers(self, qualifiers: list[n.AnyQualifier]):
        parts = []
        for qualifier in qualifiers:
            parts.append((yield qualifier))
        return " ".join(parts)

    # -- translation unit and declarations
    def visit_TranslationUnit(self, node: n.TranslationUnit):
        parts = []
        for declaration in node.declarations:
            parts.append((yield declaration))
        return "".join(_text(part) + "\n" for part in parts)

    def visit_VariableDeclaration(self, node: n.VariableDeclaration):
        type_text = yield node.type
        if not node.declarators:
            return type_text + ";"
        parts = []
        for declarator in node.declarators:
            parts.append((yield declarator))
        return f"{type_text} {', '.join(parts)};"

    def visit_Declarator(self, node: n.Declarator):
        text = node.name
        if node.array is not None:
            text += yield node.array
        if node.initializer is not None:
            value = yield node.initializer
            text += " = " + _parenthesize_if(value, precedence(node.initializer) < _ASSIGNMENT)
        return text

    def visit_InitializerList(self, node: n.InitializerList):
        text = yield from self._arguments(node.items)
        return "{" + text + "}"

    def visit_QualifierDeclaration(self, node: n.QualifierDeclaration):
        text = yield from self._qualifiers(node.qualifiers)
        if node.names:
            text += " " + ", ".join(name.name for name in node.names)
        return text + ";"

    def visit_PrecisionDeclaration(self, node: n.PrecisionDeclaration):
        type_text = yield node.type
        return f"precision {node.precision} {type_text};"

    def visit_InterfaceBlock(self, node: n.InterfaceBlock):
        qualifiers = yield from self._qualifiers(node.qualifiers)
        members = yield from self._members(node.members)
        text = f"{qualifiers} {node.name} {members}"
        if node.instance is not None:
            text += " " + node.instance
            if node.array is not None:
                text += yield node.array
        return text + ";"

    def _signature(self, node: n.FunctionPrototype):
        return_type = yield node.return_type
        if node.parameters:
            parts = []
            for parameter in node.parameters:
                parts.append((yield parameter))
            parameters = ", ".join(parts)
        else:
            parameters = "void" if node.void_parameters else ""
        return f"{return_type} {node.name}({parameters})"

    def visit_FunctionPrototype(self, node: n.FunctionPrototype):
        text = yield from self._signature(node)
        return text + ";"

    def visit_Parameter(self, node: n.Parameter):
        text = yield node.type
        if node.name is not None:
            text += " " + node.name
            if node.array is not None:
                text += yield node.array
        return text

    def visit_FunctionDefinition(self, node: n.FunctionDefinition):
        signature = yield from self._signature(node.prototype)
        body = yield from self._block(node.body.statements)
        return Rope((signature, " ", body))

    # -- types and qualifiers
    def visit_FullySpecifiedType(self, node: n.FullySpecifiedType):
        specifier = yield node.specifier
        if not node.qualifiers:
            return specifier
        qualifiers = yield from self._qualifiers(node.qualifiers)
        return f"{qualifiers} {specifier}"

    def visit_TypeSpecifier(self, node: n.TypeSpecifier):
        text = (yield node.struct) if node.struct is not None else node.name
        if node.array is not None:
            text += yield node.array
        return text

    def visit_StructSpecifier(self, node: n.StructSpecifier):
        members = yield from self._members(node.members)
        return f"struct {node.name} {members}" if node.name is not None else f"struct {members}"

    def visit_StructMember(self, node: n.StructMember):
        type_text = yield node.type
        parts = []
        for declarator in node.declarators:
            parts.append((yield declarator))
        return f"{type_text} {', '.join(parts)};"

    def visit_ArraySpecifier(self, node: n.ArraySpecifier):
        parts = []
        for size in node.sizes:
            if size is None:
                parts.append("[]")
            else:
                text = yield size
                parts.append(f"[{_parenthesize_if(text, precedence(size) < _CONDITIONAL)}]")
        return "".join(parts)

    def visit_Qualifier(self, node: n.Qualifier) -> str:
        return node.word

    def visit_LayoutQualifier(self, node: n.LayoutQualifier):
        parts = []
        for item in node.items:
            parts.append((yield item))
        return f"layout({', '.join(parts)})"

    def visit_LayoutItem(self, node: n.LayoutItem):
        if node.value is None:
            return node.name
        value = yield node.value
        return f"{node.name} = {_parenthesize_if(value, precedence(node.value) < _CONDITIONAL)}"

    # -- statements
    def visit_CompoundStatement(self, node: n.CompoundStatement):
        text = yield from self._block(node.statements)
        return Rope((self.indent, text))

    def visit_DeclarationStatement(self, node: n.DeclarationStatement):
        text = yield node.declaration
        return self.indent + text

    def visit_ExpressionStatement(self, node: n.ExpressionStatement):
        text = yield node.expression
        return f"{self.indent}{text};"

    def visit_EmptyStatement(self, node: n.EmptyStatement) -> str:
        return self.indent + ";"

    def visit_IfStatement(self, node: n.IfStatement):
        indent = self.indent
        parts = []
        current: n.Stmt | None = node
        # Walk an `else if` chain in a loop, not by nesting.
        while True:
            condition = yield current.condition
            then_statement = current.then_statement
            if current.else_statement is not None and _ends_open(then_statement):
                # `if (a) { if (b) x; } else y;`: braces keep the else on the outer if.
                then_statement = n.CompoundStatement([then_statement], then_statement.span)
            then = yield from self._body(then_statement)
            parts.append(Rope(("if (", condition, ")", then)))
            otherwise = current.else_statement
            if otherwise is None:
                break
            separator = " " if type(then_statement) is n.CompoundStatement else "\n" + indent
            if type(otherwise) is n.IfStatement:
                parts.append(separator + "else ")
                current = otherwise
                continue
            body = yield from self._body(otherwise)
            parts.append(Rope((separator, "else", body)))
            break
        return Rope((indent, *parts))

    def visit_ForStatement(self, node: n.ForStatement):
        level = self.level
        self.level = 0
        init = yield node.init
        self.level = level
        condition = (yield node.condition) if node.condition is not None else ""
        step = (yield node.step) if node.step is not None else ""
        body = yield from self._body(node.body)
        condition = " " + condition if condition else ""
        step = " " + step if step else ""
        return Rope((f"{self.indent}for ({init}{condition};{step})", body))

    def visit_ConditionDeclaration(self, node: n.ConditionDeclaration):
        type_text = yield node.type
        value = yield node.initializer
        return f"{type_text} {node.name} = {_parenthesize_if(value, precedence(node.initializer) < _ASSIGNMENT)}"

    def visit_WhileStatement(self, node: n.WhileStatement):
        condition = yield node.condition
        body = yield from self._body(node.body)
        return Rope((f"{self.indent}while ({condition})", body))

    def visit_DoWhileStatement(self, node: n.DoWhileStatement):
        indent = self.indent
        body = yield from self._body(node.body)
        condition = yield node.condition
        separator = " " if type(node.body) is n.CompoundStatement else "\n" + indent
        return Rope((f"{indent}do", body, f"{separator}while ({condition});"))

    def visit_SwitchStatement(self, node: n.SwitchStatement):
        selector = yield node.selector
        block = yield from self._block(node.statements)
        return Rope((f"{self.indent}switch ({selector}) ", block))

    def visit_CaseLabel(self, node: n.CaseLabel):
        if node.value is None:
            return self.indent + "default:"
        value = yield node.value
        return f"{self.indent}case {value}:"

    def visit_BreakStatement(self, node: n.BreakStatement) -> str:
        return self.indent + "break;"

    def visit_ContinueStatement(self, node: n.ContinueStatement) -> str:
        return self.indent + "continue;"

    def visit_DiscardStatement(self, node: n.DiscardStatement) -> str:
        return self.indent + "discard;"

    def visit_ReturnStatement(self, node: n.ReturnStatement):
        if node.value is None:
            return self.indent + "return;"
        value = yield node.value
        return f"{self.indent}return {value};"

    # -- expressions
    def visit_Identifier(self, node: n.Identifier) -> str:
        return node.name

    def visit_IntLiteral(self, node: n.IntLiteral) -> str:
        return node.text or (f"{node.value}u" if node.unsigned else str(node.value))

    def visit_FloatLiteral(self, node: n.FloatLiteral) -> str:
        if node.text:
            return node.text
        text = repr(float(node.value))
        return text if ("." in text or "e" in text or "n" in text) else text + ".0"

    def visit_BoolLiteral(self, node: n.BoolLiteral) -> str:
        return "true" if node.value else "false"

    def visit_BinaryOp(self, node: n.BinaryOp):
        strength = PRECEDENCE[node.op]
        left = yield from self._operand(node.left, precedence(node.left) < strength)
        right = yield from self._operand(node.right, precedence(node.right) <= strength)
        return f"{left} {node.op} {right}"

    def visit_Assignment(self, node: n.Assignment):
        target = yield from self._operand(node.target, precedence(node.target) < _UNARY)
        value = yield from self._operand(node.value, precedence(node.value) < _ASSIGNMENT)
        return f"{target} {node.op} {value}"

    def visit_Conditional(self, node: n.Conditional):
        condition = yield from self._operand(node.condition, precedence(node.condition) <= _CONDITIONAL)
        if_true = yield node.if_true
        if_false = yield from self._operand(node.if_false, precedence(node.if_false) < _ASSIGNMENT)
        return f"{condition} ? {if_true} : {if_false}"

    def visit_Sequence(self, node: n.Sequence):
        parts = []
        for expression in node.expressions:
            parts.append((yield from self._operand(expression, precedence(expression) <= PRECEDENCE["sequence"])))
        return ", ".join(parts)

    def visit_UnaryOp(self, node: n.UnaryOp):
        operand = yield from self._operand(node.operand, precedence(node.operand) < _UNARY)
        # `- -a`, not `--a`; `- --a`, not `---a`.
        if node.op[-1] in "+-" and operand[:1] in ("+", "-"):
            return f"{node.op} {operand}"
        return node.op + operand

    def visit_PostfixOp(self, node: n.PostfixOp):
        operand = yield from self._operand(node.operand, precedence(node.operand) < _POSTFIX)
        return operand + node.op

    def _base(self, base: n.Expr):
        # `(1).x`: `1.x` would lex as the float `1.`.
        return (yield from self._operand(base, precedence(base) < _POSTFIX or type(base) is n.IntLiteral))

    def visit_FieldAccess(self, node: n.FieldAccess):
        base = yield from self._base(node.base)
        return f"{base}.{node.field}"

    def visit_Index(self, node: n.Index):
        base = yield from self._base(node.base)
        index = yield node.index
        return f"{base}[{index}]"

    def visit_MethodCall(self, node: n.MethodCall):
        base = yield from self._base(node.base)
        arguments = yield from self._arguments(node.arguments)
        return f"{base}.{node.method}({arguments})"

    def visit_Call(self, node: n.Call):
        arguments = yield from self._arguments(node.arguments)
        return f"{node.callee.name}({arguments})"

    def visit_Constructor(self, node: n.Constructor):
        type_text = yield node.type
        arguments = yield from self._arguments(node.arguments)
        return f"{type_text}({arguments})"


def print_node(node: n.Node, indent: str = "    ") -> str:
    """GLSL text of any node (a statement starts at indentation level 0)."""
    return Printer(indent).print(node)


def print_unit(unit: n.TranslationUnit, indent: str = "    ") -> str:
    """GLSL text of a whole translation unit, one external declaration per line."""
    return Printer(indent).print(unit)
