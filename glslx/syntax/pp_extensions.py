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
    "GL_EXT_geometry_shader4": (True, False),
    "GL_ARB_geometry_shader4": (True, False),
    "GL_OES_standard_derivatives": (False, True),
    "GL_OES_texture_3D": (False, True),
    "GL_OES_EGL_image_external": (False, True),
    "GL_OES_EGL_image_external_essl3": (False, True),
    "GL_EXT_shader_texture_lod": (False, True),
    "GL_EXT_frag_depth": (False, True),
    "GL_EXT_draw_buffers": (False, True),
}


#: Extensions whose directive and macro glslx knows but whose language
#: additions it does not check: a shader using them gets false errors, and
#: E401 says so at the directive.
FEATURES_NOT_IMPLEMENTED: dict[str, str] = {}


#: Extensions that bring the language of another: ARB_geometry_shader4 is
#: EXT_geometry_shader4 promoted ("ARB_geometry_shader4 ... is functionally
#: identical to EXT_geometry_shader4" in its language additions: the same
#: ``varying in``/``varying out``, built-ins and functions), so its rows are
#: the EXT rows.
SAME_LANGUAGE = {"GL_ARB_geometry_shader4": "GL_EXT_geometry_shader4"}


def with_same_language(extensions: frozenset[str]) -> frozenset[str]:
    """``extensions`` with the extensions whose language they bring."""
    extra = {SAME_LANGUAGE[name] for name in extensions if name in SAME_LANGUAGE}
    return extensions | extra if extra else extensions


def is_supported(name: str, version: Version) -> bool:
    """Whether ``name`` is an extension glslx knows for ``version``."""
    where = KNOWN_EXTENSIONS.get(name)
    if where is None:
        return False
    return where[1] if version.is_es else where[0]


def is_es_only(name: str) -> bool:
    """Whether glslx knows ``name`` for GLSL ES only (its specification is
    written against "The OpenGL ES Shading Language"): in a file without
    ``#version`` such a directive is evidence of GLSL ES 1.00
    (:func:`glslx.frontend.preprocess_with`, note P080).

    >>> is_es_only("GL_OES_standard_derivatives"), is_es_only("GL_ARB_texture_rectangle"), is_es_only("GL_FOO")
    (True, False, False)
    """
    return KNOWN_EXTENSIONS.get(name) == (False, True)


#: What the other dialect has in place of an extension glslx knows for one
#: dialect only, for P042/P045 (a WebGL header read as desktop GLSL, a
#: desktop extension in an ES file).  GLSL 1.10 §8.8 has ``dFdx``,
#: ``dFdy`` and ``fwidth`` in the fragment language; §7.2 ``gl_FragDepth``
#: and ``gl_FragData``; §4.1 ``sampler3D``; §8.7 ``texture2DLod`` in the
#: vertex language only.  GLSL ES 1.00 §7.2 has ``gl_FragData``.
OTHER_DIALECT: dict[str, str] = {
    "GL_OES_standard_derivatives": "dFdx, dFdy and fwidth are core",
    "GL_OES_texture_3D": "sampler3D and texture3D are core",
    "GL_EXT_frag_depth": "gl_FragDepth is core",
    "GL_EXT_draw_buffers": "gl_FragData is core",
    "GL_EXT_shader_texture_lod": "its desktop counterpart is GL_ARB_shader_texture_lod",
    "GL_ARB_shader_texture_lod": "its GLSL ES counterpart is GL_EXT_shader_texture_lod",
    "GL_ARB_draw_buffers": "gl_FragData is core",
}


def other_dialect_reason(name: str, version: Version, explicit: bool) -> tuple[str, str] | None:
    """Why ``name`` is not supported for ``version`` when glslx knows it for
    the other dialect: (message, help) for P042/P045, or None when the
    name is unknown to both.  ``explicit``: the file has ``#version``
    (else it is read as ``version`` without one: GLSL 1.10 §3.3 "Shaders
    that do not include a #version directive will be treated as targeting
    version 1.10"; GLSL ES 1.00 §3.4, "... version 1.00")."""
    where = KNOWN_EXTENSIONS.get(name)
    if where is None or (where[1] if version.is_es else where[0]):
        return None
    dialect = "desktop GLSL" if version.is_es else "GLSL ES"
    shown = f"GLSL ES {version.number / 100:.2f}" if version.is_es else f"desktop GLSL {version.number / 100:.2f}"
    written = "100" if version.number == 100 else str(version)
    read = f"this file is {shown} (#version {written})" if explicit else \
        f"this file is read as {shown} (no #version)"
    extra = OTHER_DIALECT.get(name)
    message = f"`{name}` is a {dialect} extension; {read}" + (f", where {extra}" if extra and "core" in extra else "")
    if version.is_es:
        fix = "remove the directive, or write a desktop #version (for example `#version 120`)"
        if not explicit:
            fix = "remove the directive, or write `#version 110` or pass --default-version 110 to read the file as desktop GLSL"
    else:
        fix = "write `#version 100` to read the file as GLSL ES 1.00"
        if not explicit:
            fix = "write `#version 100` first or pass --default-version 100 to read the file as GLSL ES 1.00"
        if extra and "core" in extra:
            fix += "; for desktop GLSL only, remove the directive"
    if extra and "core" not in extra:
        fix += f" ({extra})"
    return message, fix


def supported_extensions(version: Version) -> list[str]:
    return [name for name in KNOWN_EXTENSIONS if is_supported(name, version)]


def enabled_by_default(version: Version) -> frozenset[str]:
    """Extensions in force before any ``#extension`` line.

    GL_ARB_texture_rectangle on desktop GLSL below 1.40 (where the types
    are core): the extension was written before the ``#extension``
    mechanism existed, and its issue 15 resolves that the rectangle
    samplers and ``texture2DRect*`` functions are usable without a
    directive; Mesa (``ARB_texture_rectangle_enable`` is on by default in
    a compatibility context) and ANGLE (its ARB_texture_rectangle compiler
    test "NewTypeAndBuiltinsWithoutExtensionDirective") accept such
    shaders.  ``#extension GL_ARB_texture_rectangle : disable`` and
    ``#extension all : disable`` still turn it off.
    """
    if version.is_desktop and version.number < 140:
        return frozenset({"GL_ARB_texture_rectangle"})
    return frozenset()


def enabled_extensions(directives, version: Version) -> frozenset[str]:
    """The extensions in force after ``directives`` (in source order).

    GLSL 1.10 §3.3: "The initial state of the compiler is as if the
    directive ``#extension all : disable`` was issued"; "require: Behave as
    specified by the extension extension_name"; "enable: Behave as
    specified by the extension"; "warn: Behave as specified by the
    extension extension_name, except issue warnings on any detectable use
    of that extension"; "disable: Behave (including issuing errors and
    warnings) as if the extension extension_name is not part of the
    language definition"; "If all is specified, then the compiler must
    warn on all usage of any extension" (``all : warn``, which glslx reads
    as enabling every extension it supports for the version, as Mesa
    does) and ``all : disable`` disables every one.  "The order of
    directives matters in setting the behavior for each extension:
    Directives that occur later override those seen earlier."

    ``directives`` are :class:`ExtensionDirective` records or plain names
    (read as ``enable``).
    """
    enabled = set(enabled_by_default(version))
    for directive in directives or ():
        name = getattr(directive, "name", directive)
        behavior = getattr(directive, "behavior", "enable")
        if name == "all":
            if behavior == "disable":
                enabled.clear()
            elif behavior == "warn":
                enabled.update(supported_extensions(version))
        elif behavior == "disable":
            enabled.discard(name)
        elif behavior in ("require", "enable", "warn"):
            enabled.add(name)
    return frozenset(enabled)


def warned_extensions(directives, version: Version) -> frozenset[str]:
    """The enabled extensions whose last directive (own or ``all``) is ``warn``."""
    warned: set[str] = set()
    for directive in directives or ():
        name = getattr(directive, "name", directive)
        behavior = getattr(directive, "behavior", "enable")
        if name == "all":
            warned = set(supported_extensions(version)) if behavior == "warn" else set()
        elif behavior == "warn":
            warned.add(name)
        else:
            warned.discard(name)
    return frozenset(warned) & enabled_extensions(directives, version)
