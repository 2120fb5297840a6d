"""Built-in varyings -> matched user ``out`` / ``in`` pairs.

GLSL 1.10 §7.6 gives the vertex stage ``gl_FrontColor gl_BackColor
gl_FrontSecondaryColor gl_BackSecondaryColor gl_TexCoord[] gl_FogFragCoord``
and the fragment stage ``gl_Color gl_SecondaryColor gl_TexCoord[]
gl_FogFragCoord``; all are deprecated in 1.30 and gone from core in 1.40.
The translation declares, in both stages, one user variable per quantity
(``glx_FrontColor`` ...), so the interface matches by name (GLSL 1.50
§4.3.4).  ``gl_TexCoord`` becomes an array sized by the highest index any
stage uses (or its redeclared size; gl_MaxTextureCoords when indexed
dynamically).

Fragment ``gl_Color`` is "the interpolated front or back color, depending on
which face is visible" (GL 2.1 §2.14.1, two-sided lighting in vertex
programs): only when the vertex stage writes a back colour does it become
``(gl_FrontFacing ? glx_FrontColor : glx_BackColor)``.  GL 2.1 §2.14.6
clamps the vertex colour outputs to [0, 1] (GL_CLAMP_VERTEX_COLOR, on by
default); core has no clamping, so colours written are clamped after the
user's ``main`` (clamping after interpolation would give other values).
"""

from __future__ import annotations

from ...ast import nodes as ast
from ...builtins.variables import lookup_variable
from ...version import GLSL_110
from ..context import ProgramContext, StageContext
from ..manifest import InterfaceEntry
from ..plan import VaryingPlan

#: vertex name -> (generated suffix, type, is a colour)
VERTEX_OUT = {
    "gl_FrontColor": ("FrontColor", "vec4", True),
    "gl_BackColor": ("BackColor", "vec4", True),
    "gl_FrontSecondaryColor": ("FrontSecondaryColor", "vec4", True),
    "gl_BackSecondaryColor": ("BackSecondaryColor", "vec4", True),
    "gl_TexCoord": ("TexCoord", "vec4", False),
    "gl_FogFragCoord": ("FogFragCoord", "float", False),
}
LEGACY_VARYINGS = set(VERTEX_OUT) | {"gl_Color", "gl_SecondaryColor"}
MAX_TEXTURE_COORDS = 8
#: what the fragment stage called each one
FRAGMENT_NAME = {"gl_FrontColor": "gl_Color", "gl_BackColor": "gl_Color (back face)",
                 "gl_FrontSecondaryColor": "gl_SecondaryColor",
                 "gl_BackSecondaryColor": "gl_SecondaryColor (back face)"}  # GLSL 1.30 §7.4 minimum of gl_MaxTextureCoords


def redeclared_size(stage: StageContext, name: str) -> int | None:
    for decl in stage.unit.declarations:
        if isinstance(decl, ast.VariableDeclaration):
            for d in decl.declarators:
                if d.name == name and d.array is not None and d.array.sizes and d.array.sizes[0] is not None:
                    return stage.constant_int(d.array.sizes[0])
    return None


def _texcoord_size(stage: StageContext) -> tuple[int, bool]:
    """(size needed, whether the index is dynamic somewhere)."""
    symbol = stage.builtin("gl_TexCoord")
    size = redeclared_size(stage, "gl_TexCoord")
    if symbol is None:
        return (size or 0), False
    top, dynamic = 0, False
    for use in symbol.uses:
        parent = stage.parent(use.node)
        index = stage.constant_int(parent.index) if isinstance(parent, ast.Index) and parent.base is use.node else None
        if index is None:
            dynamic = True
        else:
            top = max(top, index + 1)
    if size is not None:
        return max(size, top), False
    return (MAX_TEXTURE_COORDS if dynamic else top), dynamic


def plan(program: ProgramContext) -> VaryingPlan:
    """The program's built-in varying interface, computed once."""
    if program.plan.varyings is not None:
        return program.plan.varyings
    vertex = [s for s in program.of("vertex")]
    fragment = [s for s in program.of("fragment")]
    geometry = [s for s in program.of("geometry")]
    v_used = {n for s in vertex for n in VERTEX_OUT if s.uses(n)}
    v_written = {n for s in vertex for n in VERTEX_OUT if (sym := s.builtin(n)) is not None and sym.is_written}
    # GL_EXT_geometry_shader4: the geometry stage reads gl_FrontColorIn[] ...
    # (the vertex outputs) and writes gl_FrontColor ... (the fragment inputs);
    # both interfaces carry every quantity either side names.
    g_written = {n for s in geometry for n in VERTEX_OUT if (sym := s.builtin(n)) is not None and sym.is_written}
    v_used |= {n for s in geometry for n in VERTEX_OUT if s.uses(n) or s.uses(n + "In")}
    f_used = {n for s in fragment for n in ("gl_Color", "gl_SecondaryColor", "gl_TexCoord", "gl_FogFragCoord")
              if s.uses(n)}
    names: list[str] = []
    # a back colour is selected against the front one (gl_FrontFacing), so
    # writing only gl_BackColor still declares the front output
    if "gl_FrontColor" in v_used or "gl_Color" in f_used or "gl_BackColor" in v_used:
        names.append("gl_FrontColor")
    if "gl_BackColor" in v_used:
        names.append("gl_BackColor")
    if "gl_FrontSecondaryColor" in v_used or "gl_SecondaryColor" in f_used or "gl_BackSecondaryColor" in v_used:
        names.append("gl_FrontSecondaryColor")
    if "gl_BackSecondaryColor" in v_used:
        names.append("gl_BackSecondaryColor")
    texcoords = 0
    if "gl_TexCoord" in v_used or "gl_TexCoord" in f_used:
        texcoords = max([_texcoord_size(s)[0] for s in vertex + fragment + geometry] + [1])
        if any(s.uses("gl_TexCoordIn") for s in geometry):
            texcoords = max(texcoords, MAX_TEXTURE_COORDS)  # gl_TexCoordIn[i][j]: every set
        names.append("gl_TexCoord")
    if "gl_FogFragCoord" in v_used or "gl_FogFragCoord" in f_used:
        names.append("gl_FogFragCoord")
    result = VaryingPlan(
        names=names,
        texcoords=texcoords,
        new={n: program.fresh("glx_" + VERTEX_OUT[n][0]) for n in names},
        # with a geometry stage, colours are clamped after it ("Geometry
        # shaders are run after vertices are transformed, but prior to color
        # clamping"), not at the vertex stage
        clamp=[] if geometry else [n for n in names if VERTEX_OUT[n][2] and n in v_written],
        two_sided="gl_BackColor" in v_used,
        two_sided_secondary="gl_BackSecondaryColor" in v_used,
        fragment_new={n: program.fresh("glx_Geometry" + VERTEX_OUT[n][0]) for n in names} if geometry else None,
        geometry_clamp=[n for n in names if VERTEX_OUT[n][2] and n in g_written] if geometry else None,
    )
    program.plan.varyings = result
    if result.two_sided or result.two_sided_secondary:
        program.note("two-sided colour: the fragment stage picks front or back colour by gl_FrontFacing "
                     "(GL_VERTEX_PROGRAM_TWO_SIDE is assumed enabled)")
    if (result.clamp or result.geometry_clamp) and program.clamp_colors:
        program.note("vertex colour outputs are clamped to [0, 1] as GL_CLAMP_VERTEX_COLOR did by default")
    return result


def _declaration(new: str, legacy: str, texcoords: int, word: str, stage: StageContext) -> str:
    kind = VERTEX_OUT[legacy][1]
    dims = f"[{texcoords}]" if legacy == "gl_TexCoord" else ""
    return f"{word} {kind} {new}{dims};"


def builtin_varyings(stage: StageContext, program: ProgramContext) -> None:
    if stage.stage not in ("vertex", "fragment"):
        return
    p = plan(program)
    word = "out" if stage.stage == "vertex" else "in"
    names = p.new if stage.stage == "vertex" or p.fragment_new is None else p.fragment_new
    for legacy in p.names:
        new = names[legacy]
        stage.declare(_declaration(new, legacy, p.texcoords, word, stage), word)
        kind = VERTEX_OUT[legacy][1] + (f"[{p.texcoords}]" if legacy == "gl_TexCoord" else "")
        row = lookup_variable(legacy, GLSL_110, "vertex")
        builtin = legacy if word == "out" else FRAGMENT_NAME.get(legacy, legacy)
        stage.add_interface("output" if word == "out" else "input",
                            InterfaceEntry(name=new, kind="output" if word == "out" else "input", type=kind,
                             builtin=builtin, legacy=row.legacy if row else legacy))
    if stage.stage == "vertex":
        for legacy in VERTEX_OUT:
            symbol = stage.builtin(legacy)
            if symbol is None:
                continue
            new = p.new[legacy]
            stage.token(legacy, new)
            for use in symbol.uses:
                stage.replace(use.span, new, token=legacy)
        if program.clamp_colors and _defines_main(stage):
            for legacy in p.clamp:
                new = p.new[legacy]
                stage.epilogue(f"{new} = clamp({new}, 0.0, 1.0);")
        return
    new = p.new if p.fragment_new is None else p.fragment_new
    spelled = {
        "gl_Color": (f"(gl_FrontFacing ? {new['gl_FrontColor']} : {new['gl_BackColor']})"
                     if p.two_sided else new.get("gl_FrontColor")),
        "gl_SecondaryColor": (f"(gl_FrontFacing ? {new['gl_FrontSecondaryColor']} : {new['gl_BackSecondaryColor']})"
                              if p.two_sided_secondary else new.get("gl_FrontSecondaryColor")),
        "gl_TexCoord": new.get("gl_TexCoord"),
        "gl_FogFragCoord": new.get("gl_FogFragCoord"),
    }
    for legacy, text in spelled.items():
        symbol = stage.builtin(legacy)
        if symbol is None or text is None:
            continue
        stage.token(legacy, text)
        for use in symbol.uses:
            stage.replace(use.span, text, token=legacy)


def _defines_main(stage: StageContext) -> bool:
    return any(isinstance(d, ast.FunctionDefinition) and d.prototype.name == "main" for d in stage.unit.declarations)


def remove_redeclarations(stage: StageContext, program: ProgramContext) -> None:
    """GLSL 1.10 §7.6 lets a shader redeclare ``gl_TexCoord[]`` with a size
    (1.30: the colours with an interpolation qualifier); the generated
    declarations replace them, so the redeclaration goes (its size is used)."""
    for decl in stage.unit.declarations:
        if not isinstance(decl, ast.VariableDeclaration) or not decl.declarators:
            continue
        names = [d.name for d in decl.declarators]
        if all(n in LEGACY_VARYINGS for n in names):
            stage.replace(decl.span, "")
            extra = {w for w in decl.type.words if w in ("flat", "smooth", "noperspective")}
            if extra:
                program.note(f"interpolation qualifier {' '.join(sorted(extra))} of {', '.join(names)} "
                             "not carried over")
