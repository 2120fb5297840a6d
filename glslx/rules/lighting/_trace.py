"""Where a value comes from: definitions behind an expression (not a rule).

The lighting rules ask questions that the facts of :mod:`glslx.rules.dataflow`
do not answer: *which* subtraction made a light vector, and with what sign;
which coordinate space a vector is in.  :class:`Trace` follows an expression
back to its definitions, through

* locals and globals (every value assigned with ``=`` or an initialiser;
  a partial or compound write makes the variable opaque),
* parameters of user functions (the arguments of every call: context
  insensitive) and the ``return`` values of user functions,
* the operations that keep a direction: ``normalize``, a one-argument
  vector constructor, a swizzle, unary ``+`` and ``-`` (which flips the
  sign), ``faceforward``-free arithmetic with a scalar.

Everything is iterative with a visited set, so cycles (``v = -v``) end.

One :class:`Trace` serves every rule of a shader (:func:`trace_of`, kept
with the analysis like the data flow): the tree is walked once, and
:attr:`Trace.nodes` (every node in pre-order) and :meth:`Trace.leaves`
(memoised) are what the rules iterate instead of walking again.
"""

from __future__ import annotations

import weakref

from ...ast import nodes as ast
from ...collector import paused_collector
from ...semantic.analysis import BUILTIN, FunctionInfo, Symbol

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

_KEEPS_DIRECTION = frozenset({"normalize"})


class Trace:
    """Definitions of the variables of one analysed shader."""

    def __init__(self, analysis, unit: ast.TranslationUnit):
        self.analysis = analysis
        self.unit = unit
        self.values: dict[Symbol, list[ast.Expr]] = {}
        self.opaque: set[Symbol] = set()
        self.returns: dict[int, list[ast.Expr]] = {}
        self.arguments: dict[Symbol, list[ast.Expr]] = {}
        self.parents: dict[int, ast.Node] = {}
        #: Every expression of the unit, parents before children, in source order.
        self.nodes: list[ast.Node] = []
        self._leaves: dict[int, list[tuple[ast.Expr, int]]] = {}
        self._by_kind: dict[type, list[int]] | None = None
        self._of_kinds: dict[tuple, list[ast.Node]] = {}
        self._index()

    def calls(self, *names: str) -> list[ast.Call]:
        """The calls of the built-in (or user) functions ``names``, in source order."""
        return [n for n in self.nodes_of(ast.Call) if n.callee.name in names]

    def nodes_of(self, *kinds: type) -> list[ast.Node]:
        """The expressions of exactly these node types, in the order of
        :attr:`nodes` (each list built once: several rules look for the
        same few kinds among every expression)."""
        known = self._of_kinds.get(kinds)
        if known is None:
            if self._by_kind is None:
                by_kind: dict[type, list[int]] = {}
                for position, node in enumerate(self.nodes):
                    by_kind.setdefault(type(node), []).append(position)
                self._by_kind = by_kind
            positions = sorted(p for kind in kinds for p in self._by_kind.get(kind, ()))
            known = self._of_kinds[kinds] = [self.nodes[p] for p in positions]
        return known

    def _index(self) -> None:
        """Definitions from the analysis, without walking the tree: every
        expression is a key of ``analysis.types``, every variable's
        initialiser hangs off its declaration; only statements are walked
        (for ``return``)."""
        analysis = self.analysis
        symbol_of = analysis.symbol_of
        parameter_symbols: dict[int, Symbol] = {}
        initialised: list[tuple[int, Symbol, ast.Expr]] = []
        for symbol in analysis.symbols:
            declaration = symbol.declaration
            if symbol.kind == "parameter" and declaration is not None:
                parameter_symbols[id(declaration)] = symbol
            elif isinstance(declaration, ast.Declarator) and declaration.initializer is not None:
                initialised.append((declaration.span.start, symbol, declaration.initializer))
        for _, symbol, initializer in sorted(initialised, key=lambda item: item[0]):
            self.values.setdefault(symbol, []).append(initializer)
        for info in analysis.functions:
            if info.definition is not None:
                returns = _returns(info.definition.body)
                if returns:
                    self.returns[id(info)] = returns
        nodes = sorted(analysis.types, key=lambda n: (n.span.start, -n.span.end))
        self.nodes = nodes
        parents = self.parents
        for node in nodes:
            kind = type(node)
            if kind is ast.UnaryOp:
                parents[id(node.operand)] = node
            elif kind is ast.Assignment:
                target = node.target
                if isinstance(target, ast.Identifier):
                    symbol = symbol_of.get(target)
                    if symbol is not None:
                        if node.op == "=":
                            self.values.setdefault(symbol, []).append(node.value)
                        else:
                            self.opaque.add(symbol)
                else:
                    base = target
                    while isinstance(base, (ast.FieldAccess, ast.Index)):
                        base = base.base
                    if isinstance(base, ast.Identifier) and base in symbol_of:
                        self.opaque.add(symbol_of[base])
            elif kind is ast.Call:
                callee = analysis.callee_of.get(node)
                if isinstance(callee, FunctionInfo) and callee.definition is not None:
                    for parameter, argument in zip(callee.definition.prototype.parameters, node.arguments):
                        symbol = parameter_symbols.get(id(parameter))
                        if symbol is not None:
                            self.arguments.setdefault(symbol, []).append(argument)
                    if any(parameter.qualifier != "in" for parameter in callee.parameters):
                        for argument in node.arguments:
                            base = argument
                            while isinstance(base, (ast.FieldAccess, ast.Index)):
                                base = base.base
                            if isinstance(base, ast.Identifier) and base in symbol_of:
                                self.opaque.add(symbol_of[base])

    def parent(self, node: ast.Node) -> Optional[ast.Node]:
        """The unary operator applied to ``node``, if any (the only parents kept)."""
        return self.parents.get(id(node))

    def type(self, node):
        return self.analysis.types.get(node)

    def definitions(self, node: ast.Identifier) -> Optional[list[ast.Expr]]:
        """The values a variable read may hold; None when unknown (an input,
        a uniform, a built-in, an opaque variable)."""
        symbol = self.analysis.symbol_of.get(node)
        if symbol is None or symbol.kind == BUILTIN or symbol in self.opaque:
            return None
        if symbol.kind == "parameter":
            return self.arguments.get(symbol) or None
        if symbol.storage in ("uniform", "attribute", "varying", "in"):
            return None
        return self.values.get(symbol) or None

    def leaves(self, expr: ast.Expr) -> list[tuple[ast.Expr, int]]:
        """The expressions ``expr`` is made of, as ``(node, sign)``: what is
        left after following variables and direction-keeping operations."""
        key = id(expr)
        known = self._leaves.get(key)
        if known is None:
            known = self._leaves[key] = self._find_leaves(expr)
        return known

    def _find_leaves(self, expr: ast.Expr) -> list[tuple[ast.Expr, int]]:
        found: list[tuple[ast.Expr, int]] = []
        stack = [(expr, 1)]
        seen: set[tuple[int, int]] = set()
        while stack:
            node, sign = stack.pop()
            key = (id(node), sign)
            if key in seen:
                continue
            seen.add(key)
            inner = self.step(node)
            if inner is None:
                found.append((node, sign))
                continue
            for child, flip in inner:
                stack.append((child, sign * flip))
        return found

    def step(self, node: ast.Expr) -> Optional[list[tuple[ast.Expr, int]]]:
        """What ``node`` passes on unchanged (with a sign), or None for a leaf."""
        if isinstance(node, ast.Identifier):
            values = self.definitions(node)
            return [(v, 1) for v in values] if values else None
        if isinstance(node, ast.UnaryOp) and node.op in ("+", "-"):
            return [(node.operand, -1 if node.op == "-" else 1)]
        if isinstance(node, ast.FieldAccess):
            base_type = self.type(node.base)
            if base_type is not None and base_type.is_vector:
                return [(node.base, 1)]
            return None
        if isinstance(node, ast.Constructor) and len(node.arguments) == 1:
            argument_type = self.type(node.arguments[0])
            if argument_type is not None and argument_type.is_vector:
                return [(node.arguments[0], 1)]
            return None
        if isinstance(node, ast.Call):
            callee = self.analysis.callee_of.get(node)
            if isinstance(callee, FunctionInfo):
                returned = self.returns.get(id(callee))
                return [(r, 1) for r in returned] if returned else None
            if node.callee.name in _KEEPS_DIRECTION and node.arguments:
                return [(node.arguments[0], 1)]
            return None
        if isinstance(node, ast.BinaryOp) and node.op in ("*", "/"):
            # A positive or unknown scalar factor keeps the direction (``v / length(v)``, ``2.0 * v``).
            left, right = self.type(node.left), self.type(node.right)
            if left is not None and right is not None:
                if right.is_scalar and left.is_vector:
                    return [(node.left, _scalar_sign(self, node.right))]
                if left.is_scalar and right.is_vector and node.op == "*":
                    return [(node.right, _scalar_sign(self, node.left))]
            return None
        if isinstance(node, ast.Conditional):
            return [(node.if_true, 1), (node.if_false, 1)]
        return None


def _scalar_sign(trace: Trace, node: ast.Expr) -> int:
    value = trace.analysis.constants.get(node)
    try:
        return -1 if value is not None and float(value.scalar()) < 0 else 1
    except (TypeError, ValueError, AttributeError):
        return 1


#: The traces of the last shaders whose rules ran (a trace refers to its analysis, so it is not kept for
#: as long as the analysis lives, as the flows of :data:`glslx.rules.flow._FLOWS` are).
_TRACES: list = []
_CACHED = 2


def trace_of(analysis, unit: ast.TranslationUnit) -> Trace:
    """The one :class:`Trace` of an analysed shader, shared by the rules."""
    trace = next((t for a, t in _TRACES if a() is analysis and t.unit is unit), None)
    if trace is None:
        with paused_collector():  # see glslx.collector
            trace = Trace(analysis, unit)
        _TRACES.insert(0, (weakref.ref(analysis), trace))
        del _TRACES[_CACHED:]
    return trace


def _returns(body: ast.Stmt) -> list[ast.Expr]:
    """The values of the ``return`` statements under ``body``, in source order
    (statements only, iteratively)."""
    found: list[ast.Expr] = []
    stack: list = [body]
    while stack:
        node = stack.pop()
        kind = type(node)
        if kind is ast.CompoundStatement or kind is ast.SwitchStatement:
            stack.extend(reversed(node.statements))
        elif kind is ast.ReturnStatement:
            if node.value is not None:
                found.append(node.value)
        elif kind is ast.IfStatement:
            stack.extend(s for s in (node.else_statement, node.then_statement) if s is not None)
        elif kind is ast.ForStatement:
            stack.extend((node.body, node.init))
        elif kind is ast.WhileStatement or kind is ast.DoWhileStatement:
            stack.append(node.body)
    return found
