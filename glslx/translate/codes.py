"""Diagnostic codes of the translator (``M0xx``: modernisation).

Each code is stable; a construct that cannot be translated is reported with
one of these and makes ``glslx translate`` exit 1.
"""

from __future__ import annotations

from ..codes import declare

CODES: dict[str, tuple[str, str]] = declare(__name__, {
    "M001": ("untranslatable-shader", "the shader does not compile; it cannot be translated"),
    "M002": ("inactive-branch-not-translated", "not translated: legacy code in an inactive #if branch"),
    "M003": ("unexpanded-macro-not-translated", "not translated: legacy built-in in a macro that is never expanded"),
    "M004": ("no-target-equivalent", "the construct has no equivalent in the target"),
    "M005": ("clip-vertex-unsupported", "gl_ClipVertex has no equivalent in the target (no gl_ClipDistance, "
                                        "no fragment stage to emulate it in)"),
    "M006": ("overlapping-edits", "internal: overlapping edits"),
    "M007": ("stage-not-translated", "a stage of this kind is not translated"),
    "M008": ("unknown-builtin-state", "unknown built-in state; no replacement known"),
    "M009": ("frag-color-and-frag-data", "both gl_FragColor and gl_FragData are written"),
    "M010": ("inexpressible-builtin-read", "a built-in variable is read in a way the translation cannot express"),
    "M011": ("several-shaders-per-stage", "the target links one shader per stage; this program has several"),
    "M012": ("stage-merge-failed", "the shaders of one stage could not be merged into one source"),
    "M013": ("no-main-for-prologue", "statements must run first in main, but the shader defines no main"),
    "M014": ("translation-does-not-compile", "glslx's own check: the translation does not compile in the target"),
    "M015": ("translation-does-not-link", "glslx's own check: the translated program does not link in the target"),
    "M016": ("already-modern", "note: the input already uses a modern GLSL version; nothing to translate"),
    "M030": ("shared-shader-translates-differently",
             "a shader shared by several programs of one run translates differently in each"),
    "M017": ("uniform-initializer-not-expressible", "a uniform initializer the ES target cannot take nor the manifest carry"),
    "M018": ("implicit-conversion-not-expressible", "a 1.20 implicit conversion the ES target cannot spell (an out argument, a macro)"),
    "M065": ("no-geometry-stage-in-target", "the target (GLSL ES 3.00) has no geometry stage"),
    "M066": ("geometry-input-needs-arrays-of-arrays",
             "a geometry input that is an array per vertex needs arrays of arrays (GLSL 4.30) in the target"),
    "M068": ("geometry-input-size-mismatch",
             "a geometry input's declared size is not the vertex count of the input primitive translated for"),
    "M069": ("geometry-vertices-out-unbounded",
             "the max_vertices a geometry translation declares may be fewer than the vertices the shader emits"),
    "M067": ("geometry-stage-not-executed",
             "the interpreter and the GL back end do not execute geometry shaders; nothing was rendered"),
    "M019": ("edit-in-included-file", "a construct to translate lies in an #include'd file or a prelude, "
                                      "which the translation of this file cannot change"),
    "M054": ("input-has-no-main", "no shader of a stage defines main: there is no program to translate"),
    "M055": ("output-indexed-with-variable", "gl_FragData indexed with a variable, which the target's fragment "
                                             "output arrays do not take (ES 3.00)"),
})


#: The translation of several configurations (:mod:`glslx.translate.configurations`).
CONFIGURATION_CODES: dict[str, tuple[str, str]] = declare(__name__, {
    "M050": ("configuration-edits-conflict",
             "two configurations translate the same text differently, and the text cannot be put under #if guards"),
    "M051": ("configuration-does-not-compile",
             "note: a configuration does not compile before translation; the text only it makes active is left as it is"),
    "M052": ("format-of-several-configurations",
             "note: the merged translation of several configurations is not normalised (--format)"),
})


#: The translation of engine preludes (:mod:`glslx.translate.preludes`).
PRELUDE_CODES: dict[str, tuple[str, str]] = declare(__name__, {
    "M053": ("prelude-translates-differently",
             "a prelude shared by several stages or configurations translates differently in each"),
})
