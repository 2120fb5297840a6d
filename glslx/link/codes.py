"""Diagnostic codes of the program linker (group ``L``).

A code is never reused: retire a code by leaving its row here and no longer
reporting it.  ``CODES`` maps a code to its kebab-case name and a one-line
summary, like the other phases' tables.
"""

from __future__ import annotations

from ..codes import declare

CODES: dict[str, tuple[str, str]] = declare(__name__, {
    # -- the vertex -> fragment interface (varyings) -----------------------
    "L001": ("varying-not-declared-in-vertex", "the fragment stage reads a varying the vertex stage does not declare"),
    "L002": ("varying-type-mismatch", "a varying has different types or array sizes in the two stages"),
    "L003": ("varying-not-written", "the fragment stage reads a varying the vertex stage never writes"),
    "L004": ("varying-not-read", "the vertex stage writes a varying the fragment stage never reads"),
    "L005": ("invariant-mismatch", "a varying is `invariant` in one stage (or one shader of a stage) only"),
    "L006": ("centroid-mismatch", "a varying is `centroid` in one stage (or one shader of a stage) only"),
    "L007": ("fixed-function-varying-not-written",
             "the fragment stage reads gl_TexCoord, gl_Color, gl_SecondaryColor or gl_FogFragCoord, "
             "which the vertex stage never writes"),
    "L008": ("builtin-invariance-mismatch", "gl_FragCoord/gl_PointCoord invariant without gl_Position/gl_PointSize (ES 1.00)"),
    # -- uniforms ----------------------------------------------------------
    "L010": ("uniform-type-mismatch", "a uniform has different types in two shaders of the program"),
    "L011": ("uniform-precision-mismatch", "a uniform has different precisions in two shaders (GLSL ES)"),
    # -- globals shared by the shaders of one stage -------------------------
    "L020": ("global-type-mismatch", "a global variable has different types in two shaders of one stage"),
    "L021": ("global-initializer-mismatch", "a global variable is initialised to different values"),
    "L022": ("global-non-constant-initializers", "a global variable has initializers in two shaders, not both constant"),
    "L023": ("global-qualifier-mismatch", "a global variable has different storage qualifiers in two shaders"),
    "L024": ("implicit-array-size-mismatch", "an implicitly sized array is indexed past the size another shader of the stage gives it"),
    # -- functions ------------------------------------------------------
    "L030": ("missing-main", "a stage has no `main` function"),
    "L031": ("function-defined-twice", "two shaders of one stage define the same function"),
    "L032": ("unresolved-function", "a function called from `main` is defined in no shader of the stage"),
    # -- stage rules ---------------------------------------------------------
    "L040": ("position-not-written", "the vertex stage never writes gl_Position"),
    "L041": ("fragment-output-conflict-across-shaders", "the fragment stage writes both gl_FragColor and gl_FragData"),
    "L042": ("version-mismatch", "shaders of one program use incompatible GLSL versions"),
    # -- resources against the guaranteed minimums (warnings) ---------------
    "L050": ("attribute-limit", "more attribute locations than gl_MaxVertexAttribs guarantees"),
    "L051": ("varying-limit", "more varying floats/vectors than gl_MaxVaryingFloats/Vectors guarantees"),
    "L052": ("uniform-limit", "more uniform components/vectors than a stage's minimum guarantees"),
    "L053": ("sampler-limit", "more samplers than gl_Max(Vertex|Combined)TextureImageUnits guarantees"),
    # -- the vertex -> geometry interface (GL_EXT_geometry_shader4) ----------
    "L060": ("geometry-without-vertex-shader", "a program has a geometry shader but no vertex shader"),
    "L061": ("geometry-input-not-declared", "a geometry `varying in` is read but the vertex stage declares no varying of its name"),
    "L062": ("geometry-input-type-mismatch", "a geometry `varying in` array's element type differs from the vertex varying's type"),
    "L063": ("geometry-input-not-written", "the geometry stage reads an input whose vertex output is never written (warning)"),
    "L064": ("geometry-input-index-out-of-range", "a geometry input is indexed or sized past the input primitive's vertex count"),
})
