"""A GL_EXT_geometry_shader4 geometry shader -> a GLSL 1.50+ geometry shader.

GLSL 1.50 §4.3.4-4.3.6 and §7.1 have the geometry stage in core, with
other spellings of the same things:

* ``varying in T x[]`` -> ``in T x[N]``, ``varying out T y`` -> ``out T y``
  (a plain ``varying``, read as an output, -> ``out``); an input that is an
  array per vertex (``varying in float x[][2]``) needs arrays of arrays,
  GLSL 4.30: below that target it is M066.
* gl_VerticesIn -> the input primitive's vertex count N, a constant (GLSL
  1.50 has ``gl_in.length()``, but a literal works in array sizes too).
* ``gl_PositionIn[i]`` -> ``gl_in[i].gl_Position`` and ``gl_PointSizeIn[i]``
  -> ``gl_in[i].gl_PointSize`` ("in gl_PerVertex { vec4 gl_Position; float
  gl_PointSize; float gl_ClipDistance[]; } gl_in[];").
* The fixed-function inputs ``gl_FrontColorIn[i]`` ... ``gl_TexCoordIn[i][j]``
  -> ``glx_FrontColor[i]`` ..., inputs named like the translated vertex
  stage's outputs (:mod:`.builtin_varyings`); the outputs ``gl_FrontColor``
  ... -> ``glx_GeometryFrontColor`` ..., which the translated fragment stage
  reads.  gl_ClipVertex / gl_ClipVertexIn have no equivalent here (M004).
* EXT_geometry_shader4 takes the input and output primitive types and the
  maximum vertex count from the API (``glProgramParameteriEXT``); GLSL 1.50
  from ``layout(triangles) in;`` and ``layout(triangle_strip, max_vertices
  = 3) out;``.  The translation writes those lines from the program's
  :class:`~glslx.geometry_layout.GeometryLayout`, and the manifest's
  ``geometry`` entry says which values were given and which assumed: the
  application must draw that primitive type and stop setting the program
  parameters.
* GL 2.1 §2.14.6 clamps colours after the geometry stage: each
  ``EmitVertex()`` becomes a helper that clamps the colours written, then
  emits.

The ES 3.00 target has no geometry stage (M065, in :mod:`glslx.translate.api`).
"""

from __future__ import annotations

from ...ast import nodes as ast
from ...builtins.variables import lookup_variable
from ...geometry_layout import DEFAULT, GeometryLayout
from ...source import Span
from ...types import ArrayType
from ...version import GLSL_110
from ..context import ProgramContext, StageContext
from ..manifest import InterfaceEntry
from .builtin_varyings import VERTEX_OUT, plan
from .geometry_emits import max_emitted
from .varyings import _remove_word

#: built-in input -> the gl_in member it becomes
GL_IN = {"gl_PositionIn": "gl_Position", "gl_PointSizeIn": "gl_PointSize"}
#: built-in input -> the legacy vertex output it reads
FIXED_INPUTS = {name + "In": name for name in VERTEX_OUT}


def layout_of(program: ProgramContext):
    return program.geometry_layout or DEFAULT


def geometry_stage(stage: StageContext, program: ProgramContext) -> None:
    if stage.stage != "geometry":
        return
    layout = _vertices_out(stage, program, layout_of(program))
    count = layout.vertices_in
    stage.declare(f"layout({layout.input}) in;", "layout")
    stage.declare(f"layout({layout.output}, max_vertices = {layout.vertices_out}) out;", "layout")
    arrays_of_arrays = program.target.HAS_ARRAYS_OF_ARRAYS
    _qualifiers(stage, count, arrays_of_arrays)
    symbol = stage.builtin("gl_VerticesIn")
    if symbol is not None:
        stage.token("gl_VerticesIn", str(count))
        for use in symbol.uses:
            stage.replace(use.span, str(count), token="gl_VerticesIn")
    for name, member in GL_IN.items():
        _per_vertex(stage, name, "gl_in", f".{member}")
    for name in ("gl_ClipVertexIn", "gl_ClipVertex"):
        symbol = stage.builtin(name)
        if symbol is not None:
            stage.error("M004", symbol.uses[0].span,
                        f"`{name}` has no equivalent in a {program.target.name} geometry shader",
                        help="write gl_ClipDistance[] from the clip planes in the geometry shader instead")
    p = plan(program)
    for legacy_in, legacy in FIXED_INPUTS.items():
        symbol = stage.builtin(legacy_in)
        if symbol is None:
            continue
        if legacy == "gl_TexCoord" and not arrays_of_arrays:
            stage.error("M066", symbol.uses[0].span,
                        f"`{legacy_in}[][]` needs arrays of arrays (GLSL 4.30) in a {program.target.name} "
                        "geometry shader", help="translate to 450 core, or copy the sets through user varyings")
            continue
        _per_vertex(stage, legacy_in, p.new[legacy], "")
    for legacy in p.names:
        kind = VERTEX_OUT[legacy][1]
        row = lookup_variable(legacy, GLSL_110, "vertex")
        size = f"[{p.texcoords}]" if legacy == "gl_TexCoord" else ""
        if legacy != "gl_TexCoord" or arrays_of_arrays:
            stage.declare(f"in {kind} {p.new[legacy]}[{count}]{size};", "in")
            stage.add_interface("input", InterfaceEntry(name=p.new[legacy], kind="input",
                                                        type=f"{kind}[{count}]{size}", builtin=legacy + "In",
                                                        legacy=row.legacy if row else legacy))
        new = p.fragment_new[legacy]
        stage.declare(f"out {kind} {new}{size};", "out")
        stage.add_interface("output", InterfaceEntry(name=new, kind="output", type=kind + size, builtin=legacy,
                                                     legacy=row.legacy if row else legacy))
        symbol = stage.builtin(legacy)
        if symbol is not None:
            stage.token(legacy, new)
            for use in symbol.uses:
                stage.replace(use.span, new, token=legacy)
    _clamped_emit(stage, program, p)
    program.plan.geometry = layout


def _vertices_out(stage: StageContext, program: ProgramContext, layout: GeometryLayout) -> GeometryLayout:
    """The layout with ``max_vertices`` the most vertices one invocation
    emits (:mod:`.geometry_emits`) where none was given; M069 where glslx
    cannot bound them and assumes, or where the count given is smaller."""
    emitted = max_emitted(stage.unit, layout.vertices_in, stage.constant_int)
    given = "vertices_out" not in layout.assumed
    help = "pass --geometry-vertices-out N: the GEOMETRY_VERTICES_OUT_EXT the application sets"
    if given:
        if emitted is not None and emitted > layout.vertices_out:
            stage.warn("M069", Span(0, 0), f"the geometry shader emits up to {emitted} vertices but the translation "
                       f"declares max_vertices = {layout.vertices_out} (--geometry-vertices-out): a driver "
                       "discards the vertices past it", help=help)
        return layout
    if not emitted:
        if emitted is None:
            stage.warn("M069", Span(0, 0), "glslx cannot bound how many vertices the geometry shader emits "
                       f"(a loop without a constant trip count): the translation declares max_vertices = "
                       f"{layout.vertices_out}, and a driver discards the vertices past it", help=help)
        return layout
    program.note(f"max_vertices = {emitted}: the most vertices one invocation of the geometry shader emits")
    return GeometryLayout(layout.input, layout.output, emitted,
                          tuple(part for part in layout.assumed if part != "vertices_out"))


def _qualifiers(stage: StageContext, count: int, arrays_of_arrays: bool) -> None:
    """``varying in`` -> ``in`` (sized N), ``varying out`` / ``varying`` -> ``out``."""
    for decl in stage.unit.declarations:
        if not isinstance(decl, ast.VariableDeclaration) or "varying" not in decl.type.words:
            continue
        words = decl.type.words
        direction = "in" if "in" in words else "out"
        for q in decl.type.qualifiers:
            if isinstance(q, ast.Qualifier) and q.word == "varying":
                if "in" in words or "out" in words:
                    _remove_word(stage, q.span)
                else:
                    stage.replace(q.span, "out", token="varying")
        for declarator in decl.declarators:
            symbol = stage.analysis.symbol_of.get(declarator)
            if direction == "in" and declarator.array is not None:
                sizes = declarator.array.sizes
                if len(sizes) > 1 and not arrays_of_arrays:
                    stage.error("M066", declarator.name_span,
                                f"geometry input `{declarator.name}` is an array per vertex, which needs arrays "
                                f"of arrays (GLSL 4.30) in {stage.target.name}",
                                help="translate to 450 core, or pass the elements as separate varyings")
                size = stage.constant_int(sizes[0]) if sizes and sizes[0] is not None else None
                if size is not None and size != count:
                    stage.error("M068", declarator.array.span,
                                f"geometry input `{declarator.name}` has {size} elements but the input primitive "
                                f"({layout_of(stage.program).input}) has {count} vertices",
                                help="give --geometry-input the primitive type the shader was written for, or "
                                     "size the input `[]`")
                if sizes and sizes[0] is None:
                    # `in T x[]` is sized by the input layout in GLSL 1.50; the
                    # size is written so every checker indexes it freely
                    inner = "".join(f"[{stage.slice(s.span)}]" for s in sizes[1:] if s is not None)
                    stage.replace(declarator.array.span, f"[{count}]{inner}")
            shown = str(symbol.type) if symbol else None
            if direction == "in" and symbol is not None and isinstance(symbol.type, ArrayType) \
                    and symbol.type.size is None:
                shown = f"{symbol.type.element}[{count}]"  # as the translation sizes it
            stage.add_interface("input" if direction == "in" else "output",
                                InterfaceEntry(name=declarator.name, kind="input" if direction == "in" else "output",
                                               type=shown))


def _per_vertex(stage: StageContext, name: str, new: str, member: str) -> None:
    """``name[i]...`` -> ``new[i]member...``."""
    symbol = stage.builtin(name)
    if symbol is None:
        return
    for use in symbol.uses:
        parent = stage.parent(use.node)
        if not (isinstance(parent, ast.Index) and parent.base is use.node) or use.span.expansion is not None:
            stage.error("M010", use.span, f"`{name}` is used other than as `{name}[vertex]`, which the "
                                          "translation cannot express",
                        help=f"index `{name}` with the vertex number where it is read")
            continue
        stage.replace(use.span, new)
        if member:
            end = parent.span.end
            stage.replace(Span(end, end), member)


def _clamped_emit(stage: StageContext, program: ProgramContext, p) -> None:
    """GL 2.1 §2.14.6: colours are clamped to [0, 1] after the geometry
    stage (GL_CLAMP_VERTEX_COLOR): ``EmitVertex()`` -> a helper that
    clamps the colour outputs written, then emits."""
    written = [legacy for legacy in (p.geometry_clamp or []) if stage.builtin(legacy) is not None]
    if not (program.clamp_colors and written):
        return
    calls = [c for c in stage.nodes(ast.Call) if getattr(c.callee, "name", None) == "EmitVertex"]
    if not calls:
        return
    helper = program.fresh("glx_EmitVertex")
    lines = "".join(f"    {p.fragment_new[n]} = clamp({p.fragment_new[n]}, 0.0, 1.0);\n" for n in written)
    stage.helper(f"void {helper}() {{\n{lines}    EmitVertex();\n}}\n")
    stage.token("EmitVertex", helper)
    for call in calls:
        stage.replace(call.callee.span, helper, token="EmitVertex")
