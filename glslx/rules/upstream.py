"""What the previous stage of a linked program wrote to the varyings a shader
reads (not a rule): the data flow's facts across the stage boundary.

GLSL 1.10 §4.3.6: "Varying variables provide the interface between the
vertex shader, the fragment shader, and the fixed functionality between
them. The vertex shader will compute values per vertex ... and write them
to variables declared with the varying qualifier ... the values ... will be
interpolated in a perspective-correct manner ... The fragment shader can
read these varying variables".  So a fragment input carries the facts of
every value the vertex shader (or the geometry shader before it) wrote to
the output of the same name -- a normal, a light direction, a homogeneous
point -- but never :data:`~glslx.rules.dataflow.NORMALIZED`: "interpolate
normals, and then do the lighting computations at the fragment level", and
a blend of unit vectors is shorter than 1 (the evaluator marks every
fragment input :data:`~glslx.rules.dataflow.INTERPOLATED`).  Except where
every vertex wrote the same value: an output made only of uniforms and
constants (``lightDir = normalize(gl_LightSource[0].position.xyz)``, a
directional light) interpolates to itself, since the weights of the
interpolation sum to 1, so it stays unit length
(:data:`~glslx.rules.dataflow.SAME_AT_EVERY_VERTEX`).

The rules get the programs a shader is linked in (:attr:`RuleContext.programs`);
a shader linked in several programs gets the union of what each previous
stage wrote (the facts are "may" facts).  A shader checked alone has no
upstream, and its inputs' roles are inferred from how it uses them, as
before.  Only one stage back is followed: the previous stage is analysed
without its own upstream.
"""

from __future__ import annotations

from ..diagnostics import Label
from ..records import field, record
from .dataflow import (
    CLIP_SPACE,
    DIVIDED_IN_PLACE,
    INPUT,
    LIGHT_DIRECTION,
    NORMAL,
    NORMALIZED,
    POSITION_DIVIDED,
    POSITION_HOMOGENEOUS,
    POSITION_W_UNKNOWN,
    POSITION_XYZ,
    PROJECTIVE,
    SAME_AT_EVERY_VERTEX,
    THROUGH_MATRIX,
    TRANSFORMED_BY_MODELVIEW,
    TRANSFORMED_BY_NORMAL_MATRIX,
    Facts,
)

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

#: The facts a varying keeps from the stage that wrote it: roles, spaces and
#: the form of a point.  Tags name nodes and symbols of the other stage and
#: stay there; unit length does not survive interpolation.
PASSED = frozenset({
    NORMAL, LIGHT_DIRECTION, TRANSFORMED_BY_MODELVIEW, TRANSFORMED_BY_NORMAL_MATRIX, POSITION_HOMOGENEOUS,
    POSITION_W_UNKNOWN, POSITION_XYZ, POSITION_DIVIDED, PROJECTIVE, CLIP_SPACE, THROUGH_MATRIX, DIVIDED_IN_PLACE,
})

_STAGE_BEFORE = {"fragment": ("geometry", "vertex"), "geometry": ("vertex",)}


@record(eq=False)
class Upstream:
    """What the previous stage(s) wrote, by varying name."""

    stage: str
    facts: dict[str, Facts] = field(default_factory=dict)
    #: ``(source, span)`` of each write of the output, in the writing stage.
    writes: dict[str, list] = field(default_factory=dict)
    #: The writing shaders (for :meth:`spaces`).
    shaders: list = field(default_factory=list)
    _spaces: Optional[dict] = None

    def seeds(self, analysis) -> dict:
        """The facts of this shader's inputs (symbols), by the names written upstream."""
        seeds = {}
        for symbol in analysis.inputs:
            facts = self.facts.get(symbol.name)
            if facts:
                seeds[symbol] = facts
        return seeds

    def spaces(self) -> dict[str, frozenset]:
        """The coordinate space (:mod:`glslx.rules.lighting._spaces`) of every
        value written to each output, when all agree; computed on first use."""
        if self._spaces is None:
            from .flow import flow_of
            from .lighting._spaces import Spaces
            from .lighting._trace import trace_of

            found: dict[str, set] = {}
            for front in self.shaders:
                trace = trace_of(front.analysis, front.unit)
                spaces = Spaces(flow_of(front.analysis, front.unit), trace)
                for symbol in front.analysis.outputs:
                    values = None if symbol in trace.opaque else trace.values.get(symbol)
                    if not values:
                        found.setdefault(symbol.name, set()).add(frozenset())
                        continue
                    for value in values:
                        found.setdefault(symbol.name, set()).add(spaces.of(value))
            self._spaces = {name: next(iter(s)) for name, s in found.items() if len(s) == 1 and len(next(iter(s))) == 1}
        return self._spaces

    def labels(self, facts: Facts, wanted: Facts = frozenset(), limit: int = 2) -> list[Label]:
        """Labels at the upstream writes of the inputs ``facts`` derive from
        (those whose written facts include one of ``wanted``, if given)."""
        out: list[Label] = []
        names = sorted({f[1].name for f in facts if isinstance(f, tuple) and f[0] == INPUT})
        for name in names:
            written = self.facts.get(name)
            if written is None or (wanted and not written & wanted) or not self.writes.get(name):
                continue
            source, span = self.writes[name][0]
            out.append(Label(span, f"`{name}` is written here in the {self.stage} shader", source))
            if len(out) >= limit:
                break
        return out


def upstream_of(ctx) -> Optional[Upstream]:
    """The :class:`Upstream` of the shader of ``ctx`` (None when it is not
    linked, or is the first stage); computed once per context."""
    known = ctx.__dict__.get("_upstream", _UNSET)
    if known is _UNSET:
        known = ctx.__dict__["_upstream"] = _compute(ctx)
    return known


_UNSET = object()


def _compute(ctx) -> Optional[Upstream]:
    from .flow import flow_of

    before = _STAGE_BEFORE.get(ctx.stage or "fragment")
    programs = getattr(ctx, "programs", ())
    if not before or not programs:
        return None
    upstream: Optional[Upstream] = None
    for program in programs:
        stage = next((s for s in before if program.has_stage(s)), None)
        if stage is None:
            continue
        for front in program.shaders_of(stage):
            if front.unit is None or front.has_errors:
                continue
            if upstream is None:
                upstream = Upstream(stage)
            if front in upstream.shaders:
                continue
            upstream.shaders.append(front)
            flow = flow_of(front.analysis, front.unit)
            trace = None
            for symbol in front.analysis.outputs:
                written = flow.written.get(symbol, frozenset())
                facts = written & PASSED
                if NORMALIZED in written:
                    if trace is None:
                        from .lighting._trace import trace_of

                        trace = trace_of(front.analysis, front.unit)
                    if same_at_every_vertex(front.analysis, trace, symbol):
                        facts |= {NORMALIZED, SAME_AT_EVERY_VERTEX}
                upstream.facts[symbol.name] = upstream.facts.get(symbol.name, frozenset()) | facts
                writes = upstream.writes.setdefault(symbol.name, [])
                writes += [(front.source, use.span) for use in symbol.uses if use.is_write]
    return upstream


#: Expression nodes looked at, at most, to show an output is the same at every vertex.
_MAX_NODES = 20_000


def same_at_every_vertex(analysis, trace, symbol) -> bool:
    """Whether every value written to the output ``symbol`` is made of
    uniforms and constants only (followed through locals, parameters and
    user functions; a partial write, an input or a built-in that varies --
    ``gl_Vertex``, ``gl_Normal`` -- means no).  Control flow is not looked
    at: a choice between two such values by a per-vertex condition is
    taken for the same value (a finding less, never one more)."""
    from ..ast import nodes as ast
    from ..ast.visit import walk
    from ..semantic.analysis import BUILTIN, FunctionInfo

    if symbol in trace.opaque or not trace.values.get(symbol):
        return False
    work = list(trace.values[symbol])
    seen: set[int] = set()
    looked = 0
    while work:
        for node in walk(work.pop()):
            looked += 1
            if looked > _MAX_NODES:
                return False
            if isinstance(node, ast.Call):
                callee = analysis.callee_of.get(node)
                if isinstance(callee, FunctionInfo):
                    if callee.definition is None:
                        return False
                    if id(callee) not in seen:
                        seen.add(id(callee))
                        work += trace.returns.get(id(callee), [])
                continue
            if not isinstance(node, ast.Identifier):
                continue
            found = analysis.symbol_of.get(node)
            if found is None or found.kind not in ("variable", "parameter", BUILTIN):
                continue
            if found.storage in ("uniform", "const"):
                continue
            if found.kind == BUILTIN or found.storage is not None and found.kind != "parameter":
                return False  # an attribute, a built-in that varies, a stage input or output
            definitions = trace.definitions(node)
            if definitions is None:
                return False
            if id(found) not in seen:
                seen.add(id(found))
                work += definitions
    return True

