"""``gl_ClipVertex`` -> ``gl_ClipDistance[i] = dot(glx_ClipPlane[i], v)``.

GL 2.1 §2.12: a vertex is inside user clip plane i when ``(p1 p2 p3 p4) .
(xe ye ze we) >= 0`` with the plane in eye coordinates (transformed by the
inverse model-view matrix when glClipPlane was called), and GLSL 1.10 §7.1:
"gl_ClipVertex ... provides a place for vertex shaders to specify a
coordinate to be used with the user clipping planes".  GLSL 1.30 §7.1:
"gl_ClipDistance ... A distance of 0 means the vertex is on the plane,
a positive distance means the vertex is inside".  So the value written to
gl_ClipVertex is kept in a private global and, after the user's ``main``,
``gl_ClipDistance[i] = dot(glx_ClipPlane[i], glx_ClipVertex)`` for every
plane (gl_MaxClipPlanes of GL 3.0: 8); the application enables
GL_CLIP_DISTANCEi where it enabled GL_CLIP_PLANEi and feeds the eye-space
planes.  ES 3.00 has no clip distances: not translatable there.
"""

from __future__ import annotations

from ..context import ProgramContext, StageContext

CLIP_PLANES = 8


def clip_vertex(stage: StageContext, program: ProgramContext) -> None:
    if stage.stage != "vertex":
        return
    symbol = stage.builtin("gl_ClipVertex")
    if symbol is None:
        return
    if not program.target.HAS_CLIP_DISTANCE:
        stage.error("M005", symbol.uses[0].span, f"gl_ClipVertex: {program.target.name} has no gl_ClipDistance",
                    help="clip in the application, or compute a discard in the fragment stage")
        return
    new = program.fresh("glx_ClipVertex")
    planes = program.fresh("glx_ClipPlane")
    stage.declare(f"vec4 {new};", "global")
    stage.wanted.add("gl_ClipPlane")
    program.facts["clip_planes_full"] = True
    stage.token("gl_ClipVertex", new)
    for use in symbol.uses:
        stage.replace(use.span, new, token="gl_ClipVertex")
    if any(d.__class__.__name__ == "FunctionDefinition" and d.prototype.name == "main"
           for d in stage.unit.declarations):
        for i in range(CLIP_PLANES):
            stage.epilogue(f"gl_ClipDistance[{i}] = dot({planes}[{i}], {new});")
    program.note("gl_ClipVertex: enable GL_CLIP_DISTANCEi for each enabled GL_CLIP_PLANEi and set "
                 f"{planes}[i] to the eye-space plane")
