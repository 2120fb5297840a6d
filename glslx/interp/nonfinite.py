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
first).  With it, the watch names the uniforms that reach it through the
expression and the local variables it reads (flow-insensitive: any
assignment to a local counts).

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


def uniforms_involved(node, analysis, unit) -> list[str]:
    """The user uniforms that reach ``node``: read in it, or in any value
    assigned to a local variable it reads (transitively)."""
    symbol_of = analysis.symbol_of
    assigned: dict = {}
    for n in walk(unit):
        if isinstance(n, ast.Assignment):
            target = _root_symbol(n.target, symbol_of)
            if target is not None:
                assigned.setdefault(target, []).append(n.value)
        elif isinstance(n, ast.Declarator) and getattr(n, "initializer", None) is not None:
            symbol = next((s for s in analysis.symbols if s.declaration is n), None)
            if symbol is not None:
                assigned.setdefault(symbol, []).append(n.initializer)
    found: set[str] = set()
    seen: set = set()
    todo = [node]
    while todo:
        current = todo.pop()
        for n in walk(current):
            if not isinstance(n, ast.Identifier):
                continue
            symbol = symbol_of.get(n)
            if symbol is None or symbol in seen:
                continue
            seen.add(symbol)
            if symbol.is_global and symbol.storage == "uniform" and symbol.kind != "builtin":
                found.add(symbol.name)
            elif not symbol.is_global or symbol.storage not in ("uniform", "attribute", "varying", "in"):
                todo.extend(assigned.get(symbol, []))
    return sorted(found)


def _root_symbol(target, symbol_of):
    while not isinstance(target, ast.Identifier):
        inner = getattr(target, "base", None) or getattr(target, "target", None) or getattr(target, "expr", None)
        if inner is None:
            return None
        target = inner
    return symbol_of.get(target)
