"""How many vertices a geometry shader can emit in one invocation.

GLSL 1.50 §4.3.8.2: "the identifier max_vertices ... [declares] the maximum
number of vertices that will be produced by a single invocation of the
geometry shader" and "If the number of vertices emitted by the geometry
shader exceeds the value declared, the excess vertices will be discarded";
EXT_geometry_shader4 sets that number through the API
(GEOMETRY_VERTICES_OUT_EXT), so a source does not say it.  A translation
that declares a smaller ``max_vertices`` than the shader emits renders
less, silently.  :func:`max_emitted` is a sound upper bound of the
``EmitVertex()`` calls one invocation makes, or ``None`` when glslx cannot
bound them (a loop whose trip count is not a constant, a loop that changes
its own counter): sums over statements, the larger branch of an ``if``,
constant trip counts of counted ``for`` loops (``gl_VerticesIn`` is the
input primitive's vertex count), and user functions' bodies at each call.
"""

from __future__ import annotations

from typing import Callable, Optional

from ...ast import nodes as ast
from ...ast.visit import walk

#: Loops counted by simulation stop here (the bound is then unknown).
_MAX_TRIPS = 4096

ConstantOf = Callable[[ast.Expr], Optional[int]]


def max_emitted(unit: ast.TranslationUnit, vertices_in: int, constant_of: ConstantOf) -> Optional[int]:
    """The most ``EmitVertex()`` calls one invocation of ``unit``'s ``main``
    makes, or None when that cannot be bounded."""
    bodies: dict[str, list[ast.CompoundStatement]] = {}
    for decl in unit.declarations:
        if isinstance(decl, ast.FunctionDefinition):
            bodies.setdefault(decl.prototype.name, []).append(decl.body)
    if "main" not in bodies:
        return None
    return _Bound(bodies, vertices_in, constant_of).function("main")


class _Unbounded(Exception):
    pass


class _Bound:
    def __init__(self, bodies, vertices_in: int, constant_of: ConstantOf):
        self.bodies = bodies
        self.vertices_in = vertices_in
        self.constant_of = constant_of
        self.memo: dict[str, int] = {}
        self.active: set[str] = set()

    def function(self, name: str) -> Optional[int]:
        try:
            return self.call(name)
        except _Unbounded:
            return None

    def call(self, name: str) -> int:
        if name in self.memo:
            return self.memo[name]
        if name in self.active:
            raise _Unbounded  # recursion (not GLSL): no bound
        self.active.add(name)
        count = max(self.statement(body) for body in self.bodies[name])
        self.active.discard(name)
        self.memo[name] = count
        return count

    def statement(self, node) -> int:
        if node is None:
            return 0
        if isinstance(node, ast.CompoundStatement):
            return sum(self.statement(s) for s in node.statements)
        if isinstance(node, ast.SwitchStatement):
            return self.expression(node.selector) + sum(self.statement(s) for s in node.statements)
        if isinstance(node, ast.IfStatement):
            return self.expression(node.condition) + max(self.statement(node.then_statement),
                                                         self.statement(node.else_statement))
        if isinstance(node, ast.ForStatement):
            return self.for_loop(node)
        if isinstance(node, (ast.WhileStatement, ast.DoWhileStatement)):
            if self.statement(node.body) or self.expression(node.condition):
                raise _Unbounded
            return 0
        return self.expression(node)

    def expression(self, node) -> int:
        """EmitVertex() calls inside an expression or a simple statement."""
        if node is None:
            return 0
        count = 0
        for child in walk(node):
            if isinstance(child, ast.Call):
                name = child.callee.name
                if name == "EmitVertex":
                    count += 1
                elif name in self.bodies:
                    count += self.call(name)
        return count

    def for_loop(self, node: ast.ForStatement) -> int:
        body = self.statement(node.body)
        header = self.expression(node.condition) + self.expression(node.step)
        if not body and not header:
            return self.statement(node.init)
        trips = self.trips(node)
        if trips is None:
            raise _Unbounded
        return self.statement(node.init) + trips * body + (trips + 1) * header

    # -- counted loops ---------------------------------------------------
    def trips(self, node: ast.ForStatement) -> Optional[int]:
        """The trip count of ``for (i = A; i < B; i += C)`` with constant
        A, B and C and no other write of ``i`` in the body, else None."""
        start = self.start(node.init)
        if start is None or not isinstance(node.condition, ast.BinaryOp):
            return None
        name, value = start
        condition = node.condition
        if not (isinstance(condition.left, ast.Identifier) and condition.left.name == name):
            return None
        limit = self.constant(condition.right)
        step = self.step(node.step, name)
        if limit is None or step is None or _writes(node.body, name):
            return None
        compare = _COMPARISONS.get(condition.op)
        if compare is None:
            return None
        trips = 0
        while compare(value, limit):
            trips += 1
            value += step
            if trips > _MAX_TRIPS:
                return None
        return trips

    def start(self, init) -> Optional[tuple[str, int]]:
        if isinstance(init, ast.DeclarationStatement) and isinstance(init.declaration, ast.VariableDeclaration):
            declarators = init.declaration.declarators
            if len(declarators) == 1 and declarators[0].initializer is not None:
                value = self.constant(declarators[0].initializer)
                return None if value is None else (declarators[0].name, value)
        if isinstance(init, ast.ExpressionStatement) and isinstance(init.expression, ast.Assignment):
            target = init.expression
            if target.op == "=" and isinstance(target.target, ast.Identifier):
                value = self.constant(target.value)
                return None if value is None else (target.target.name, value)
        return None

    def step(self, node, name: str) -> Optional[int]:
        if isinstance(node, (ast.PostfixOp, ast.UnaryOp)) and _names(node.operand, name):
            return {"++": 1, "--": -1}.get(node.op)
        if isinstance(node, ast.Assignment) and _names(node.target, name) and node.op in ("+=", "-="):
            value = self.constant(node.value)
            if value is None or value == 0:
                return None
            return value if node.op == "+=" else -value
        return None

    def constant(self, node) -> Optional[int]:
        if isinstance(node, ast.Identifier) and node.name == "gl_VerticesIn":
            return self.vertices_in
        if isinstance(node, ast.IntLiteral):
            return node.value
        if isinstance(node, ast.BinaryOp) and node.op in ("+", "-", "*"):
            left, right = self.constant(node.left), self.constant(node.right)
            if left is None or right is None:
                return None
            return {"+": left + right, "-": left - right, "*": left * right}[node.op]
        value = self.constant_of(node)
        return value if isinstance(value, int) and not isinstance(value, bool) else None


_COMPARISONS = {
    "<": lambda a, b: a < b, "<=": lambda a, b: a <= b,
    ">": lambda a, b: a > b, ">=": lambda a, b: a >= b,
    "!=": lambda a, b: a != b,
}


def _names(node, name: str) -> bool:
    return isinstance(node, ast.Identifier) and node.name == name


def _writes(body, name: str) -> bool:
    """Whether ``body`` assigns to, increments or declares ``name`` again."""
    for node in walk(body):
        if isinstance(node, ast.Assignment) and _names(node.target, name):
            return True
        if isinstance(node, (ast.PostfixOp, ast.UnaryOp)) and node.op in ("++", "--") and _names(node.operand, name):
            return True
        if isinstance(node, ast.Declarator) and node.name == name:
            return True
    return False
