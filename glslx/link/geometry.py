"""The vertex -> geometry interface of GL_EXT_geometry_shader4.

EXT_geometry_shader4 (and ARB_geometry_shader4, its promotion) put a
geometry stage between the vertex and the fragment stage:

* "Linking will also fail if the program object contains objects to form a
  geometry shader ..., but no objects to form a vertex shader" (section
  2.15.2; piglit ``no-vertex-shader-*``): L060, an error where the geometry
  shader reads a user-defined input, which nothing else can write.  Where it
  reads built-in inputs only, EXT_separate_shader_objects lets the program
  link ("LinkProgram NO LONGER generates an INVALID_OPERATION if the program
  object has a geometry shader attached and no vertex shader attached as
  long as the geometry shader uses only built-in varying input
  variables"), so L060 is a warning there.  A geometry shader checked on
  its own (no other stage in the program) is not reported: its program is
  not known.
* Each ``varying in`` array reads, per vertex of the input primitive, the
  vertex shader's varying of the same name ("the varying in variables ...
  get the per-vertex values written out by vertex shader varying variables
  of the same names"): its element type is the vertex varying's type, one
  dimension less (``varying in float x[][2]`` reads ``varying float x[2]``;
  piglit ``varying-mismatch``).  An input read but declared nowhere in the
  vertex stage is L061, a type mismatch L062, an input the vertex shader
  declares but never writes L063 (a warning: the value is undefined), and so
  are the built-in inputs ``gl_FrontColorIn[]`` ... whose vertex outputs
  ``gl_FrontColor`` ... are never written (GLSL 1.10 §7.6: "Otherwise,
  behavior is undefined").
* gl_VerticesIn is the vertex count of the input primitive type, which the
  application sets (``glProgramParameteriEXT(program,
  GEOMETRY_INPUT_TYPE_EXT, ...)``): a constant index at or past it, or an
  input sized otherwise, is a link error (piglit ``input-overrun-*``,
  ``2darray-vertex-index-oob``): L064.  Without a known input primitive
  (:class:`~glslx.geometry_layout.GeometryLayout` of the program) only an
  index no primitive has (6 or more) is reported.

The geometry -> fragment side is :mod:`.varyings` and
:mod:`.builtin_varyings` with the geometry stage as the producer.
"""

from __future__ import annotations

from ..diagnostics import Diagnostic, Severity
from ..geometry_layout import MAX_VERTICES_IN
from ..types import ArrayType
from .builtin_varyings import accesses
from .program import globals_by_name, paired_inputs, read_but_not_written
from .report import diagnostic, error, label, start_of, warning
from .type_match import describe_pair, same_type

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:  # the program model imports the link checks
    from ..program import Program

#: Built-in geometry input -> the vertex outputs that feed it.
BUILTIN_INPUTS = {
    "gl_PositionIn": "gl_Position", "gl_PointSizeIn": "gl_PointSize", "gl_ClipVertexIn": "gl_ClipVertex",
    "gl_FrontColorIn": "gl_FrontColor", "gl_BackColorIn": "gl_BackColor",
    "gl_FrontSecondaryColorIn": "gl_FrontSecondaryColor", "gl_BackSecondaryColorIn": "gl_BackSecondaryColor",
    "gl_TexCoordIn": "gl_TexCoord", "gl_FogFragCoordIn": "gl_FogFragCoord",
}


def _geometry_inputs(shaders) -> dict:
    table = globals_by_name(shaders, "varying")
    return {name: kept for name, declared in table.items()
            if (kept := [d for d in declared if "in" in d.qualifiers])}


def _vertex_outputs(shaders) -> dict:
    table = globals_by_name(shaders, "varying")
    for name, declarations in globals_by_name(shaders, "out").items():
        table.setdefault(name, []).extend(declarations)
    return table


def check_geometry_interface(program: Program) -> list[Diagnostic]:
    geometry = program.shaders_of("geometry")
    if not geometry:
        return []
    vertex = program.shaders_of("vertex")
    if not vertex:
        if not program.shaders_of("fragment"):
            return []  # a geometry shader on its own: its program is not known
        shader = next((s for s in geometry if s.analysis.main is not None), geometry[0])
        user_inputs = [d for declared in _geometry_inputs(geometry).values() for d in declared if d.symbol.uses]
        severity = Severity.ERROR if user_inputs else Severity.WARNING
        what = (f"; it reads `{user_inputs[0].symbol.name}`, which only a vertex shader can write" if user_inputs
                else " (it links only where EXT_separate_shader_objects is supported)")
        return [diagnostic("L060", severity, shader, start_of(shader),
                           "the program has a geometry shader but no vertex shader" + what,
                           help="add a vertex shader (EXT_geometry_shader4 §2.15.2: linking fails for a geometry "
                                "shader without a vertex shader)")]
    found: list[Diagnostic] = []
    outputs = _vertex_outputs(vertex)
    for name, geo, writers, declarations, used in paired_inputs(_geometry_inputs(geometry), outputs):
        if writers is None:
            if used:
                found.append(_not_declared(name, geo, vertex))
            continue
        vert = writers[0]
        element = geo.type.element if isinstance(geo.type, ArrayType) else geo.type
        if not same_type(vert.type, element):
            found.append(_type_mismatch(name, vert, geo, element))
            continue
        read = read_but_not_written(declarations, writers)
        if read is not None:
            found.append(_not_written(name, vert, *read))
    found += _builtin_inputs_not_written(geometry, vertex)
    found += _index_overruns(program, geometry)
    return found


def _not_declared(name, geo, vertex) -> Diagnostic:
    use = geo.symbol.uses[0]
    shader = next((s for s in vertex if s.analysis.main is not None), vertex[0])
    element = geo.type.element if isinstance(geo.type, ArrayType) else geo.type
    return error(
        "L061", geo.shader, use.span,
        f"geometry input `{name}` is read but the vertex shader declares no varying `{name}`",
        labels=[label(geo.shader, geo.span, "geometry declaration"),
                label(shader, start_of(shader), f"declare and write `{name}` in this vertex shader")],
        help=f"declare `varying {element} {name};` in the vertex shader and assign it there "
             "(a `varying in` reads the vertex shader's varying of the same name)",
    )


def _type_mismatch(name, vert, geo, element) -> Diagnostic:
    vert_type, geo_type = describe_pair(vert.type, element)
    return error(
        "L062", geo.shader, geo.span,
        f"geometry input `{name}` has elements of {geo_type}, but the vertex shader's varying is {vert_type}",
        labels=[label(vert.shader, vert.span, f"vertex declaration ({vert_type})")],
        help=f"declare `varying in {vert.type} {name}[];` in the geometry shader (one element per vertex)",
    )


def _not_written(name, vert, geo, use) -> Diagnostic:
    return warning(
        "L063", geo.shader, use.span,
        f"geometry input `{name}` is read but the vertex shader never writes `{name}`",
        labels=[label(vert.shader, vert.span, "vertex declaration, never assigned")],
        help=f"assign `{name}` in the vertex shader's `main` (its value is undefined otherwise)",
    )


def _builtin_inputs_not_written(geometry, vertex) -> list[Diagnostic]:
    written = set()
    for shader in vertex:
        written |= set(shader.analysis.builtins_written)
    target = next((s for s in vertex if s.analysis.main is not None), vertex[0])
    found, reported = [], set()
    for shader in geometry:
        for name, _, node, is_read, _ in accesses(shader, BUILTIN_INPUTS):
            source = BUILTIN_INPUTS[name]
            if not is_read or source in written or name in reported:
                continue
            reported.add(name)
            found.append(warning(
                "L063", shader, node.span,
                f"the geometry shader reads `{name}`, which the vertex shader never writes (`{source}`)",
                labels=[label(target, start_of(target), f"write `{source}` in this vertex shader")],
                help=f"write `{source} = ...;` in the vertex shader's main() (GLSL 1.10 §7.6: without it "
                     "the value is undefined)",
            ))
    return found


def _index_overruns(program: Program, geometry) -> list[Diagnostic]:
    layout = getattr(program, "geometry_layout", None)
    count = layout.vertices_in if layout is not None else None
    found = []
    for shader in geometry:
        for symbol, (index, span) in shader.analysis.max_index.items():
            if not _is_per_vertex(symbol):
                continue
            limit = count if count is not None else MAX_VERTICES_IN
            if index >= limit:
                found.append(_overrun(shader, symbol.name, index, span, layout))
        if count is None:
            continue
        for symbol in shader.analysis.user_globals("varying"):
            size = symbol.type.size if isinstance(symbol.type, ArrayType) else None
            if "in" in symbol.qualifiers and size is not None and size != count:
                found.append(error(
                    "L064", shader, symbol.span,
                    f"geometry input `{symbol.name}` has {size} elements, but the input primitive "
                    f"({layout.input}) has {count} vertices",
                    help="leave the input unsized (`[]`) or size it `[gl_VerticesIn]`, or draw the primitive "
                         f"type with {size} vertices"))
    return found


def _is_per_vertex(symbol) -> bool:
    row = getattr(symbol, "row", None)
    if row is not None:
        return getattr(row, "max_size", None) == "gl_VerticesIn"
    return "varying" in symbol.qualifiers and "in" in symbol.qualifiers


def _overrun(shader, name, index, span, layout) -> Diagnostic:
    if layout is not None:
        what = f"the input primitive ({layout.input}) has {layout.vertices_in} vertices"
    else:
        what = f"no input primitive has more than {MAX_VERTICES_IN} vertices"
    return diagnostic(
        "L064", Severity.ERROR, shader, span,
        f"vertex index {index} of `{name}` is out of range: {what}",
        help="index the inputs below gl_VerticesIn (loop `for (int i = 0; i < gl_VerticesIn; i++)`)",
    )
