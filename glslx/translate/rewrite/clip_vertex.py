"""``gl_ClipVertex`` -> ``gl_ClipDistance[i] = dot(glx_ClipPlane[i], v)``,
or, where the target has no clip distances, a fragment ``discard``.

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
planes.

GLSL ES 3.00 has no gl_ClipDistance.  Clipping against a plane keeps the
part of a primitive where the distance, interpolated linearly in clip
coordinates, is >= 0 (GL 2.1 §2.12 places the new vertices on the edges
by that interpolation), which is what a fragment sees of a
perspective-correct varying.  So the vertex
stage writes the eight distances into two generated outputs
(``glx_ClipDistance[2]``, four planes each) and the fragment stage
discards where any interpolated distance is negative.  Which planes are
enabled is GL state the shader cannot see: the application sets a
disabled plane to (0, 0, 0, 0), whose distance is 0 and never discards
(uniforms start at zero, so no plane set means no clipping).  The
manifest's ``clip_planes`` says which way the program clips.
"""

from __future__ import annotations

from ..context import ProgramContext, StageContext
from ..manifest import InterfaceEntry
from ..plan import ClipPlan

CLIP_PLANES = 8
_COMPONENTS = "xyzw"


def _defines_main(stage: StageContext) -> bool:
    return any(d.__class__.__name__ == "FunctionDefinition" and d.prototype.name == "main"
               for d in stage.unit.declarations)


def clip_plan(program: ProgramContext) -> ClipPlan | None:
    """How the program clips (None: no vertex shader writes gl_ClipVertex);
    also the manifest's ``clip_planes``."""
    if program.plan.clip_planned:
        return program.plan.clip
    plan = None
    if any(s.builtin("gl_ClipVertex") is not None for s in program.of("vertex")):
        planes = program.fresh("glx_ClipPlane")
        if program.target.HAS_CLIP_DISTANCE:
            plan = ClipPlan(planes, CLIP_PLANES, "gl_ClipDistance",
                            enable="enable GL_CLIP_DISTANCEi for each enabled GL_CLIP_PLANEi")
        else:
            plan = ClipPlan(planes, CLIP_PLANES, "emulated",
                            outputs=program.fresh("glx_ClipDistance"),
                            enable="set the plane of a disabled GL_CLIP_PLANEi to (0, 0, 0, 0)",
                            discard="the fragment stage discards where an interpolated distance is < 0")
    program.plan.clip_planned = True
    program.plan.clip = plan
    return plan


def clip_vertex(stage: StageContext, program: ProgramContext) -> None:
    plan = clip_plan(program)
    if plan is None:
        return
    if stage.stage == "fragment":
        if plan.method == "emulated":
            _discard(stage, plan)
        return
    symbol = stage.builtin("gl_ClipVertex")
    if symbol is None or stage.stage != "vertex":
        return
    new = program.fresh("glx_ClipVertex")
    planes = plan.uniform
    stage.declare(f"vec4 {new};", "global")
    stage.wanted.add("gl_ClipPlane")
    program.plan.clip_planes_full = True
    stage.token("gl_ClipVertex", new)
    for use in symbol.uses:
        stage.replace(use.span, new, token="gl_ClipVertex")
    if plan.method == "emulated" and not program.of("fragment"):
        stage.error("M005", symbol.uses[0].span, f"gl_ClipVertex: {program.target.name} has no gl_ClipDistance, "
                    "and the program has no fragment stage to emulate clipping in",
                    help="translate the fragment shader with it (or let a fragment stage be generated)")
        return
    if plan.method == "emulated":
        distances = plan.outputs
        stage.declare(f"out vec4 {distances}[{CLIP_PLANES // 4}];", "out")
        stage.add_interface("output", InterfaceEntry(name=distances, kind="output", type=f"vec4[{CLIP_PLANES // 4}]",
                                       builtin="gl_ClipVertex",
                                       legacy=f"distance to user clip plane i in {distances}[i / 4][i % 4] "
                                                 "(emulated clipping)"))
        if _defines_main(stage):
            for i in range(CLIP_PLANES):
                stage.epilogue(f"{distances}[{i // 4}].{_COMPONENTS[i % 4]} = dot({planes}[{i}], {new});")
        program.note(f"gl_ClipVertex: {program.target.name} has no gl_ClipDistance; clipping is emulated by a "
                     f"fragment discard: set {planes}[i] to the eye-space plane of each enabled GL_CLIP_PLANEi "
                     "and to (0, 0, 0, 0) for a disabled one")
        return
    if _defines_main(stage):
        for i in range(CLIP_PLANES):
            stage.epilogue(f"gl_ClipDistance[{i}] = dot({planes}[{i}], {new});")
    program.note("gl_ClipVertex: enable GL_CLIP_DISTANCEi for each enabled GL_CLIP_PLANEi and set "
                 f"{planes}[i] to the eye-space plane")


def _discard(stage: StageContext, plan: ClipPlan) -> None:
    distances = plan.outputs
    count = CLIP_PLANES // 4
    stage.declare(f"in vec4 {distances}[{count}];", "in")
    stage.add_interface("input", InterfaceEntry(name=distances, kind="input", type=f"vec4[{count}]",
                                  builtin="gl_ClipVertex",
                                  legacy="interpolated user clip plane distances (emulated clipping)"))
    tests = " || ".join(f"any(lessThan({distances}[{i}], vec4(0.0)))" for i in range(count))
    stage.prologue(f"if ({tests}) discard;")
