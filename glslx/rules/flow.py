"""The data flow of a checked shader, computed once and shared by every
rule that reads it: the facts are defined in :mod:`glslx.rules.dataflow`,
the evaluator in :mod:`glslx.rules.flow_eval`; this module runs the two
passes (the second seeded with the roles the first inferred for the
stage's inputs) and keeps the flows of the last shaders."""

from __future__ import annotations

import gc
import weakref

from ..ast import nodes as ast
from ..semantic.analysis import Analysis, Symbol
from .dataflow import NORMAL, POSITION_DIVIDED, POSITION_HOMOGENEOUS, PROJECTIVE, Facts, Flow
from .flow_eval import Evaluator

__all__ = ["flow_of", "paused_collector"]


#: The flows of the last shaders whose rules ran (a few, not every shader of a
#: run: the rules of one shader run together, and a flow kept for every file
#: of a large check only makes the garbage collector's work grow; a fragment
#: shader's rules also read the flow of the vertex shader before it).
_CACHE: list = []
_CACHED = 3


def flow_of(analysis: Analysis, unit: ast.TranslationUnit, upstream: dict[Symbol, Facts] | None = None) -> Flow:
    """The data flow of a checked shader (computed once per analysis and
    shared by every rule); ``upstream``: facts of its inputs written by the
    previous stage of its program (:mod:`glslx.rules.upstream`)."""
    key = frozenset(upstream.items()) if upstream else None
    flow = next((f for a, k, f in _CACHE if a() is analysis and k == key), None)
    if flow is None:
        with paused_collector():
            flow = _evaluate(analysis, unit, dict(upstream or {}))
        _CACHE.insert(0, (weakref.ref(analysis), key, flow))
        del _CACHE[_CACHED:]
    return flow


class paused_collector:  # noqa: N801 - used as a context manager, like contextlib's
    """Pause Python's cycle collector over a computation that allocates many
    small containers and makes no reference cycles (the data flow's facts
    and summaries, the trace's tables): its passes there find nothing to
    free, and in a large check each pass that reaches the older generations
    also walks every tree and analysis kept so far.  It catches up once
    afterwards.  Left disabled if it was (the caller's choice)."""

    def __enter__(self) -> None:
        self.collecting = gc.isenabled()
        gc.disable()

    def __exit__(self, *exc) -> None:
        if self.collecting:
            gc.enable()


def _evaluate(analysis: Analysis, unit: ast.TranslationUnit, given: dict[Symbol, Facts]) -> Flow:
    evaluator = Evaluator(analysis, unit, given)
    flow = evaluator.run()
    seeds = _seeds_from(flow, analysis)
    for symbol, facts in given.items():
        seeds[symbol] = seeds.get(symbol, frozenset()) | facts
    changed = {symbol for symbol, facts in seeds.items() if given.get(symbol) != facts}
    if changed:
        # The second pass goes on from the first: only the summaries that
        # read a seeded input (or a global that grows) are computed again.
        evaluator.seeds = seeds
        flow = evaluator.run(changed=changed)
    return flow


def _seeds_from(flow: Flow, analysis: Analysis) -> dict[Symbol, Facts]:
    """Roles for user inputs, inferred from how the first pass saw them used."""
    seeds: dict[Symbol, Facts] = {}
    for symbol in flow.normal_inputs:
        seeds[symbol] = frozenset({NORMAL})
    if analysis.stage == "vertex":
        for symbol in flow.position_inputs - flow.normal_inputs:
            size = getattr(symbol.type, "size", 0)
            role = {POSITION_HOMOGENEOUS if size == 4 else POSITION_DIVIDED}
            seeds[symbol] = frozenset(role)
    for symbol in flow.clip_space_inputs:
        # Sent in clip coordinates (normally with w = 1): not a point in space to pass on.
        seeds[symbol] = seeds.get(symbol, frozenset()) | {PROJECTIVE}
    return seeds
