"""``#extension`` lines for extensions that are core in the target are dropped.

GLSL 1.40 §3.3 / ES 3.00 §3.4: an extension directive names behaviour the
core language lacks; once the functionality is core (rectangle textures in
1.40, explicit Lod lookups in 1.30, derivatives and 3D textures in ES 3.00)
the directive is redundant and, for ES-only names on desktop, unknown.
A comment on the line stays.

GL_OES_EGL_image_external (``samplerExternalOES``, video frames) is core
nowhere: the ES 3.00 target spells it GL_OES_EGL_image_external_essl3
("the ESSL 3.0 version of OES_EGL_image_external", whose ``texture``
overloads take the sampler), and a desktop target has no external-image
sampler at all, which is M004.
"""

from __future__ import annotations

from ...source import Span
from ..context import ProgramContext, StageContext

#: extension -> (first desktop version where it is core, first ES version)
CORE_SINCE: dict[str, tuple[int | None, int | None]] = {
    "GL_ARB_texture_rectangle": (140, None),
    "GL_ARB_draw_buffers": (110, 300),
    "GL_ARB_shader_texture_lod": (130, 300),
    "GL_EXT_texture_array": (130, 300),
    "GL_EXT_gpu_shader4": (130, 300),
    "GL_ARB_explicit_attrib_location": (330, 300),
    "GL_ARB_uniform_buffer_object": (140, 300),
    "GL_ARB_draw_instanced": (140, 300),
    "GL_EXT_draw_instanced": (140, 300),
    "GL_ARB_fragment_coord_conventions": (150, None),
    # GLSL 1.50 has the geometry stage (in/out arrays, gl_in[], layout);
    # ES 3.00 has none (the translator refuses the stage there, M065).
    "GL_EXT_geometry_shader4": (150, None),
    "GL_ARB_geometry_shader4": (150, None),
    "GL_ARB_shader_bit_encoding": (330, 300),
    "GL_ARB_gpu_shader5": (400, None),
    "GL_ARB_texture_query_lod": (400, None),
    "GL_ARB_shading_language_420pack": (420, None),
    "GL_OES_standard_derivatives": (110, 300),
    "GL_OES_texture_3D": (110, 300),
    "GL_EXT_shader_texture_lod": (130, 300),
    "GL_EXT_frag_depth": (110, 300),
    "GL_EXT_draw_buffers": (110, 300),
    "GL_EXT_shadow_samplers": (110, 300),
}


def is_core(name: str, target) -> bool:
    desktop, es = CORE_SINCE.get(name, (None, None))
    return target.core_since(desktop, es)


def drop_core_extensions(stage: StageContext, program: ProgramContext) -> None:
    text = stage.text
    for directive in stage.pp.extensions:
        if directive.name == "GL_OES_EGL_image_external" and directive.behavior != "disable":
            _external_image(stage, program, directive)
            continue
        if not is_core(directive.name, program.target):
            continue
        start = text.rfind("\n", 0, directive.span.start) + 1
        end = text.find("\n", directive.span.start)
        end = len(text) if end < 0 else end + 1
        line = text[start:end]
        comment = min((i for i in (line.find("//"), line.find("/*")) if i >= 0), default=-1)
        if comment >= 0:
            end = start + comment
        stage.edits.append(_edit(start, end))
        program.note(f"#extension {directive.name} dropped: core in {program.target.name}")


def _external_image(stage: StageContext, program: ProgramContext, directive) -> None:
    target = program.target
    if target.EXTERNAL_IMAGE_EXTENSION is None:
        stage.error("M004", directive.span,
                    f"GL_OES_EGL_image_external: {target.name} has no external-image sampler (samplerExternalOES)",
                    help="translate for 300 es (GL_OES_EGL_image_external_essl3), or sample a sampler2D "
                         "the application fills from the image")
        return
    start = stage.text.find(directive.name, directive.span.start, directive.span.end)
    if start >= 0:
        stage.replace(Span(start, start + len(directive.name)), target.EXTERNAL_IMAGE_EXTENSION)
        program.note(f"#extension {directive.name} -> {target.EXTERNAL_IMAGE_EXTENSION} for {target.name}")


def _edit(start: int, end: int):
    from ...diagnostics import Edit
    return Edit(Span(start, end), "")
