"""The data flow of a checked shader, computed once and shared by every
rule that reads it: the facts are defined in :mod:`glslx.rules.dataflow`,
the evaluator in :mod:`glslx.rules.flow_eval`; this module runs the two
passes (the second seeded with the roles the first inferred for the
stage's inputs) and keeps the flows of the last shaders."""

from __future__ import annotations

import weakref

from ..ast import nodes as ast
from ..collector import paused_collector
from ..semantic.analysis import Analysis, Symbol
from .dataflow import CLIP_SPACE, NORMAL, POSITION_DIVIDED, POSITION_HOMOGENEOUS, PROJECTIVE, Facts, Flow
from .flow_eval import Evaluator

__all__ = ["flow_of"]


#: The flows computed for each analysis, by the key of their upstream facts,
#: for as long as the analysis lives (weak keys: a flow refers to the
#: shader's nodes and symbols, never to its analysis, so nothing here keeps
#: a shader alive).  A fragment shader's rules read the flow of the vertex
#: shader before it, which that shader's own rules read too, in either order.
_FLOWS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def flow_of(analysis: Analysis, unit: ast.TranslationUnit, upstream: dict[Symbol, Facts] | None = None) -> Flow:
    """The data flow of a checked shader (computed once per analysis and
    shared by every rule); ``upstream``: facts of its inputs written by the
    previous stage of its program (:mod:`glslx.rules.upstream`)."""
    key = frozenset(upstream.items()) if upstream else None
    flows = _FLOWS.get(analysis)
    if flows is None:
        flows = _FLOWS[analysis] = {}
    flow = flows.get(key)
    if flow is None:
        with paused_collector():
            flow = flows[key] = _evaluate(analysis, unit, dict(upstream or {}))
    return flow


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
        seeds[symbol] = seeds.get(symbol, frozenset()) | {PROJECTIVE, CLIP_SPACE}
    return seeds
