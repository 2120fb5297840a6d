"""Resources a program uses against the minimums its language guarantees.

GLSL 1.10/1.20 §7.4 and ES 1.00 §7.4 list built-in constants
(``gl_MaxVertexAttribs``, ``gl_MaxVaryingFloats`` / ``gl_MaxVaryingVectors``,
``gl_MaxVertexUniformComponents`` / ``...Vectors``, ``gl_MaxTextureImageUnits``
...) whose values are "implementation dependent" with the listed value as
the minimum: every conformant implementation offers at least that much, and
many offer more.  A program within the minimums links everywhere; one above
them links only where the implementation is larger.  No conformant
implementation must reject it, so these findings (L050-L053) give the
count and the minimum and are never errors: warnings in ES 1.00, notes in
desktop GLSL (see :func:`_finding`).  (A constant index past
a built-in array's minimum size, ``gl_TexCoord[9]``, is a compile error
already: E112.)

What is counted is what the program actively uses: user attributes read by
the vertex stage, user varyings read by the fragment stage, user uniforms
and samplers used in the stage.  Built-in state (``gl_ModelViewMatrix``,
``gl_Color``) is left out: implementations account for it differently.
Desktop limits count components (floats); ES counts vectors, with the
packing of ES 1.00 Appendix A §7 ("Counting of Varyings and Uniforms")
approximated: 4- and 3-wide items take a row each (a float may fill a 3-wide
row's last column), 2-wide items share rows in pairs, floats fill what is
left, four to a row.
"""

from __future__ import annotations

import math

from ..builtins.constants import constant_value
from ..diagnostics import Diagnostic, Severity
from ..frontend import FrontEnd
from ..types import ArrayType, MatrixType, StructType, Type
from .report import diagnostic, label

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:  # the program model imports the link checks
    from ..program import Program


def check_resource_limits(program: Program) -> list[Diagnostic]:
    version = program.version
    if version is None or (not version.is_es and version.number > 120):
        return []
    found: list[Diagnostic] = []
    found += _attributes(program, version)
    found += _varyings(program, version)
    for stage in ("vertex", "fragment"):
        found += _uniforms(program, version, stage)
    found += _samplers(program, version)
    return found


# -- the resources -----------------------------------------------------------

def _active(shaders: list[FrontEnd], storage: str, *, read: bool = False) -> list[tuple[FrontEnd, object]]:
    """(shader, symbol) of the used user globals of ``storage``, one per name."""
    seen: dict[str, tuple[FrontEnd, object]] = {}
    for shader in shaders:
        for symbol in shader.analysis.user_globals(storage):
            used = any(u.is_read for u in symbol.uses) if read else bool(symbol.uses)
            if used and symbol.name not in seen:
                seen[symbol.name] = (shader, symbol)
    return list(seen.values())


def _attributes(program: Program, version) -> list[Diagnostic]:
    limit = constant_value("gl_MaxVertexAttribs", version)
    active = _active(program.shaders_of("vertex"), "attribute")
    # 1.10 §4.3.3: a matrix attribute takes one location per column.
    used = sum(_columns(symbol.type) for _, symbol in active)
    if limit is None or used <= limit:
        return []
    return [_finding(version, "L050", active, f"the vertex stage uses {used} attribute locations; "
                     f"gl_MaxVertexAttribs is only guaranteed to be {limit}",
                     "attribute", "pack attributes together (two vec2 in one vec4), or derive values in the shader")]


def _varyings(program: Program, version) -> list[Diagnostic]:
    if not program.has_stage("vertex") or not program.has_stage("fragment"):
        return []
    active = _active(program.shaders_of("fragment"), "varying", read=True)
    if version.is_es:
        limit, used, unit = constant_value("gl_MaxVaryingVectors", version), _vectors(active), "vectors"
        name = "gl_MaxVaryingVectors"
    else:
        limit, used, unit = constant_value("gl_MaxVaryingFloats", version), _components(active), "floats"
        name = "gl_MaxVaryingFloats"
    if limit is None or used <= limit:
        return []
    return [_finding(version, "L051", active, f"the program's varyings take {used} {unit}; {name} is only "
                     f"guaranteed to be {limit}", "varying",
                     "pack varyings into fewer vectors, or compute values in the fragment shader")]


def _uniforms(program: Program, version, stage: str) -> list[Diagnostic]:
    active = [(s, sym) for s, sym in _active(program.shaders_of(stage), "uniform")
              if not _samplers_in(sym.type)]
    title = "Vertex" if stage == "vertex" else "Fragment"
    if version.is_es:
        name = f"gl_Max{title}UniformVectors"
        limit, used, unit = constant_value(name, version), _vectors(active), "vectors"
    else:
        name = f"gl_Max{title}UniformComponents"
        limit, used, unit = constant_value(name, version), _components(active), "components"
    if limit is None or used <= limit:
        return []
    return [_finding(version, "L052", active, f"the {stage} stage's uniforms take {used} {unit}; {name} is only "
                     f"guaranteed to be {limit}", "uniform",
                     "move large tables into a texture, or share vectors between uniforms")]


def _samplers(program: Program, version) -> list[Diagnostic]:
    found: list[Diagnostic] = []
    combined: list[tuple[FrontEnd, object]] = []
    total = 0
    for stage, name in (("vertex", "gl_MaxVertexTextureImageUnits"), ("fragment", "gl_MaxTextureImageUnits")):
        active = [(s, sym) for s, sym in _active(program.shaders_of(stage), "uniform") if _samplers_in(sym.type)]
        used = sum(_samplers_in(sym.type) for _, sym in active)
        combined += active
        total += used
        limit = constant_value(name, version)
        if limit is not None and used > limit:
            if limit == 0:  # vertex texture fetch is optional
                advice = ("vertex texture fetch is optional in this version: check that the target GL reports "
                          "GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS > 0, or sample in the fragment stage")
            else:
                advice = "combine textures into an atlas, or sample some in the other stage"
            found.append(_finding(version, "L053", active, f"the {stage} stage uses {used} sampler{'s' if used != 1 else ''}; "
                                  f"{name} is only guaranteed to be {limit}", "sampler", advice))
    limit = constant_value("gl_MaxCombinedTextureImageUnits", version)
    if not found and limit is not None and total > limit:
        found.append(_finding(version, "L053", combined, f"the program uses {total} samplers; "
                              f"gl_MaxCombinedTextureImageUnits is only guaranteed to be {limit}", "sampler",
                              "combine textures into an atlas, or use fewer texture units"))
    return found


# -- sizes -------------------------------------------------------------------

def _columns(t: Type) -> int:
    if isinstance(t, ArrayType):
        return (t.size or 1) * _columns(t.element)
    if isinstance(t, MatrixType):
        return t.cols
    return 1


def _samplers_in(t: Type) -> int:
    if isinstance(t, ArrayType):
        return (t.size or 1) * _samplers_in(t.element)
    if isinstance(t, StructType):
        return sum(_samplers_in(f.type) for f in t.fields)
    return 1 if t.is_sampler else 0


def _widths(t: Type) -> list[int]:
    """The vector widths ``t`` occupies: one entry per row-sized item."""
    if isinstance(t, ArrayType):
        return _widths(t.element) * (t.size or 1)
    if isinstance(t, StructType):
        return [w for f in t.fields for w in _widths(f.type)]
    if isinstance(t, MatrixType):
        return [t.rows] * t.cols
    if t.is_sampler:
        return []
    return [max(1, t.components)]


def _components(active) -> int:
    return sum(sum(_widths(symbol.type)) for _, symbol in active)


def _vectors(active) -> int:
    widths = [w for _, symbol in active for w in _widths(symbol.type)]
    fours, threes = widths.count(4), widths.count(3)
    twos, ones = widths.count(2), widths.count(1)
    spare = threes + (2 if twos % 2 else 0)
    return fours + threes + math.ceil(twos / 2) + math.ceil(max(0, ones - spare) / 4)


def _finding(version, code: str, active, message: str, what: str, help: str) -> Diagnostic:
    """A warning in ES 1.00, whose minimums are what many devices (WebGL
    among them) really offer; a note in desktop GLSL 1.10/1.20, whose GL 2.0
    minimums (two texture units, 64 fragment uniform components) every
    desktop driver of the last fifteen years exceeds many times over, so a
    finding there is information for a port to old hardware, not a defect."""
    shader, symbol = active[-1]
    labels = [label(s, sym.span, f"{what} `{sym.name}`") for s, sym in active[:-1][:8]]
    severity = Severity.WARNING if version.is_es else Severity.NOTE
    return diagnostic(code, severity, shader, symbol.span, message, labels=labels,
                      help=f"{help}; the program runs only where the implementation's limit is larger")
