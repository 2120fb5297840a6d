"""Finding where the interpreter's run of a program first computes NaN or
an infinity.

GLSL 1.10 §4.1.4 leaves the result of an operation undefined where the
maths is (``log2(0.0)``, ``x / 0.0``, ``sqrt(-1.0)``, ``inf * 0.0``), and
an image rendered from such values tells nothing about a translation: one
implementation writes black, another white.  While a :class:`Watch` is
active (:func:`watching`), every operator, built-in call and compound
assignment the interpreter compiles checks its result on the active lanes;
the first one that yields a non-finite value, in execution order, is where
it started (its operands were still finite, or they would have been caught
first).  With it, the watch names the uniforms and attributes that reach
it through the expression, the variables it reads and, from the fragment
stage, the varyings the vertex stage writes (flow-insensitive: any
assignment to a variable counts).

Only the interpreter is watched: it runs the original program, whose
undefined behaviour is what the verdict must not blame on the translation.
"""

from __future__ import annotations

from contextlib import contextmanager

import numpy as np

from ..ast import nodes as ast
from ..ast.visit import walk
from ..records import field, record

#: The watch compiled expressions report to (None: no checks compiled in).
ACTIVE: "Watch | None" = None

WATCHED = (ast.BinaryOp, ast.UnaryOp, ast.Call, ast.Assignment)


@contextmanager
def watching(watch: "Watch | None"):
    """Compile and run with ``watch`` active (None: no checks; nested use
    restores the outer one)."""
    global ACTIVE
    outer, ACTIVE = ACTIVE, watch
    try:
        yield watch
    finally:
        ACTIVE = outer


@record
class Event:
    """One operation that produced a non-finite value."""

    node: object
    compiler: object  # the ShaderCompiler: its analysis and unit
    order: int
    lanes: int = 0
    nan: bool = False
    inf: bool = False


@record
class Watch:
    events: dict = field(default_factory=dict)  # id(node) -> Event

    def reset(self) -> None:
        self.events.clear()

    def wrap(self, run, node, compiler):
        """``run`` (a compiled expression) checking its result."""
        if not isinstance(node, WATCHED) or (isinstance(node, ast.Assignment) and node.op == "="):
            return run

        def checked(ctx):
            value = run(ctx)
            self.inspect(value, ctx, node, compiler)
            return value
        return checked

    def inspect(self, value, ctx, node, compiler) -> None:
        if not isinstance(value, np.ndarray) or value.dtype.kind != "f" or value.ndim == 0 or value.shape[0] != ctx.n:
            return
        flat = value.reshape(ctx.n, -1)
        finite = np.isfinite(flat)
        if finite.all():
            return
        bad = ~finite.all(axis=1)
        if ctx.mask is not None:
            bad &= np.broadcast_to(ctx.mask, bad.shape)
        count = int(bad.sum())
        if not count:
            return
        event = self.events.get(id(node))
        if event is None:
            event = self.events[id(node)] = Event(node, compiler, len(self.events))
        event.lanes += count
        rows = flat[bad]
        event.nan |= bool(np.isnan(rows).any())
        event.inf |= bool(np.isinf(rows).any())

    @property
    def first(self) -> Event | None:
        return min(self.events.values(), key=lambda e: e.order) if self.events else None


def operation_text(node) -> str:
    """``log2()``, ``*``, ``/=``: what the operation is, briefly."""
    if isinstance(node, ast.Call):
        callee = getattr(node.callee, "name", None) or "call"
        return f"{callee}()"
    return getattr(node, "op", type(node).__name__)


@record
class Involved:
    """The program inputs that reach an operation (sorted names)."""

    uniforms: list = field(default_factory=list)  # user uniforms
    attributes: list = field(default_factory=list)  # user attributes (vertex inputs)


def uniforms_involved(node, analysis, unit) -> list[str]:
    """The user uniforms that reach ``node``: read in it, or in any value
    assigned to a local variable it reads (transitively)."""
    return inputs_involved(node, analysis, unit).uniforms


def inputs_involved(node, analysis, unit, vertex=()) -> Involved:
    """The user uniforms and attributes that reach ``node`` of the shader
    ``analysis``/``unit``: read in it, or in any value assigned to a
    variable it reads (a local, a global, a varying the vertex stage
    writes), passed as an argument to a parameter it reads, or returned by
    a user function it calls, transitively and flow-insensitively.

    ``vertex``: the (analysis, unit) of each vertex shader, for a
    fragment-stage ``node``: a varying it reads is followed into the
    values the vertex shaders assign to the varying of that name
    (GLSL 1.10 §4.3.6: "Varying variables provide the interface between
    the vertex shader, the fragment shader, and the fixed functionality
    between them"), so an attribute that reaches the
    fragment stage through a varying counts."""
    uniforms, attributes, varyings = _reach([node], analysis, unit)
    if analysis.stage == "fragment":
        for vertex_analysis, vertex_unit in vertex:
            graph = _Graph(vertex_analysis, vertex_unit)
            roots = [value for symbol, values in graph.assigned.items()
                     if symbol.is_global and symbol.name in varyings for value in values]
            more = _reach(roots, vertex_analysis, vertex_unit, graph)
            uniforms |= more[0]
            attributes |= more[1]
    return Involved(sorted(uniforms), sorted(attributes))


class _Graph:
    """Where the values of a shader's variables come from: symbol -> the
    expressions assigned to it (assignments, initializers, the arguments
    of calls to a function whose parameter it is), and call -> the values
    the called user function returns."""

    def __init__(self, analysis, unit):
        self.symbol_of = symbol_of = analysis.symbol_of
        by_declaration = {id(s.declaration): s for s in analysis.symbols if s.declaration is not None}
        self.assigned: dict = {}
        for n in walk(unit):
            if isinstance(n, ast.Assignment):
                target = _root_symbol(n.target, symbol_of)
                if target is not None:
                    self.assigned.setdefault(target, []).append(n.value)
            elif isinstance(n, ast.Declarator) and getattr(n, "initializer", None) is not None:
                symbol = by_declaration.get(id(n))
                if symbol is not None:
                    self.assigned.setdefault(symbol, []).append(n.initializer)
        self.returned: dict = {}
        for call, callee in analysis.callee_of.items():
            definition = getattr(callee, "definition", None)
            if definition is None:
                continue
            for parameter, argument in zip(definition.prototype.parameters, call.arguments):
                symbol = by_declaration.get(id(parameter))
                if symbol is not None:
                    self.assigned.setdefault(symbol, []).append(argument)
            self.returned[call] = [n.value for n in walk(definition.body)
                                   if isinstance(n, ast.ReturnStatement) and n.value is not None]


def _reach(roots, analysis, unit, graph=None) -> tuple[set, set, set]:
    """(uniforms, attributes, varyings read as stage inputs) reaching ``roots``."""
    graph = graph or _Graph(analysis, unit)
    symbol_of = graph.symbol_of
    inputs = ("attribute", "in") if analysis.stage == "vertex" else ("varying", "in")
    uniforms, attributes, varyings = set(), set(), set()
    seen: set = set()
    todo = list(roots)
    while todo:
        current = todo.pop()
        for n in walk(current):
            if isinstance(n, ast.Call) and n in graph.returned and id(n) not in seen:
                seen.add(id(n))
                todo.extend(graph.returned[n])
            if not isinstance(n, ast.Identifier):
                continue
            symbol = symbol_of.get(n)
            if symbol is None or symbol in seen:
                continue
            seen.add(symbol)
            storage = symbol.storage if symbol.is_global else None
            if storage == "uniform":
                if symbol.kind != "builtin":
                    uniforms.add(symbol.name)
            elif storage in inputs:
                if analysis.stage == "fragment":
                    varyings.add(symbol.name)
                elif symbol.kind != "builtin":
                    attributes.add(symbol.name)
            else:  # a local, a parameter, a plain global, a vertex output: what is assigned to it
                todo.extend(graph.assigned.get(symbol, []))
    return uniforms, attributes, varyings


def _root_symbol(target, symbol_of):
    while not isinstance(target, ast.Identifier):
        inner = getattr(target, "base", None) or getattr(target, "target", None) or getattr(target, "expr", None)
        if inner is None:
            return None
        target = inner
    return symbol_of.get(target)
