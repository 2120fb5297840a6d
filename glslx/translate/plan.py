"""The translation plan: what one rewrite computes for the whole program and
others read (sqlglot's optimizer passes share the expression; ours share
this record), and the manifest entries that some of it becomes.

Every part is computed once, by the rewrite that owns it, the first time any
stage asks; ``None`` means "not computed yet".  The records that reach the
manifest (:class:`ClipPlan`, :class:`UniformValue`) serialise with
``to_json``, to exactly the entries :mod:`.manifest` documents.
"""

from __future__ import annotations

from ..records import field, record


@record(eq=False)
class StructPlan:
    """How built-in struct uniforms are spelled (:mod:`.rewrite.builtin_uniforms`)."""

    #: per built-in struct uniform: ``"flat"`` (one uniform per field read) or ``"struct"``
    modes: dict[str, str]
    #: per struct type: the fields read (all of them when the type is named or passed whole)
    fields: dict[str, set[str]]


@record(eq=False)
class VaryingPlan:
    """The program's built-in varying interface (:mod:`.rewrite.builtin_varyings`)."""

    #: the legacy built-in varyings the translation declares, in order
    names: list[str]
    #: the size of the gl_TexCoord replacement (0: none)
    texcoords: int
    #: legacy name -> the new output/input name
    new: dict[str, str]
    #: the colours the vertex stage writes, clamped as GL_CLAMP_VERTEX_COLOR does
    clamp: list[str]
    two_sided: bool
    two_sided_secondary: bool
    #: with a geometry stage: legacy name -> the geometry output / fragment
    #: input name (``new`` is then the vertex output / geometry input); the
    #: colours the geometry stage writes, clamped before each EmitVertex()
    fragment_new: dict[str, str] | None = None
    geometry_clamp: list[str] | None = None


@record(eq=False)
class ClipPlan:
    """How gl_ClipVertex clipping is expressed (:mod:`.rewrite.clip_vertex`);
    the manifest's ``clip_planes``."""

    uniform: str
    count: int
    #: ``"gl_ClipDistance"`` or ``"emulated"``
    method: str
    enable: str
    #: the emulation's interpolated distances (emulated only)
    outputs: str | None = None
    #: what the fragment stage does (emulated only)
    discard: str | None = None

    def to_json(self) -> dict:
        entry: dict = {"uniform": self.uniform, "count": self.count, "method": self.method}
        if self.outputs is not None:
            entry["outputs"] = self.outputs
        entry["enable"] = self.enable
        if self.discard is not None:
            entry["discard"] = self.discard
        return entry


@record(eq=False)
class UniformValue:
    """The initial value of a uniform the target cannot initialise
    (:mod:`.rewrite.uniform_initializers`); one of the manifest's
    ``uniform_values``."""

    stage: str
    name: str
    type: str
    #: the components, flattened in GL upload order
    value: list

    def to_json(self) -> dict:
        return {"stage": self.stage, "name": self.name, "type": self.type, "value": self.value}


@record(eq=False)
class TranslationPlan:
    """What the rewrites compute for the whole program."""

    #: wanted ``glx_`` name -> the name given (:meth:`.context.ProgramContext.fresh`)
    fresh: dict[str, str] = field(default_factory=dict)
    #: vertex input -> location, over every vertex shader (:mod:`.rewrite.attributes`)
    locations: dict[str, int] | None = None
    structs: StructPlan | None = None
    varyings: VaryingPlan | None = None
    #: whether the clip plan is computed yet (``clip`` may be None once it is)
    clip_planned: bool = False
    clip: ClipPlan | None = None
    #: gl_ClipPlane is declared whole (gl_ClipVertex needs every plane)
    clip_planes_full: bool = False
    #: uniform or varying name -> the largest size any stage implies (:mod:`.rewrite.implicit_arrays`)
    implicit_array_sizes: dict[str, int] | None = None
    uniform_values: list[UniformValue] = field(default_factory=list)
    #: the geometry stage's layout the translation wrote (:mod:`.rewrite.geometry`)
    geometry: object = None
