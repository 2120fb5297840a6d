"""Texture lookup functions, as table rows.

* GLSL 1.10 / 1.20 §8.7: ``texture1D* texture2D* texture3D* textureCube*
  shadow1D* shadow2D*``.  "The bias parameter is not accepted in a vertex
  shader" (bias forms: fragment only) and "The built-ins suffixed with Lod
  are allowed only in a vertex shader".
* GLSL ES 1.00 §8.7: only ``texture2D texture2DProj texture2DLod
  texture2DProjLod textureCube textureCubeLod``, with the same bias / Lod
  stage rules.  Extensions: GL_OES_texture_3D (``texture3D*``),
  GL_EXT_shader_texture_lod (``*LodEXT``, ``*GradEXT`` in fragment shaders),
  GL_EXT_shadow_samplers (``shadow2DEXT``), GL_OES_EGL_image_external
  (``texture2D*`` on samplerExternalOES; ``texture*`` with the ES 3.00
  GL_OES_EGL_image_external_essl3).  Desktop extensions before their core
  versions: GL_ARB_texture_rectangle (``texture2DRect*``, ``shadow2DRect*``),
  GL_ARB_shader_texture_lod (``*Lod`` in fragment shaders, ``*GradARB``),
  GL_EXT_texture_array (``texture1DArray*``, ``texture2DArray*``,
  ``shadow1DArray*``, ``shadow2DArray``).
* GLSL 1.30 §8.7: the overloaded ``texture textureProj textureLod
  textureOffset texelFetch texelFetchOffset textureProjOffset
  textureLodOffset textureProjLod textureProjLodOffset textureGrad
  textureGradOffset textureProjGrad textureProjGradOffset textureSize``;
  the 1.10 names are deprecated (removed from the core profile in 1.40) and
  their ``Lod`` forms work in every stage.  1.40 adds the 2DRect and
  Buffer forms, 1.50 the multisample ones, 4.00 cube arrays,
  ``textureGather`` and ``textureQueryLod``; 4.30 ``textureQueryLevels``;
  4.50 ``textureSamples``.  ES 3.00 keeps the 2D/3D/Cube/2DArray/shadow
  subset.

Lookups are never constant expressions (``constant=False``).
"""

from __future__ import annotations

from .signatures import FRAGMENT, GEOMETRY, VERTEX, Builtin


def T(signature: str, **columns) -> Builtin:
    """A lookup row: not constant, every stage unless told."""
    columns.setdefault("constant", False)
    return Builtin(signature, **columns)


# Columns of the 1.10 names: deprecated in 1.30, gone from core in 1.40.
_OLD = dict(deprecated_in=130, removed_in=140)
_OLD_ES = dict(_OLD, es_since=100, es_until=300)
_BIAS = dict(stages=FRAGMENT)
# "Lod" rows: vertex only below 1.30 (and in ES 1.00), every stage from 1.30.
# GL_EXT_geometry_shader4 (and ARB_geometry_shader4) extend §8.7 to geometry
# shaders: the Lod built-ins "are allowed only in a vertex or geometry
# shader" (piglit arb_geometry_shader4 ext_texture_array.geom,
# arb_shader_texture_lod.geom); a geometry shader below 1.50 exists only
# with that extension, so the geometry stage needs no extension column here.
_VERTEX_GEOMETRY = VERTEX | GEOMETRY
_LOD_110 = dict(until=130, stages=_VERTEX_GEOMETRY)
_LOD_110_ES = dict(_LOD_110, es_since=100, es_until=300)
_LOD_130 = dict(since=130, **_OLD)

LEGACY = (
    # 1D
    T("vec4 texture1D(sampler1D, float)", **_OLD),
    T("vec4 texture1D(sampler1D, float, float)", **_OLD, **_BIAS),
    T("vec4 texture1DProj(sampler1D, vec2)", **_OLD),
    T("vec4 texture1DProj(sampler1D, vec2, float)", **_OLD, **_BIAS),
    T("vec4 texture1DProj(sampler1D, vec4)", **_OLD),
    T("vec4 texture1DProj(sampler1D, vec4, float)", **_OLD, **_BIAS),
    # 2D (also ES 1.00)
    T("vec4 texture2D(sampler2D, vec2)", **_OLD_ES),
    T("vec4 texture2D(sampler2D, vec2, float)", **_OLD_ES, **_BIAS),
    T("vec4 texture2DProj(sampler2D, vec3)", **_OLD_ES),
    T("vec4 texture2DProj(sampler2D, vec3, float)", **_OLD_ES, **_BIAS),
    T("vec4 texture2DProj(sampler2D, vec4)", **_OLD_ES),
    T("vec4 texture2DProj(sampler2D, vec4, float)", **_OLD_ES, **_BIAS),
    # 3D
    T("vec4 texture3D(sampler3D, vec3)", **_OLD),
    T("vec4 texture3D(sampler3D, vec3, float)", **_OLD, **_BIAS),
    T("vec4 texture3DProj(sampler3D, vec4)", **_OLD),
    T("vec4 texture3DProj(sampler3D, vec4, float)", **_OLD, **_BIAS),
    # Cube (also ES 1.00)
    T("vec4 textureCube(samplerCube, vec3)", **_OLD_ES),
    T("vec4 textureCube(samplerCube, vec3, float)", **_OLD_ES, **_BIAS),
    # depth comparison
    T("vec4 shadow1D(sampler1DShadow, vec3)", **_OLD),
    T("vec4 shadow1D(sampler1DShadow, vec3, float)", **_OLD, **_BIAS),
    T("vec4 shadow2D(sampler2DShadow, vec3)", **_OLD),
    T("vec4 shadow2D(sampler2DShadow, vec3, float)", **_OLD, **_BIAS),
    T("vec4 shadow1DProj(sampler1DShadow, vec4)", **_OLD),
    T("vec4 shadow1DProj(sampler1DShadow, vec4, float)", **_OLD, **_BIAS),
    T("vec4 shadow2DProj(sampler2DShadow, vec4)", **_OLD),
    T("vec4 shadow2DProj(sampler2DShadow, vec4, float)", **_OLD, **_BIAS),
)

# The "Lod" names, vertex-only before 1.30.
_LOD_SIGNATURES = (
    ("vec4 texture1DLod(sampler1D, float, float)", False),
    ("vec4 texture1DProjLod(sampler1D, vec2, float)", False),
    ("vec4 texture1DProjLod(sampler1D, vec4, float)", False),
    ("vec4 texture2DLod(sampler2D, vec2, float)", True),
    ("vec4 texture2DProjLod(sampler2D, vec3, float)", True),
    ("vec4 texture2DProjLod(sampler2D, vec4, float)", True),
    ("vec4 texture3DLod(sampler3D, vec3, float)", False),
    ("vec4 texture3DProjLod(sampler3D, vec4, float)", False),
    ("vec4 textureCubeLod(samplerCube, vec3, float)", True),
    ("vec4 shadow1DLod(sampler1DShadow, vec3, float)", False),
    ("vec4 shadow2DLod(sampler2DShadow, vec3, float)", False),
    ("vec4 shadow1DProjLod(sampler1DShadow, vec4, float)", False),
    ("vec4 shadow2DProjLod(sampler2DShadow, vec4, float)", False),
)
LEGACY_LOD = tuple(
    T(sig, **(_LOD_110_ES if es else _LOD_110)) for sig, es in _LOD_SIGNATURES
) + tuple(T(sig, **_LOD_130) for sig, _ in _LOD_SIGNATURES)

# -- extensions of the legacy names ----------------------------------------------
_ARB_LOD = dict(until=130, extension="GL_ARB_shader_texture_lod")
_EXT_LOD = dict(since=None, es_since=100, es_until=300, stages=FRAGMENT,
                extension="GL_EXT_shader_texture_lod")
_OES_3D = dict(since=None, es_since=100, es_until=300, extension="GL_OES_texture_3D")
_OES_EXT = dict(since=None, es_since=100, es_until=300, extension="GL_OES_EGL_image_external")
_OES_EXT3 = dict(since=None, es_since=300, extension="GL_OES_EGL_image_external_essl3")
_RECT = dict(until=140, extension="GL_ARB_texture_rectangle")
_ARRAY = dict(until=130, extension="GL_EXT_texture_array")
EXTENSIONS = (
    # GL_ARB_shader_texture_lod: the Lod names in fragment shaders, plus Grad
    *(T(sig, stages=FRAGMENT, **_ARB_LOD) for sig, _ in _LOD_SIGNATURES),
    T("vec4 texture1DGradARB(sampler1D, float, float, float)", **_ARB_LOD),
    T("vec4 texture1DProjGradARB(sampler1D, vec2, float, float)", **_ARB_LOD),
    T("vec4 texture1DProjGradARB(sampler1D, vec4, float, float)", **_ARB_LOD),
    T("vec4 texture2DGradARB(sampler2D, vec2, vec2, vec2)", **_ARB_LOD),
    T("vec4 texture2DProjGradARB(sampler2D, vec3, vec2, vec2)", **_ARB_LOD),
    T("vec4 texture2DProjGradARB(sampler2D, vec4, vec2, vec2)", **_ARB_LOD),
    T("vec4 texture3DGradARB(sampler3D, vec3, vec3, vec3)", **_ARB_LOD),
    T("vec4 texture3DProjGradARB(sampler3D, vec4, vec3, vec3)", **_ARB_LOD),
    T("vec4 textureCubeGradARB(samplerCube, vec3, vec3, vec3)", **_ARB_LOD),
    T("vec4 shadow1DGradARB(sampler1DShadow, vec3, float, float)", **_ARB_LOD),
    T("vec4 shadow1DProjGradARB(sampler1DShadow, vec4, float, float)", **_ARB_LOD),
    T("vec4 shadow2DGradARB(sampler2DShadow, vec3, vec2, vec2)", **_ARB_LOD),
    T("vec4 shadow2DProjGradARB(sampler2DShadow, vec4, vec2, vec2)", **_ARB_LOD),
    # ARB_shader_texture_lod, interaction with ARB_texture_rectangle: "If
    # ARB_texture_rectangle is supported" the rectangle lookups take
    # gradients too (texture2DRectGradARB ... shadow2DRectProjGradARB); the
    # sampler types themselves need the rectangle extension.
    T("vec4 texture2DRectGradARB(sampler2DRect, vec2, vec2, vec2)", **_ARB_LOD),
    T("vec4 texture2DRectProjGradARB(sampler2DRect, vec3, vec2, vec2)", **_ARB_LOD),
    T("vec4 texture2DRectProjGradARB(sampler2DRect, vec4, vec2, vec2)", **_ARB_LOD),
    T("vec4 shadow2DRectGradARB(sampler2DRectShadow, vec3, vec2, vec2)", **_ARB_LOD),
    T("vec4 shadow2DRectProjGradARB(sampler2DRectShadow, vec4, vec2, vec2)", **_ARB_LOD),
    # GL_ARB_texture_rectangle (core types from 1.40, looked up with texture())
    T("vec4 texture2DRect(sampler2DRect, vec2)", **_RECT),
    T("vec4 texture2DRectProj(sampler2DRect, vec3)", **_RECT),
    T("vec4 texture2DRectProj(sampler2DRect, vec4)", **_RECT),
    T("vec4 shadow2DRect(sampler2DRectShadow, vec3)", **_RECT),
    T("vec4 shadow2DRectProj(sampler2DRectShadow, vec4)", **_RECT),
    # GL_EXT_texture_array (desktop before 1.30): "vec4 texture1DArray(
    # sampler1DArray sampler, vec2 coord [, float bias])" ... the Lod forms
    # in vertex shaders (as the 1.10 Lod names), shadow2DArray without bias.
    T("vec4 texture1DArray(sampler1DArray, vec2)", **_ARRAY),
    T("vec4 texture1DArray(sampler1DArray, vec2, float)", **_ARRAY, **_BIAS),
    T("vec4 texture1DArrayLod(sampler1DArray, vec2, float)", **_ARRAY, stages=_VERTEX_GEOMETRY),
    T("vec4 texture2DArray(sampler2DArray, vec3)", **_ARRAY),
    T("vec4 texture2DArray(sampler2DArray, vec3, float)", **_ARRAY, **_BIAS),
    T("vec4 texture2DArrayLod(sampler2DArray, vec3, float)", **_ARRAY, stages=_VERTEX_GEOMETRY),
    T("vec4 shadow1DArray(sampler1DArrayShadow, vec3)", **_ARRAY),
    T("vec4 shadow1DArray(sampler1DArrayShadow, vec3, float)", **_ARRAY, **_BIAS),
    T("vec4 shadow1DArrayLod(sampler1DArrayShadow, vec3, float)", **_ARRAY, stages=_VERTEX_GEOMETRY),
    T("vec4 shadow2DArray(sampler2DArrayShadow, vec4)", **_ARRAY),
    # GL_EXT_shader_texture_lod (ES 1.00, fragment shaders)
    T("vec4 texture2DLodEXT(sampler2D, vec2, float)", **_EXT_LOD),
    T("vec4 texture2DProjLodEXT(sampler2D, vec3, float)", **_EXT_LOD),
    T("vec4 texture2DProjLodEXT(sampler2D, vec4, float)", **_EXT_LOD),
    T("vec4 textureCubeLodEXT(samplerCube, vec3, float)", **_EXT_LOD),
    T("vec4 texture2DGradEXT(sampler2D, vec2, vec2, vec2)", **_EXT_LOD),
    T("vec4 texture2DProjGradEXT(sampler2D, vec3, vec2, vec2)", **_EXT_LOD),
    T("vec4 texture2DProjGradEXT(sampler2D, vec4, vec2, vec2)", **_EXT_LOD),
    T("vec4 textureCubeGradEXT(samplerCube, vec3, vec3, vec3)", **_EXT_LOD),
    # GL_OES_texture_3D (ES 1.00)
    T("vec4 texture3D(sampler3D, vec3)", **_OES_3D),
    T("vec4 texture3D(sampler3D, vec3, float)", **_OES_3D, **_BIAS),
    T("vec4 texture3DProj(sampler3D, vec4)", **_OES_3D),
    T("vec4 texture3DProj(sampler3D, vec4, float)", **_OES_3D, **_BIAS),
    T("vec4 texture3DLod(sampler3D, vec3, float)", **dict(_OES_3D, stages=VERTEX)),
    T("vec4 texture3DProjLod(sampler3D, vec4, float)", **dict(_OES_3D, stages=VERTEX)),
    # GL_EXT_shadow_samplers (ES 1.00)
    T("float shadow2DEXT(sampler2DShadow, vec3)", since=None, es_since=100, es_until=300,
      extension="GL_EXT_shadow_samplers"),
    T("float shadow2DProjEXT(sampler2DShadow, vec4)", since=None, es_since=100, es_until=300,
      extension="GL_EXT_shadow_samplers"),
    # GL_OES_EGL_image_external (ES 1.00)
    T("vec4 texture2D(samplerExternalOES, vec2)", **_OES_EXT),
    T("vec4 texture2DProj(samplerExternalOES, vec3)", **_OES_EXT),
    T("vec4 texture2DProj(samplerExternalOES, vec4)", **_OES_EXT),
    # GL_OES_EGL_image_external_essl3 (ES 3.00): "texture ... textureProj"
    # overloads on samplerExternalOES.
    T("vec4 texture(samplerExternalOES, vec2)", **_OES_EXT3),
    T("vec4 textureProj(samplerExternalOES, vec3)", **_OES_EXT3),
    T("vec4 textureProj(samplerExternalOES, vec4)", **_OES_EXT3),
)

# -- GLSL 1.30+ overloaded lookups ---------------------------------------------------
_N = dict(since=130)                 # desktop 1.30, not ES
_E = dict(since=130, es_since=300)   # desktop 1.30 and ES 3.00
_R = dict(since=140)                 # 2DRect / Buffer forms
_NB = dict(_N, **_BIAS)
_EB = dict(_E, **_BIAS)
_CA = dict(since=400, es_since=320)  # cube map arrays

MODERN = (
    # texture
    T("gvec4 texture(gsampler1D, float)", **_N),
    T("gvec4 texture(gsampler1D, float, float)", **_NB),
    T("gvec4 texture(gsampler2D, vec2)", **_E),
    T("gvec4 texture(gsampler2D, vec2, float)", **_EB),
    T("gvec4 texture(gsampler3D, vec3)", **_E),
    T("gvec4 texture(gsampler3D, vec3, float)", **_EB),
    T("gvec4 texture(gsamplerCube, vec3)", **_E),
    T("gvec4 texture(gsamplerCube, vec3, float)", **_EB),
    T("float texture(sampler1DShadow, vec3)", **_N),
    T("float texture(sampler1DShadow, vec3, float)", **_NB),
    T("float texture(sampler2DShadow, vec3)", **_E),
    T("float texture(sampler2DShadow, vec3, float)", **_EB),
    T("float texture(samplerCubeShadow, vec4)", **_E),
    T("float texture(samplerCubeShadow, vec4, float)", **_EB),
    T("gvec4 texture(gsampler1DArray, vec2)", **_N),
    T("gvec4 texture(gsampler1DArray, vec2, float)", **_NB),
    T("gvec4 texture(gsampler2DArray, vec3)", **_E),
    T("gvec4 texture(gsampler2DArray, vec3, float)", **_EB),
    T("float texture(sampler1DArrayShadow, vec3)", **_N),
    T("float texture(sampler1DArrayShadow, vec3, float)", **_NB),
    T("float texture(sampler2DArrayShadow, vec4)", **_E),
    T("gvec4 texture(gsampler2DRect, vec2)", **_R),
    T("float texture(sampler2DRectShadow, vec3)", **_R),
    T("gvec4 texture(gsamplerCubeArray, vec4)", **_CA),
    T("gvec4 texture(gsamplerCubeArray, vec4, float)", **_CA, **_BIAS),
    T("float texture(samplerCubeArrayShadow, vec4, float)", **_CA),
    # textureProj
    T("gvec4 textureProj(gsampler1D, vec2)", **_N),
    T("gvec4 textureProj(gsampler1D, vec2, float)", **_NB),
    T("gvec4 textureProj(gsampler1D, vec4)", **_N),
    T("gvec4 textureProj(gsampler1D, vec4, float)", **_NB),
    T("gvec4 textureProj(gsampler2D, vec3)", **_E),
    T("gvec4 textureProj(gsampler2D, vec3, float)", **_EB),
    T("gvec4 textureProj(gsampler2D, vec4)", **_E),
    T("gvec4 textureProj(gsampler2D, vec4, float)", **_EB),
    T("gvec4 textureProj(gsampler3D, vec4)", **_E),
    T("gvec4 textureProj(gsampler3D, vec4, float)", **_EB),
    T("float textureProj(sampler1DShadow, vec4)", **_N),
    T("float textureProj(sampler1DShadow, vec4, float)", **_NB),
    T("float textureProj(sampler2DShadow, vec4)", **_E),
    T("float textureProj(sampler2DShadow, vec4, float)", **_EB),
    T("gvec4 textureProj(gsampler2DRect, vec3)", **_R),
    T("gvec4 textureProj(gsampler2DRect, vec4)", **_R),
    T("float textureProj(sampler2DRectShadow, vec4)", **_R),
    # textureLod
    T("gvec4 textureLod(gsampler1D, float, float)", **_N),
    T("gvec4 textureLod(gsampler2D, vec2, float)", **_E),
    T("gvec4 textureLod(gsampler3D, vec3, float)", **_E),
    T("gvec4 textureLod(gsamplerCube, vec3, float)", **_E),
    T("float textureLod(sampler1DShadow, vec3, float)", **_N),
    T("float textureLod(sampler2DShadow, vec3, float)", **_E),
    T("gvec4 textureLod(gsampler1DArray, vec2, float)", **_N),
    T("gvec4 textureLod(gsampler2DArray, vec3, float)", **_E),
    T("float textureLod(sampler1DArrayShadow, vec3, float)", **_N),
    T("gvec4 textureLod(gsamplerCubeArray, vec4, float)", **_CA),
    # textureOffset
    T("gvec4 textureOffset(gsampler1D, float, int)", **_N),
    T("gvec4 textureOffset(gsampler1D, float, int, float)", **_NB),
    T("gvec4 textureOffset(gsampler2D, vec2, ivec2)", **_E),
    T("gvec4 textureOffset(gsampler2D, vec2, ivec2, float)", **_EB),
    T("gvec4 textureOffset(gsampler3D, vec3, ivec3)", **_E),
    T("gvec4 textureOffset(gsampler3D, vec3, ivec3, float)", **_EB),
    T("float textureOffset(sampler1DShadow, vec3, int)", **_N),
    T("float textureOffset(sampler1DShadow, vec3, int, float)", **_NB),
    T("float textureOffset(sampler2DShadow, vec3, ivec2)", **_E),
    T("float textureOffset(sampler2DShadow, vec3, ivec2, float)", **_EB),
    T("gvec4 textureOffset(gsampler1DArray, vec2, int)", **_N),
    T("gvec4 textureOffset(gsampler1DArray, vec2, int, float)", **_NB),
    T("gvec4 textureOffset(gsampler2DArray, vec3, ivec2)", **_E),
    T("gvec4 textureOffset(gsampler2DArray, vec3, ivec2, float)", **_EB),
    T("float textureOffset(sampler1DArrayShadow, vec3, int)", **_N),
    T("float textureOffset(sampler1DArrayShadow, vec3, int, float)", **_NB),
    # the array shadow form arrived later (glslang: "TextureOffset does not
    # support sampler2DArrayShadow : version <= 420")
    T("float textureOffset(sampler2DArrayShadow, vec4, ivec2)", since=430),
    T("gvec4 textureOffset(gsampler2DRect, vec2, ivec2)", **_R),
    T("float textureOffset(sampler2DRectShadow, vec3, ivec2)", **_R),
    # texelFetch / texelFetchOffset
    T("gvec4 texelFetch(gsampler1D, int, int)", **_N),
    T("gvec4 texelFetch(gsampler2D, ivec2, int)", **_E),
    T("gvec4 texelFetch(gsampler3D, ivec3, int)", **_E),
    T("gvec4 texelFetch(gsampler1DArray, ivec2, int)", **_N),
    T("gvec4 texelFetch(gsampler2DArray, ivec3, int)", **_E),
    T("gvec4 texelFetch(gsampler2DRect, ivec2)", **_R),
    T("gvec4 texelFetch(gsamplerBuffer, int)", since=140, es_since=320),
    T("gvec4 texelFetch(gsampler2DMS, ivec2, int)", since=150, es_since=310),
    T("gvec4 texelFetch(gsampler2DMSArray, ivec3, int)", since=150, es_since=320),
    T("gvec4 texelFetchOffset(gsampler1D, int, int, int)", **_N),
    T("gvec4 texelFetchOffset(gsampler2D, ivec2, int, ivec2)", **_E),
    T("gvec4 texelFetchOffset(gsampler3D, ivec3, int, ivec3)", **_E),
    T("gvec4 texelFetchOffset(gsampler1DArray, ivec2, int, int)", **_N),
    T("gvec4 texelFetchOffset(gsampler2DArray, ivec3, int, ivec2)", **_E),
    T("gvec4 texelFetchOffset(gsampler2DRect, ivec2, ivec2)", **_R),
    # textureProjOffset
    T("gvec4 textureProjOffset(gsampler1D, vec2, int)", **_N),
    T("gvec4 textureProjOffset(gsampler1D, vec2, int, float)", **_NB),
    T("gvec4 textureProjOffset(gsampler1D, vec4, int)", **_N),
    T("gvec4 textureProjOffset(gsampler1D, vec4, int, float)", **_NB),
    T("gvec4 textureProjOffset(gsampler2D, vec3, ivec2)", **_E),
    T("gvec4 textureProjOffset(gsampler2D, vec3, ivec2, float)", **_EB),
    T("gvec4 textureProjOffset(gsampler2D, vec4, ivec2)", **_E),
    T("gvec4 textureProjOffset(gsampler2D, vec4, ivec2, float)", **_EB),
    T("gvec4 textureProjOffset(gsampler3D, vec4, ivec3)", **_E),
    T("gvec4 textureProjOffset(gsampler3D, vec4, ivec3, float)", **_EB),
    T("float textureProjOffset(sampler1DShadow, vec4, int)", **_N),
    T("float textureProjOffset(sampler1DShadow, vec4, int, float)", **_NB),
    T("float textureProjOffset(sampler2DShadow, vec4, ivec2)", **_E),
    T("float textureProjOffset(sampler2DShadow, vec4, ivec2, float)", **_EB),
    # GLSL 1.40 §8.7: the rectangle forms ("gvec4 textureProjOffset
    # (gsampler2DRect sampler, vec3 P, ivec2 offset)", vec4 P, and the shadow one)
    T("gvec4 textureProjOffset(gsampler2DRect, vec3, ivec2)", **_R),
    T("gvec4 textureProjOffset(gsampler2DRect, vec4, ivec2)", **_R),
    T("float textureProjOffset(sampler2DRectShadow, vec4, ivec2)", **_R),
    # textureLodOffset
    T("gvec4 textureLodOffset(gsampler1D, float, float, int)", **_N),
    T("gvec4 textureLodOffset(gsampler2D, vec2, float, ivec2)", **_E),
    T("gvec4 textureLodOffset(gsampler3D, vec3, float, ivec3)", **_E),
    T("float textureLodOffset(sampler1DShadow, vec3, float, int)", **_N),
    T("float textureLodOffset(sampler2DShadow, vec3, float, ivec2)", **_E),
    T("gvec4 textureLodOffset(gsampler1DArray, vec2, float, int)", **_N),
    T("gvec4 textureLodOffset(gsampler2DArray, vec3, float, ivec2)", **_E),
    T("float textureLodOffset(sampler1DArrayShadow, vec3, float, int)", **_N),
    # textureProjLod / textureProjLodOffset
    T("gvec4 textureProjLod(gsampler1D, vec2, float)", **_N),
    T("gvec4 textureProjLod(gsampler1D, vec4, float)", **_N),
    T("gvec4 textureProjLod(gsampler2D, vec3, float)", **_E),
    T("gvec4 textureProjLod(gsampler2D, vec4, float)", **_E),
    T("gvec4 textureProjLod(gsampler3D, vec4, float)", **_E),
    T("float textureProjLod(sampler1DShadow, vec4, float)", **_N),
    T("float textureProjLod(sampler2DShadow, vec4, float)", **_E),
    T("gvec4 textureProjLodOffset(gsampler1D, vec2, float, int)", **_N),
    T("gvec4 textureProjLodOffset(gsampler1D, vec4, float, int)", **_N),
    T("gvec4 textureProjLodOffset(gsampler2D, vec3, float, ivec2)", **_E),
    T("gvec4 textureProjLodOffset(gsampler2D, vec4, float, ivec2)", **_E),
    T("gvec4 textureProjLodOffset(gsampler3D, vec4, float, ivec3)", **_E),
    T("float textureProjLodOffset(sampler1DShadow, vec4, float, int)", **_N),
    T("float textureProjLodOffset(sampler2DShadow, vec4, float, ivec2)", **_E),
    # textureGrad / textureGradOffset
    T("gvec4 textureGrad(gsampler1D, float, float, float)", **_N),
    T("gvec4 textureGrad(gsampler2D, vec2, vec2, vec2)", **_E),
    T("gvec4 textureGrad(gsampler3D, vec3, vec3, vec3)", **_E),
    T("gvec4 textureGrad(gsamplerCube, vec3, vec3, vec3)", **_E),
    T("gvec4 textureGrad(gsampler2DRect, vec2, vec2, vec2)", **_R),
    T("float textureGrad(sampler2DRectShadow, vec3, vec2, vec2)", **_R),
    T("float textureGrad(sampler1DShadow, vec3, float, float)", **_N),
    T("float textureGrad(sampler2DShadow, vec3, vec2, vec2)", **_E),
    T("float textureGrad(samplerCubeShadow, vec4, vec3, vec3)", **_E),
    T("gvec4 textureGrad(gsampler1DArray, vec2, float, float)", **_N),
    T("gvec4 textureGrad(gsampler2DArray, vec3, vec2, vec2)", **_E),
    T("float textureGrad(sampler1DArrayShadow, vec3, float, float)", **_N),
    T("float textureGrad(sampler2DArrayShadow, vec4, vec2, vec2)", **_E),
    T("gvec4 textureGrad(gsamplerCubeArray, vec4, vec3, vec3)", **_CA),
    T("gvec4 textureGradOffset(gsampler1D, float, float, float, int)", **_N),
    T("gvec4 textureGradOffset(gsampler2D, vec2, vec2, vec2, ivec2)", **_E),
    T("gvec4 textureGradOffset(gsampler3D, vec3, vec3, vec3, ivec3)", **_E),
    T("gvec4 textureGradOffset(gsampler2DRect, vec2, vec2, vec2, ivec2)", **_R),
    T("float textureGradOffset(sampler2DRectShadow, vec3, vec2, vec2, ivec2)", **_R),
    T("float textureGradOffset(sampler1DShadow, vec3, float, float, int)", **_N),
    T("float textureGradOffset(sampler2DShadow, vec3, vec2, vec2, ivec2)", **_E),
    T("gvec4 textureGradOffset(gsampler1DArray, vec2, float, float, int)", **_N),
    T("gvec4 textureGradOffset(gsampler2DArray, vec3, vec2, vec2, ivec2)", **_E),
    T("float textureGradOffset(sampler1DArrayShadow, vec3, float, float, int)", **_N),
    T("float textureGradOffset(sampler2DArrayShadow, vec4, vec2, vec2, ivec2)", **_E),
    # textureProjGrad / textureProjGradOffset
    T("gvec4 textureProjGrad(gsampler1D, vec2, float, float)", **_N),
    T("gvec4 textureProjGrad(gsampler1D, vec4, float, float)", **_N),
    T("gvec4 textureProjGrad(gsampler2D, vec3, vec2, vec2)", **_E),
    T("gvec4 textureProjGrad(gsampler2D, vec4, vec2, vec2)", **_E),
    T("gvec4 textureProjGrad(gsampler3D, vec4, vec3, vec3)", **_E),
    T("gvec4 textureProjGrad(gsampler2DRect, vec3, vec2, vec2)", **_R),
    T("gvec4 textureProjGrad(gsampler2DRect, vec4, vec2, vec2)", **_R),
    T("float textureProjGrad(sampler2DRectShadow, vec4, vec2, vec2)", **_R),
    T("float textureProjGrad(sampler1DShadow, vec4, float, float)", **_N),
    T("float textureProjGrad(sampler2DShadow, vec4, vec2, vec2)", **_E),
    T("gvec4 textureProjGradOffset(gsampler1D, vec2, float, float, int)", **_N),
    T("gvec4 textureProjGradOffset(gsampler1D, vec4, float, float, int)", **_N),
    T("gvec4 textureProjGradOffset(gsampler2D, vec3, vec2, vec2, ivec2)", **_E),
    T("gvec4 textureProjGradOffset(gsampler2D, vec4, vec2, vec2, ivec2)", **_E),
    T("gvec4 textureProjGradOffset(gsampler3D, vec4, vec3, vec3, ivec3)", **_E),
    T("float textureProjGradOffset(sampler1DShadow, vec4, float, float, int)", **_N),
    T("float textureProjGradOffset(sampler2DShadow, vec4, vec2, vec2, ivec2)", **_E),
    T("gvec4 textureProjGradOffset(gsampler2DRect, vec3, vec2, vec2, ivec2)", **_R),
    T("gvec4 textureProjGradOffset(gsampler2DRect, vec4, vec2, vec2, ivec2)", **_R),
    T("float textureProjGradOffset(sampler2DRectShadow, vec4, vec2, vec2, ivec2)", **_R),
    # textureSize
    T("int textureSize(gsampler1D, int)", **_N),
    T("ivec2 textureSize(gsampler2D, int)", **_E),
    T("ivec3 textureSize(gsampler3D, int)", **_E),
    T("ivec2 textureSize(gsamplerCube, int)", **_E),
    T("int textureSize(sampler1DShadow, int)", **_N),
    T("ivec2 textureSize(sampler2DShadow, int)", **_E),
    T("ivec2 textureSize(samplerCubeShadow, int)", **_E),
    T("ivec2 textureSize(gsampler1DArray, int)", **_N),
    T("ivec3 textureSize(gsampler2DArray, int)", **_E),
    T("ivec2 textureSize(sampler1DArrayShadow, int)", **_N),
    T("ivec3 textureSize(sampler2DArrayShadow, int)", **_E),
    T("ivec2 textureSize(gsampler2DRect)", **_R),
    T("ivec2 textureSize(sampler2DRectShadow)", **_R),
    T("int textureSize(gsamplerBuffer)", since=140, es_since=320),
    T("ivec2 textureSize(gsampler2DMS)", since=150, es_since=310),
    T("ivec3 textureSize(gsampler2DMSArray)", since=150, es_since=320),
    T("ivec3 textureSize(gsamplerCubeArray, int)", **_CA),
    T("ivec3 textureSize(samplerCubeArrayShadow, int)", **_CA),
    # textureGather (GLSL 4.00 §8.9.4, ES 3.10)
    T("gvec4 textureGather(gsampler2D, vec2)", since=400, es_since=310),
    T("gvec4 textureGather(gsampler2D, vec2, int)", since=400, es_since=310),
    T("gvec4 textureGather(gsampler2DArray, vec3)", since=400, es_since=310),
    T("gvec4 textureGather(gsampler2DArray, vec3, int)", since=400, es_since=310),
    T("gvec4 textureGather(gsamplerCube, vec3)", since=400, es_since=310),
    T("gvec4 textureGather(gsamplerCube, vec3, int)", since=400, es_since=310),
    T("gvec4 textureGather(gsamplerCubeArray, vec4)", **_CA),
    T("gvec4 textureGather(gsamplerCubeArray, vec4, int)", **_CA),
    T("gvec4 textureGather(gsampler2DRect, vec2)", since=400),
    T("gvec4 textureGather(gsampler2DRect, vec2, int)", since=400),
    T("vec4 textureGather(sampler2DShadow, vec2, float)", since=400, es_since=310),
    T("vec4 textureGather(sampler2DArrayShadow, vec3, float)", since=400, es_since=310),
    T("vec4 textureGather(samplerCubeShadow, vec3, float)", since=400, es_since=310),
    T("vec4 textureGather(samplerCubeArrayShadow, vec4, float)", **_CA),
    T("vec4 textureGather(sampler2DRectShadow, vec2, float)", since=400),
    T("gvec4 textureGatherOffset(gsampler2D, vec2, ivec2)", since=400, es_since=310),
    T("gvec4 textureGatherOffset(gsampler2D, vec2, ivec2, int)", since=400, es_since=310),
    T("gvec4 textureGatherOffset(gsampler2DArray, vec3, ivec2)", since=400, es_since=310),
    T("gvec4 textureGatherOffset(gsampler2DArray, vec3, ivec2, int)", since=400, es_since=310),
    T("vec4 textureGatherOffset(sampler2DShadow, vec2, float, ivec2)", since=400, es_since=310),
    T("vec4 textureGatherOffset(sampler2DArrayShadow, vec3, float, ivec2)", since=400,
      es_since=310),
    # textureQueryLod (GLSL 4.00, fragment), textureQueryLevels (4.30), textureSamples (4.50)
    T("vec2 textureQueryLod(gsampler1D, float)", since=400, stages=FRAGMENT),
    T("vec2 textureQueryLod(gsampler2D, vec2)", since=400, stages=FRAGMENT),
    T("vec2 textureQueryLod(gsampler3D, vec3)", since=400, stages=FRAGMENT),
    T("vec2 textureQueryLod(gsamplerCube, vec3)", since=400, stages=FRAGMENT),
    T("vec2 textureQueryLod(gsampler1DArray, float)", since=400, stages=FRAGMENT),
    T("vec2 textureQueryLod(gsampler2DArray, vec2)", since=400, stages=FRAGMENT),
    T("vec2 textureQueryLod(gsamplerCubeArray, vec3)", since=400, stages=FRAGMENT),
    T("vec2 textureQueryLod(sampler1DShadow, float)", since=400, stages=FRAGMENT),
    T("vec2 textureQueryLod(sampler2DShadow, vec2)", since=400, stages=FRAGMENT),
    T("vec2 textureQueryLod(samplerCubeShadow, vec3)", since=400, stages=FRAGMENT),
    T("int textureQueryLevels(gsampler1D)", since=430),
    T("int textureQueryLevels(gsampler2D)", since=430),
    T("int textureQueryLevels(gsampler3D)", since=430),
    T("int textureQueryLevels(gsamplerCube)", since=430),
    T("int textureQueryLevels(gsampler1DArray)", since=430),
    T("int textureQueryLevels(gsampler2DArray)", since=430),
    T("int textureQueryLevels(gsamplerCubeArray)", since=430),
    T("int textureQueryLevels(sampler1DShadow)", since=430),
    T("int textureQueryLevels(sampler2DShadow)", since=430),
    T("int textureQueryLevels(samplerCubeShadow)", since=430),
    T("int textureSamples(gsampler2DMS)", since=450),
    T("int textureSamples(gsampler2DMSArray)", since=450),
)

ROWS = LEGACY + LEGACY_LOD + EXTENSIONS + MODERN
