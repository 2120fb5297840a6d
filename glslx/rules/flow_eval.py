"""The evaluator behind :func:`glslx.rules.flow.flow_of` (not a rule).

It computes the facts of :mod:`glslx.rules.dataflow` for one shader:
statements with an explicit stack, expressions in post-order (dispatched
on the node type), one summary per function and pattern of argument facts
(kept across rounds while the globals it reads do not grow), struct members
one by one, and the work and call-depth bounds the module docstring of
:mod:`glslx.rules.dataflow` describes.
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..ast.visit import selected_from
from ..semantic.analysis import BUILTIN, Analysis, FunctionInfo, Symbol
from ..types import ERROR_TYPE
from .dataflow import (
    _EMPTY,
    _NOT_A_POINT,
    DIRECT,
    DIVIDED_IN_PLACE,
    FIELDS,
    INPUT,
    INTERPOLATED,
    MEMBER,
    NORMALIZED,
    POSITION_DIVIDED,
    POSITION_HOMOGENEOUS,
    POSITION_XYZ,
    SAME_AT_EVERY_VERTEX,
    THROUGH_MATRIX,
    Facts,
    Flow,
    builtin_facts,
    carried,
    direct_inputs_of,
)
from .flow_ops import OperatorFacts, _fields, _xyz_of

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

_MAX_ROUNDS = 8
_MAX_LOCAL_ITERATIONS = 12
#: The work bound: expression nodes evaluated per expression node of the
#: shader (plus a floor).  Past it, a call reuses the function's latest
#: summary whatever its arguments, so a pathological input (a deep chain of
#: calls each with new argument facts, a huge function) costs linear work.
_WORK_PER_NODE = 40
_WORK_FLOOR = 20_000
#: Calls nested deeper than this are not followed (the evaluator recurses
#: once per call level): the call yields no facts and the flow is bounded.
_MAX_CALL_DEPTH = 100



def _flatten(root: Flow) -> Flow:
    """``root`` with the summaries it includes (transitively) merged in,
    each once: event lists in the order of first inclusion (iterative, so a
    deep call chain does not recurse)."""
    flows: dict[int, Flow] = {id(root): root}
    out = Flow()
    for name in ("dots", "products"):
        items: list = []
        seen = {id(root)}
        stack = [iter(getattr(root, name))]
        while stack:
            item = next(stack[-1], _END)
            if item is _END:
                stack.pop()
            elif isinstance(item, Flow):
                if id(item) not in seen:
                    seen.add(id(item))
                    flows[id(item)] = item
                    stack.append(iter(getattr(item, name)))
            else:
                items.append(item)
        setattr(out, name, items)
    values = out.values
    for flow in flows.values():
        if values.keys().isdisjoint(flow.values):  # another function's nodes: nothing to union
            values.update(flow.values)
        else:
            for node, facts in flow.values.items():
                old = values.get(node)
                values[node] = facts if old is None else old | facts
        for node, facts in flow.position_swizzles.items():
            out.position_swizzles[node] = out.position_swizzles.get(node, frozenset()) | facts
        out.divided |= flow.divided
        out.as_direction |= flow.as_direction
        out.as_point |= flow.as_point
        out.clamped |= flow.clamped
        out.position_inputs |= flow.position_inputs
        out.normal_inputs |= flow.normal_inputs
    return out


_END = object()


# -- the evaluator ------------------------------------------------------------


class _Env(dict):
    """A function's local facts, which remembers whether a variable gained
    facts after it was read: only then can another pass over the body change
    anything (facts only grow), so the fixed point is reached in one pass
    for most bodies instead of a second, confirming one."""

    __slots__ = ("reads", "stale", "members")

    def __init__(self):
        super().__init__()
        self.reads: set = set()
        self.stale = False
        #: The member keys written of each local struct (for :data:`FIELDS`).
        self.members: dict = {}

    def restart(self) -> None:
        self.reads = set()
        self.stale = False


class Evaluator(OperatorFacts):
    def __init__(self, analysis: Analysis, unit: ast.TranslationUnit, seeds: dict[Symbol, Facts],
                 orders: Optional[dict] = None):
        self.analysis = analysis
        self.types = analysis.types
        self.symbol_of = analysis.symbol_of
        #: Each expression root's post-order, shared by the passes over one shader.
        self.orders: dict = {} if orders is None else orders
        self.unit = unit
        self.seeds = seeds
        self.stage = analysis.stage
        self.inputs = set(analysis.inputs)
        self.globals: dict[Symbol, Facts] = {}
        self.memo: dict = {}
        self.active: set[int] = set()
        #: Globals read in this round, and whether one of them grew afterwards.
        self.global_reads: set = set()
        self.globals_stale = False
        #: The globals each summary reads (with its callees'), the set of the
        #: summary being computed, and the globals as the round began.
        self.reads_of: dict[tuple, set] = {}
        self.reading: list[set] = [set()]
        self.snapshot: dict = {}
        #: The ids of the nodes that a plain ``=`` writes (its target, down to
        #: the variable): their facts are recorded, but they are not reads
        #: that anything is computed again for.
        self.written_only: set[int] = set()
        #: Each function's latest summary (what a call past the work bound gets).
        self.latest: dict[int, tuple] = {}
        #: The facts of a read of each user input (for its seed).
        self.input_facts: dict = {}
        #: The member keys written of each global struct (for :data:`FIELDS`).
        self.global_members: dict = {}
        #: The facts of a read of each built-in, by (symbol, facts written, seed).
        self.builtin_reads: dict = {}
        #: Work counters (see :class:`Flow`) and what is left of the work bound.
        self.nodes_evaluated = 0
        self.summaries = 0
        self.budget = _WORK_PER_NODE * len(analysis.types) + _WORK_FLOOR

    # -- driving -----------------------------------------------------------
    def run(self, changed: set = frozenset()) -> Flow:
        """Rounds until every global read saw its final facts; ``changed``:
        symbols whose facts changed since the last run (new seeds)."""
        result = Flow()
        for _ in range(_MAX_ROUNDS):
            self._next_round(changed)
            changed = frozenset()
            self.global_reads = set()
            self.globals_stale = False
            result = Flow()
            first = not self.snapshot
            self._global_initialisers(result)
            if first:
                self.snapshot = {s: f for s, f in self.globals.items() if not isinstance(s, tuple) and s.storage in ("const", "uniform")}
            main = self.analysis.main
            if main is not None:
                result.include(self.call(main, ())[2])
            reached = {key[0] for key in self.memo}
            for info in self.analysis.functions:
                if info.definition is not None and id(info) not in reached:
                    args = tuple(frozenset() for _ in info.parameters)
                    result.include(self.call(info, args)[2])
            if not self.globals_stale or self.budget <= 0:  # every read saw the final facts
                break
        result = _flatten(result)
        result.nodes_evaluated, result.summaries = self.nodes_evaluated, self.summaries
        result.bounded = self.budget <= 0
        result.written = dict(self.globals)
        for symbol, facts in self.globals.items():
            if isinstance(symbol, tuple):  # a struct member's key (MEMBER, symbol, path): not a variable
                continue
            if symbol.kind == BUILTIN and symbol.name == "gl_Position":
                # the inputs gl_Position *is* (up to matrices, a scale, a sum with another vector,
                # vec4(p, 1.0)), not those it merely derives from (a weight `1.0 - uv.y`)
                found = {s for s in direct_inputs_of(facts) if self.is_role_input(s)}
                result.position_inputs |= found
                if THROUGH_MATRIX not in facts:
                    # ``gl_Position = gl_Vertex``: the application sends clip coordinates.
                    result.clip_space_inputs |= found
                    if POSITION_HOMOGENEOUS in facts:
                        result.clip_space_inputs |= {s for s in self.analysis.builtin_symbols
                                                     if s.name == "gl_Vertex"}
        return result

    def _next_round(self, changed) -> None:
        """Keep the summaries of the last round that read no global that grew
        in it: evaluating them again would give the same result (a summary
        depends only on its arguments and the globals it reads, directly or
        through its callees)."""
        changed = set(changed) | {s for s, facts in self.globals.items() if self.snapshot.get(s) is not facts}
        if changed:
            self.memo = {k: v for k, v in self.memo.items() if not self.reads_of[k] & changed}
        self.snapshot = dict(self.globals)

    def _global_initialisers(self, record: Flow) -> None:
        env = _Env()
        for declaration in self.unit.declarations:
            if isinstance(declaration, ast.VariableDeclaration):
                for declarator in declaration.declarators:
                    if declarator.initializer is not None:
                        value = self.expression(declarator.initializer, env, record)
                        self.assign_symbol(self.analysis.symbol_of.get(declarator), value, env, whole=True)

    def call(self, info: FunctionInfo, args: tuple) -> tuple[Facts, tuple, Flow]:
        """Evaluate ``info``'s body for these argument facts: (return, out params, events)."""
        key = (id(info), args)
        known = self.memo.get(key)
        if known is not None:
            self.reading[-1] |= self.reads_of[key]
            return known
        if id(info) in self.active or info.definition is None:
            return frozenset(), tuple(frozenset() for _ in args), Flow()
        if len(self.active) >= _MAX_CALL_DEPTH:
            self.budget = min(self.budget, 0)
            return frozenset(), tuple(frozenset() for _ in args), Flow()
        if self.budget <= 0 and id(info) in self.latest:
            latest_key, latest = self.latest[id(info)]  # past the work bound: no new context
            self.reading[-1] |= self.reads_of[latest_key]
            return latest
        self.summaries += 1
        self.active.add(id(info))
        reads: set = set()
        self.reading.append(reads)
        symbols = [self.analysis.symbol_of.get(p) for p in info.definition.prototype.parameters]
        env = _Env()
        for symbol, parameter, value in zip(symbols, info.parameters, args):
            if symbol is not None and parameter.qualifier != "out":
                fields = _fields(value)
                if fields:  # a struct argument: its members one by one
                    value = value - fields
                    for _, path, facts in fields:
                        key = (MEMBER, symbol, path)
                        env[key] = facts
                        env.members.setdefault(symbol, set()).add(key)
                env[symbol] = value
        returned: Facts = frozenset()
        events = Flow()
        for _ in range(_MAX_LOCAL_ITERATIONS):
            env.restart()
            events = Flow()
            returned = self.body(info.definition.body, env, events)
            if not env.stale or self.budget <= 0:  # no variable grew after a read: another pass would repeat this one
                break
        outs = tuple(env.get(symbol, frozenset()) | self.fields_of(symbol, env) if symbol is not None
                     else frozenset() for symbol in symbols)
        self.active.discard(id(info))
        self.reading.pop()
        self.reading[-1] |= reads
        self.reads_of[key] = reads
        summary = self.memo[key] = (returned, outs, events)
        self.latest[id(info)] = (key, summary)
        return summary

    # -- statements ----------------------------------------------------------
    def body(self, statement: ast.Stmt, env: dict, record: Flow) -> Facts:
        """Evaluate every expression under ``statement``; the union of its returns."""
        returned: Facts = frozenset()
        stack: list = [statement]
        while stack:
            node = stack.pop()
            if isinstance(node, ast.CompoundStatement):
                stack.extend(reversed(node.statements))
            elif isinstance(node, ast.DeclarationStatement):
                if isinstance(node.declaration, ast.VariableDeclaration):
                    for declarator in node.declaration.declarators:
                        if declarator.initializer is not None:
                            value = self.expression(declarator.initializer, env, record)
                            self.assign_symbol(self.analysis.symbol_of.get(declarator), value, env, whole=True)
            elif isinstance(node, ast.ExpressionStatement):
                self.expression(node.expression, env, record)
            elif isinstance(node, ast.IfStatement):
                self.expression(node.condition, env, record)
                stack.extend(s for s in (node.else_statement, node.then_statement) if s is not None)
            elif isinstance(node, ast.ForStatement):
                stack.append(node.body)
                if node.step is not None:
                    stack.append(ast.ExpressionStatement(node.step, node.step.span))
                if node.condition is not None:
                    stack.append(node.condition)
                stack.append(node.init)
            elif isinstance(node, (ast.WhileStatement, ast.DoWhileStatement)):
                stack.extend([node.body, node.condition])
            elif isinstance(node, ast.ConditionDeclaration):
                value = self.expression(node.initializer, env, record)
                self.assign_symbol(self.analysis.symbol_of.get(node), value, env, whole=True)
            elif isinstance(node, ast.SwitchStatement):
                self.expression(node.selector, env, record)
                stack.extend(reversed(node.statements))
            elif isinstance(node, ast.ReturnStatement):
                if node.value is not None:
                    returned |= self.expression(node.value, env, record)
            elif isinstance(node, ast.Expr):
                self.expression(node, env, record)
        return returned

    # -- assignments ----------------------------------------------------------
    def assign_symbol(self, symbol: Optional[Symbol], value: Facts, env: dict, *, whole: bool,
                      prefix: tuple = ()) -> None:
        if symbol is None:
            return
        fields = _fields(value)
        if fields:  # a whole struct: each member keeps its own facts
            value = value - fields
            for _, path, facts in fields:
                self.assign_member((MEMBER, symbol, prefix + path), symbol, facts, env)
        if symbol.is_global or symbol.kind == BUILTIN:
            old = self.globals.get(symbol)
            if old is None or not value <= old:  # a write with no facts still records the symbol as written
                self.globals[symbol] = value if old is None else old | value
                if value and symbol in self.global_reads:
                    self.globals_stale = True
        else:
            old = env.get(symbol)
            if old is None or not value <= old:
                env[symbol] = value if old is None else old | value
                if value and symbol in env.reads:
                    env.stale = True

    def assign_target(self, target: ast.Expr, value: Facts, env: dict) -> None:
        root = target
        member = None
        while isinstance(root, (ast.FieldAccess, ast.Index)):
            if member is None and isinstance(root, ast.FieldAccess) and self.type(root.base).is_struct:
                member = root
            root = root.base
        if isinstance(root, ast.Identifier):
            symbol = self.analysis.symbol_of.get(root)
            prefix = self.member_key(target, symbol)[2] if symbol is not None and root is not target else ()
            if POSITION_DIVIDED in value and _is_point_swizzle(target, self.type(target.base) if root is not target
                                                                else None):
                value = value | {DIVIDED_IN_PLACE}  # `p.xyz = p.xyz / p.w`: p's xyz are in ordinary form now
            self.assign_symbol(symbol, value, env, whole=root is target, prefix=prefix)
            if member is not None and symbol is not None:
                self.assign_member(self.member_key(member, symbol), symbol, value - _fields(value), env)

    def member_key(self, node: ast.FieldAccess, symbol: Symbol) -> tuple:
        """``s.n``, ``lights[i].position``, ``a.b.c`` as (MEMBER, symbol, field path):
        struct members are tracked one by one (array elements are not)."""
        path = []
        current = node
        while isinstance(current, (ast.FieldAccess, ast.Index)):
            if isinstance(current, ast.FieldAccess) and self.type(current.base).is_struct:
                path.append(current.field)
            current = current.base
        return (MEMBER, symbol, tuple(reversed(path)))

    def assign_member(self, key: tuple, symbol: Symbol, value: Facts, env: dict) -> None:
        table = self.globals if symbol.is_global or symbol.kind == BUILTIN else env
        members = self.global_members if table is self.globals else env.members
        members.setdefault(symbol, set()).add(key)
        old = table.get(key)
        if old is None or not value <= old:
            table[key] = value if old is None else old | value
            if value and table is self.globals and key in self.global_reads:
                self.globals_stale = True
            elif value and table is env and key in env.reads:
                env.stale = True

    def fields_of(self, symbol: Symbol, env: dict, prefix: tuple = ()) -> Facts:
        """:data:`FIELDS` facts of the members written below ``prefix`` of
        ``symbol`` (a struct, or an array of structs), read as a whole."""
        is_global = symbol.is_global or symbol.kind == BUILTIN
        keys = (self.global_members if is_global else env.members).get(symbol)
        if not keys:
            return _EMPTY
        table = self.globals if is_global else env
        found = set()
        for key in keys:
            path = key[2]
            if len(path) > len(prefix) and path[:len(prefix)] == prefix:
                if is_global:
                    self.global_reads.add(key)
                    self.reading[-1].add(key)
                else:
                    env.reads.add(key)
                found.add((FIELDS, path[len(prefix):], table.get(key, _EMPTY)))
        return frozenset(found)

    def read_member(self, node: ast.FieldAccess, env: dict) -> Optional[Facts]:
        """The facts written to the struct member ``node`` reads, or None when
        it is not a member of a variable (a call's result, say)."""
        root = selected_from(node.base)
        symbol = self.analysis.symbol_of.get(root) if isinstance(root, ast.Identifier) else None
        if symbol is None:
            return None
        key = self.member_key(node, symbol)
        written_only = id(node) in self.written_only
        if symbol.is_global or symbol.kind == BUILTIN:
            if not written_only:
                self.global_reads.add(key)
                self.reading[-1].add(key)
            return self.globals.get(key)
        if not written_only:
            env.reads.add(key)
        return env.get(key)

    # -- expressions --------------------------------------------------------
    def expression(self, root: ast.Expr, env: dict, record: Flow) -> Facts:
        """The facts of ``root``, evaluating its subexpressions in post-order."""
        order = self.orders.get(root)
        if order is None:
            order = self.orders[root] = _post_order(root)
            self.written_only.update(_plain_targets(order))
        values: dict[ast.Node, Facts] = {}
        handler_of = _HANDLERS.get
        for node in order:
            handler = handler_of(type(node))
            values[node] = _EMPTY if handler is None else handler(self, node, values, env, record)
        # No handler reads the record's facts, so they are merged once here
        # (in the same order); a node seen before in this record is unioned.
        seen = record.values
        if seen.keys().isdisjoint(values):
            seen.update(values)
        else:
            for node, facts in values.items():
                old = seen.get(node)
                seen[node] = facts if old is None else old | facts
        self.nodes_evaluated += len(order)
        self.budget -= len(order)
        return values.get(root, _EMPTY)

    def node_facts(self, node, values: dict, env: dict, record: Flow) -> Facts:
        handler = _HANDLERS.get(type(node))
        return _EMPTY if handler is None else handler(self, node, values, env, record)

    def _identifier(self, node, values, env, record) -> Facts:
        symbol = self.symbol_of.get(node)
        if symbol is None:
            return _EMPTY
        facts = self.read_symbol(symbol, node, env)
        if symbol in env.members or symbol in self.global_members:
            facts = facts | self.fields_of(symbol, env)  # a whole struct: its members' own facts
        return facts

    def _field(self, node, values, env, record) -> Facts:
        facts = self.field(node, values.get(node.base, _EMPTY), record)
        if type(node.base) is not ast.Identifier and type(node.base) is not ast.Index \
                and type(node.base) is not ast.FieldAccess:
            return facts
        if self.type(node.base).is_struct:
            member = self.read_member(node, env)
            if member is not None:  # written member by member: its own facts, not its siblings'
                facts = (facts - carried(values.get(node.base, _EMPTY))) | member
            if self.type(node).is_struct:  # a struct inside a struct, read as a whole
                root = selected_from(node.base)
                symbol = self.analysis.symbol_of.get(root) if isinstance(root, ast.Identifier) else None
                if symbol is not None:
                    facts = facts | self.fields_of(symbol, env, self.member_key(node, symbol)[2])
        return facts

    def _index(self, node, values, env, record) -> Facts:
        base = values.get(node.base, _EMPTY)
        return base if self.type(node.base).is_array else carried(base)

    def _unary(self, node, values, env, record) -> Facts:
        operand = values.get(node.operand, _EMPTY)
        if node.op == "+":
            return operand
        if node.op == "-":  # -p is no longer a point (-myvert is the eye direction)
            if POSITION_XYZ in operand:
                # The view vector ``-p.xyz`` (three.js's ``-mvPosition.xyz``): the
                # direction from the point to the eye, the same for any w > 0.
                record.as_direction |= _xyz_of(operand)
            return operand - _NOT_A_POINT
        if node.op in ("++", "--"):
            return operand - {NORMALIZED}
        return carried(operand)

    def _postfix(self, node, values, env, record) -> Facts:
        return values.get(node.operand, _EMPTY) - {NORMALIZED}

    def _binary(self, node, values, env, record) -> Facts:
        return self.binary(node, values.get(node.left, _EMPTY), values.get(node.right, _EMPTY), record)

    def _assignment(self, node, values, env, record) -> Facts:
        value = values.get(node.value, _EMPTY)
        if node.op != "=":
            value = self.binary(_as_binary(node), values.get(node.target, _EMPTY), value, record)
        self.assign_target(node.target, value, env)
        return value

    def _conditional(self, node, values, env, record) -> Facts:
        return values.get(node.if_true, _EMPTY) | values.get(node.if_false, _EMPTY)

    def _sequence(self, node, values, env, record) -> Facts:
        return values.get(node.expressions[-1], _EMPTY)

    def _constructor(self, node, values, env, record) -> Facts:
        return self.constructor(node, [values.get(a, _EMPTY) for a in node.arguments], record)

    def _call(self, node, values, env, record) -> Facts:
        return self.function_call(node, [values.get(a, _EMPTY) for a in node.arguments], env, record)

    def _carried_operands(self, node, values, env, record) -> Facts:
        return frozenset().union(*(carried(values.get(c, _EMPTY)) for c in _operands(node)))

    def type(self, node):
        return self.types.get(node, ERROR_TYPE)

    def read_symbol(self, symbol: Symbol, node: ast.Identifier, env: dict) -> Facts:
        """The facts of a read of ``symbol`` at ``node``."""
        written_only = id(node) in self.written_only
        if symbol.kind == BUILTIN:
            if not written_only:
                self.global_reads.add(symbol)
                self.reading[-1].add(symbol)
            written, seeded = self.globals.get(symbol), self.seeds.get(symbol)
            key = (symbol, written, seeded)
            facts = self.builtin_reads.get(key)
            if facts is None:
                facts = builtin_facts(symbol.name, self.stage) | (written or _EMPTY) | (seeded or _EMPTY)
                if self.stage == "fragment" and symbol.storage in ("varying", "in"):
                    facts = (facts - {NORMALIZED}) | {INTERPOLATED}
                self.builtin_reads[key] = facts
            return facts
        if symbol in self.inputs:
            if not written_only:
                self.reading[-1].add(symbol)
            key = (symbol, self.seeds.get(symbol))
            facts = self.input_facts.get(key)
            if facts is None:
                facts = {(INPUT, symbol), (DIRECT, symbol)} | self.seeds.get(symbol, frozenset())
                if self.stage == "fragment":
                    if SAME_AT_EVERY_VERTEX not in facts:
                        facts = facts - {NORMALIZED}
                    facts = facts | {INTERPOLATED}
                facts = self.input_facts[key] = frozenset(facts)
            return facts
        if symbol.is_global:
            if not written_only:
                self.global_reads.add(symbol)
                self.reading[-1].add(symbol)
            return self.globals.get(symbol, frozenset())
        if not written_only:
            env.reads.add(symbol)
        return env.get(symbol, frozenset())

    def constant(self, node) -> Optional[float]:
        value = self.analysis.constants.get(node)
        try:
            return float(value.scalar()) if value is not None and value.type.is_scalar else None
        except (TypeError, ValueError, AttributeError):
            return None

    # -- swizzles ---------------------------------------------------------
    def function_call(self, node: ast.Call, args: list[Facts], env: dict, record: Flow) -> Facts:
        callee = self.analysis.callee_of.get(node)
        if isinstance(callee, FunctionInfo):
            returned, outs, events = self.call(callee, tuple(args))
            record.include(events)
            for parameter, argument, out in zip(callee.parameters, node.arguments, outs):
                if parameter.qualifier in ("out", "inout"):
                    self.assign_target(argument, out, env)
            return returned
        tags = _EMPTY
        for argument in args:
            if argument:
                kept = carried(argument)
                if kept:
                    tags = tags | kept if tags else kept
        if callee is None or not hasattr(callee, "name"):
            return tags  # a struct constructor, or unresolved
        return self.builtin_call(node, node.callee.name, args, tags, record)

_HANDLERS = {
    ast.Identifier: Evaluator._identifier,
    ast.FieldAccess: Evaluator._field,
    ast.Index: Evaluator._index,
    ast.UnaryOp: Evaluator._unary,
    ast.PostfixOp: Evaluator._postfix,
    ast.BinaryOp: Evaluator._binary,
    ast.Assignment: Evaluator._assignment,
    ast.Conditional: Evaluator._conditional,
    ast.Sequence: Evaluator._sequence,
    ast.Constructor: Evaluator._constructor,
    ast.Call: Evaluator._call,
    ast.MethodCall: Evaluator._carried_operands,
    ast.InitializerList: Evaluator._carried_operands,
}


def _is_point_swizzle(target, base_type) -> bool:
    """``p.xyz`` (two or three components, no w) of a vec4, as an assignment's target."""
    return (type(target) is ast.FieldAccess and base_type is not None and base_type.is_vector
            and getattr(base_type, "size", 0) == 4 and 2 <= len(target.field) <= 3
            and not set(target.field) & set("wqa"))


def _as_binary(node: ast.Assignment) -> ast.BinaryOp:
    """``a op= b`` as the ``a op b`` it stands for (same operand nodes, so types are known)."""
    return ast.BinaryOp(node.op[:-1], node.target, node.value, node.span)


def _plain_targets(order: list) -> list[int]:
    """The ids of the nodes a plain assignment (``=``) in ``order`` writes:
    its target and, through member selections and indexing, the bases down
    to the variable (an index expression is read, so it is not among them).
    A plain assignment uses only its value's facts: the facts its target
    had before are not read."""
    found: list[int] = []
    for node in order:
        if type(node) is ast.Assignment and node.op == "=":
            target = node.target
            while True:
                found.append(id(target))
                if not isinstance(target, (ast.FieldAccess, ast.Index)):
                    break
                target = target.base
    return found


def _post_order(root) -> list:
    """``root``'s subexpressions in evaluation order (children first), iteratively:
    the reverse of a pre-order that visits the last child first."""
    order: list = []
    stack: list = [root]
    children_of = _CHILDREN.get
    while stack:
        node = stack.pop()
        order.append(node)
        children = children_of(type(node))
        if children is not None:
            stack.extend(children(node))
    order.reverse()
    return order


#: The subexpressions evaluated before a node (post-order children), by node type.
_CHILDREN = {
    ast.UnaryOp: lambda n: (n.operand,),
    ast.PostfixOp: lambda n: (n.operand,),
    ast.BinaryOp: lambda n: (n.left, n.right),
    ast.Assignment: lambda n: (n.target, n.value),
    ast.Conditional: lambda n: (n.condition, n.if_true, n.if_false),
    ast.Sequence: lambda n: n.expressions,
    ast.FieldAccess: lambda n: (n.base,),
    ast.Index: lambda n: (n.base, n.index),
    ast.Call: lambda n: n.arguments,
    ast.Constructor: lambda n: n.arguments,
    ast.MethodCall: lambda n: (n.base, *n.arguments),
    ast.InitializerList: lambda n: n.items,
}


def _operands(node) -> list:
    """The subexpressions evaluated before ``node`` (post-order children)."""
    children = _CHILDREN.get(type(node))
    return [] if children is None else list(children(node))
