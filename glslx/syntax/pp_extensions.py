"""The extensions glslx knows, and the ``#extension`` behaviours.

GLSL 1.10 §3.3: "#extension extension_name : behavior" /
"#extension all : behavior", where behavior is ``require``, ``enable``,
``warn`` or ``disable``.  "If an extension is not supported ... require:
give an error ...; enable: warn ...; warn: warn ...; disable: ..."; for
``all``, only ``warn`` and ``disable`` are allowed.

Each supported extension also defines a macro of its own name with value 1
("Each extension can define its allowed granularity of scope ... the
extension name is defined as a macro", as in the extension specifications).
"""

from __future__ import annotations

from ..version import Version

BEHAVIORS = ("require", "enable", "warn", "disable")

#: name -> (available on desktop GLSL, available on GLSL ES)
KNOWN_EXTENSIONS: dict[str, tuple[bool, bool]] = {
    "GL_ARB_texture_rectangle": (True, False),
    "GL_ARB_draw_buffers": (True, False),
    "GL_ARB_shader_texture_lod": (True, False),
    "GL_ARB_fragment_coord_conventions": (True, False),
    "GL_ARB_explicit_attrib_location": (True, False),
    "GL_ARB_separate_shader_objects": (True, False),
    "GL_ARB_gpu_shader5": (True, False),
    "GL_EXT_gpu_shader4": (True, False),
    "GL_EXT_texture_array": (True, False),
    "GL_OES_standard_derivatives": (False, True),
    "GL_OES_texture_3D": (False, True),
    "GL_OES_EGL_image_external": (False, True),
    "GL_EXT_shader_texture_lod": (False, True),
    "GL_EXT_frag_depth": (False, True),
    "GL_EXT_draw_buffers": (False, True),
}


def is_supported(name: str, version: Version) -> bool:
    """Whether ``name`` is an extension glslx knows for ``version``."""
    where = KNOWN_EXTENSIONS.get(name)
    if where is None:
        return False
    return where[1] if version.is_es else where[0]


def supported_extensions(version: Version) -> list[str]:
    return [name for name in KNOWN_EXTENSIONS if is_supported(name, version)]
