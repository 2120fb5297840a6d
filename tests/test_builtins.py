"""Built-in function, variable and constant tables (glslx.builtins)."""

from __future__ import annotations

import doctest
from collections import Counter

import pytest

from glslx import builtins
from glslx.builtins import (
    STRUCTS,
    Access,
    Stage,
    all_overloads,
    all_signatures,
    builtin_function_names,
    constant_value,
    constants_for,
    is_builtin_function_name,
    is_builtin_variable_name,
    is_constant_foldable,
    lookup_functions,
    lookup_variable,
    variables_for,
)
from glslx.builtins import functions as functions_module
from glslx.builtins.signatures import expand_signature, parse_signature
from glslx.types import (
    FLOAT,
    INT,
    MAT2,
    VEC2,
    VEC3,
    VEC4,
    ArrayType,
    matrix_of,
    type_by_name,
)
from glslx.version import ESSL_100, GLSL_110, GLSL_120, Version

GLSL_130 = Version(130)
GLSL_140 = Version(140)
GLSL_330_CORE = Version(330, "core")
GLSL_330_COMPAT = Version(330, "compatibility")
ESSL_300 = Version(300, "es")


def names(version, stage=None, extensions=()):
    return {s.name for s in all_signatures(version, stage, extensions)}


def sigs(name, version, stage, extensions=()):
    return [str(s) for s in lookup_functions(name, version, stage, extensions)]


# -- signature strings ------------------------------------------------------------


def test_signature_parser_reads_qualifiers():
    p = parse_signature("genType modf(genType, out genType)")
    assert p.name == "modf" and p.params == (("in", "genType"), ("out", "genType"))
    assert parse_signature("vec4 ftransform()").params == ()


def test_gentype_rows_expand_to_four_overloads():
    assert [str(s) for s in expand_signature("genType clamp(genType, float, float)")] == [
        "float clamp(float, float, float)", "vec2 clamp(vec2, float, float)",
        "vec3 clamp(vec3, float, float)", "vec4 clamp(vec4, float, float)"]


def test_gsampler_rows_expand_over_float_int_uint():
    out = [str(s) for s in expand_signature("gvec4 texture(gsampler2D, vec2)")]
    assert out == ["vec4 texture(sampler2D, vec2)", "ivec4 texture(isampler2D, vec2)",
                   "uvec4 texture(usampler2D, vec2)"]


def test_every_row_expands():
    for row in builtins.FUNCTION_ROWS:
        assert row.expand(), row.signature


# -- overload counts computed by hand from the spec lists -------------------------
#
# GLSL 1.10 §8, distinct overloads (a genType form and its float form coincide
# at float: min(genType, genType) / min(genType, float) give 7 overloads):
#   8.1 angle: 9 functions x 4                         = 36
#   8.2 exponential: 7 x 4                             = 28
#   8.3 common: 5 x 4 + 7 two-form functions x 7       = 69
#   8.4 geometric: 8 genType x 4 - 4 + cross + ftransform = 30
#   8.5 matrixCompMult: mat2 mat3 mat4                 = 3
#   8.6 relational: 4 x 6 + 2 x 9 + any/all/not 3 x 3  = 51
#   8.7 lookups: 1D 9, 2D 9, 3D 6, Cube 3, shadow 12   = 39
#   8.8 derivatives: 3 x 4                             = 12
#   8.9 noise: 4 x 4                                   = 16
#   total                                              = 284
# Vertex: no derivatives (12) and no bias forms (13)    = 259
# Fragment: no ftransform (1) and no Lod forms (13)     = 270


def test_every_110_function_overload_count_matches_spec():
    assert len(all_signatures(GLSL_110)) == 284
    assert len(all_signatures(GLSL_110, "vertex")) == 259
    assert len(all_signatures(GLSL_110, "fragment")) == 270


def test_120_adds_outer_product_transpose_and_nonsquare_matrix_comp_mult():
    # 9 outerProduct + 9 transpose + 6 non-square matrixCompMult
    assert len(all_signatures(GLSL_120)) == 284 + 24
    assert names(GLSL_120) - names(GLSL_110) == {"outerProduct", "transpose"}
    assert len(lookup_functions("matrixCompMult", GLSL_120, "vertex")) == 9


# ES 1.00 §8: 36 + 28 + 69 + 29 (no ftransform) + 3 + 51 + 12 lookups
# (texture2D 2, texture2DProj 4, texture2DLod 1, texture2DProjLod 2,
# textureCube 2, textureCubeLod 1) = 228; no derivatives without the
# extension, no noise.  Vertex drops the 4 bias forms, fragment the 4 Lod forms.
def test_every_es100_function_overload_count_matches_spec():
    assert len(all_signatures(ESSL_100)) == 228
    assert len(all_signatures(ESSL_100, "vertex")) == 224
    assert len(all_signatures(ESSL_100, "fragment")) == 224


def test_per_function_overload_counts_110():
    expected = {"atan": 8, "mod": 7, "min": 7, "clamp": 7, "mix": 7, "step": 7,
                "smoothstep": 7, "cross": 1, "dot": 4, "lessThan": 6, "equal": 9,
                "any": 3, "not": 3, "texture2DProj": 4, "shadow2D": 2, "noise3": 4}
    counts = Counter(s.name for s in all_signatures(GLSL_110))
    assert {k: counts[k] for k in expected} == expected


# -- stage rules --------------------------------------------------------------------


def test_texture2DLod_is_vertex_only_in_110():
    assert sigs("texture2DLod", GLSL_110, "vertex") == ["vec4 texture2DLod(sampler2D, vec2, float)"]
    assert sigs("texture2DLod", GLSL_110, "fragment") == []
    assert sigs("texture2DLod", GLSL_120, "fragment") == []


def test_texture2DLod_is_vertex_only_in_es100():
    assert sigs("textureCubeLod", ESSL_100, "vertex")
    assert sigs("textureCubeLod", ESSL_100, "fragment") == []


def test_lod_functions_work_in_every_stage_from_130():
    assert sigs("texture2DLod", GLSL_130, "fragment") == ["vec4 texture2DLod(sampler2D, vec2, float)"]
    assert sigs("textureLod", GLSL_130, "fragment")


def test_arb_shader_texture_lod_allows_lod_in_fragment():
    assert sigs("texture2DLod", GLSL_110, "fragment", ["GL_ARB_shader_texture_lod"])
    assert sigs("texture2DGradARB", GLSL_120, "fragment", ["GL_ARB_shader_texture_lod"])


def test_bias_overloads_are_fragment_only():
    assert sigs("texture2D", GLSL_110, "vertex") == ["vec4 texture2D(sampler2D, vec2)"]
    assert sigs("texture2D", GLSL_110, "fragment") == [
        "vec4 texture2D(sampler2D, vec2)", "vec4 texture2D(sampler2D, vec2, float)"]
    assert len(lookup_functions("texture", GLSL_130, "vertex")) < len(
        lookup_functions("texture", GLSL_130, "fragment"))


def test_ftransform_is_vertex_only_and_gone_from_core():
    assert sigs("ftransform", GLSL_110, "vertex") == ["vec4 ftransform()"]
    assert sigs("ftransform", GLSL_110, "fragment") == []
    assert sigs("ftransform", GLSL_330_CORE, "vertex") == []
    assert sigs("ftransform", GLSL_330_COMPAT, "vertex") == ["vec4 ftransform()"]
    assert sigs("ftransform", ESSL_100, "vertex") == []


def test_derivatives_are_fragment_only():
    assert len(lookup_functions("dFdx", GLSL_110, "fragment")) == 4
    assert lookup_functions("fwidth", GLSL_110, "vertex") == []


def test_es100_derivatives_need_oes_standard_derivatives():
    assert lookup_functions("dFdx", ESSL_100, "fragment") == []
    assert len(lookup_functions("dFdx", ESSL_100, "fragment",
                                ["GL_OES_standard_derivatives"])) == 4
    assert len(lookup_functions("dFdy", ESSL_300, "fragment")) == 4
    ext = {s.row.extension for s in all_overloads("dFdx")}
    assert "GL_OES_standard_derivatives" in ext


def test_stage_accepts_enum_and_string():
    assert lookup_functions("sin", GLSL_110, Stage.VERTEX) == lookup_functions("sin", GLSL_110,
                                                                                 "vertex")


# -- version / profile rules ---------------------------------------------------------


def test_es100_has_no_texture1D():
    assert not is_builtin_function_name("texture1D", ESSL_100)
    assert lookup_functions("texture1D", ESSL_100, "fragment") == []
    assert {n for n in names(ESSL_100) if n.startswith(("texture", "shadow"))} == {
        "texture2D", "texture2DProj", "texture2DLod", "texture2DProjLod", "textureCube",
        "textureCubeLod"}


def test_es100_has_no_noise_and_no_ftransform():
    assert not names(ESSL_100) & {"noise1", "noise2", "noise3", "noise4", "ftransform"}


def test_es100_extension_lookups():
    assert sigs("texture2DLodEXT", ESSL_100, "fragment") == []
    assert sigs("texture2DLodEXT", ESSL_100, "fragment", ["GL_EXT_shader_texture_lod"])
    assert sigs("texture3D", ESSL_100, "fragment", ["GL_OES_texture_3D"])
    ext = sigs("texture2D", ESSL_100, "vertex", ["GL_OES_EGL_image_external"])
    assert "vec4 texture2D(samplerExternalOES, vec2)" in ext


def test_texture2D_deprecated_in_130_removed_from_core_140():
    (sig,) = lookup_functions("texture2D", GLSL_130, "vertex")
    assert sig.row.deprecated_in == 130 and sig.row.is_deprecated(GLSL_130)
    assert lookup_functions("texture2D", GLSL_140, "vertex") == []
    assert lookup_functions("texture2D", GLSL_330_CORE, "vertex") == []
    assert lookup_functions("texture2D", GLSL_330_COMPAT, "vertex")
    assert lookup_functions("texture2D", ESSL_300, "vertex") == []


def test_modern_texture_names_since_130():
    for name in ("texture", "textureProj", "textureLod", "textureProjLod", "textureOffset",
                 "texelFetch", "textureSize", "textureGrad"):
        assert not is_builtin_function_name(name, GLSL_120), name
        assert is_builtin_function_name(name, GLSL_130), name
        assert is_builtin_function_name(name, ESSL_300), name
        assert not is_builtin_function_name(name, ESSL_100), name


def test_texture_on_shadow_sampler_returns_float():
    s = [x for x in lookup_functions("texture", GLSL_130, "vertex")
         if x.params[0].type == type_by_name("sampler2DShadow")]
    assert [x.return_type for x in s] == [FLOAT]


def test_since_values_of_newer_functions():
    since = {"round": 130, "trunc": 130, "roundEven": 130, "modf": 130, "isnan": 130,
             "isinf": 130, "sinh": 130, "inverse": 140, "determinant": 150,
             "floatBitsToInt": 330, "bitfieldExtract": 400, "findMSB": 400, "fma": 400,
             "packUnorm2x16": 400, "packHalf2x16": 420, "textureGather": 400,
             "EmitVertex": 150}
    for name, first in since.items():
        before = Version(max(v for v in (110, 120, 130, 140, 150, 330, 400, 410, 420)
                             if v < first))
        # Core availability: GL_EXT_geometry_shader4 brings EmitVertex and
        # GL_EXT_gpu_shader4 `round` to GLSL 1.10/1.20 behind their directives only.
        assert not is_builtin_function_name(name, before, include_extensions=False), name
        assert is_builtin_function_name(name, Version(first)), name


def test_modf_has_an_out_parameter():
    (s,) = [x for x in lookup_functions("modf", GLSL_130, "vertex") if x.return_type == VEC3]
    assert [p.qualifier for p in s.params] == ["in", "out"]


def test_outer_product_and_transpose_shapes():
    op = {s.param_types: s.return_type for s in lookup_functions("outerProduct", GLSL_120, "vertex")}
    assert op[(VEC3, VEC2)] == matrix_of(2, 3)  # c is a column vector: rows = len(c)
    assert len(op) == 9
    tr = {s.param_types[0]: s.return_type for s in lookup_functions("transpose", GLSL_120, "vertex")}
    assert tr[matrix_of(2, 3)] == matrix_of(3, 2) and tr[MAT2] == MAT2
    assert lookup_functions("outerProduct", ESSL_100, "vertex") == []


def test_common_mixed_scalar_overloads():
    s = {x.param_types for x in lookup_functions("step", GLSL_110, "vertex")}
    assert (FLOAT, VEC3) in s
    s = {x.param_types for x in lookup_functions("smoothstep", GLSL_110, "vertex")}
    assert (FLOAT, FLOAT, VEC4) in s
    s = {x.param_types for x in lookup_functions("mix", GLSL_110, "vertex")}
    assert (VEC2, VEC2, FLOAT) in s
    assert (INT, INT) not in {x.param_types for x in lookup_functions("min", GLSL_120, "vertex")}
    assert (INT, INT) in {x.param_types for x in lookup_functions("min", GLSL_130, "vertex")}


def test_builtin_function_names_for_the_namer():
    n = builtin_function_names(GLSL_330_CORE)
    assert {"texture", "round", "inverse", "determinant"} <= n
    assert "texture2D" not in n
    assert "imageLoad" in builtin_function_names(Version(420))
    assert is_builtin_function_name("imageStore", ESSL_300) is False


# -- constant expressions --------------------------------------------------------------


def test_lookups_noise_and_derivatives_are_not_constant_expressions():
    assert is_constant_foldable(lookup_functions("sin", GLSL_110, "vertex")[0])
    assert is_constant_foldable(lookup_functions("clamp", ESSL_100, "fragment")[0])
    for name in ("texture2D", "noise1", "dFdx", "ftransform", "textureCube"):
        for s in all_overloads(name):
            assert not is_constant_foldable(s), name


# -- variables --------------------------------------------------------------------------


def test_gl_color_is_attribute_in_vertex_and_varying_in_fragment():
    v = lookup_variable("gl_Color", GLSL_110, "vertex")
    f = lookup_variable("gl_Color", GLSL_110, "fragment")
    assert v.storage == "attribute" and f.storage == "varying"
    assert v.access is Access.READ_ONLY and v.type == VEC4


def test_es100_variables_are_the_small_set():
    assert set(variables_for(ESSL_100, "vertex")) == {"gl_Position", "gl_PointSize",
                                                      "gl_DepthRange"}
    assert set(variables_for(ESSL_100, "fragment")) == {
        "gl_FragCoord", "gl_FrontFacing", "gl_FragColor", "gl_FragData", "gl_PointCoord",
        "gl_DepthRange"}


def test_110_variable_counts():
    # 3 special + 13 attributes + 6 varyings + 39 uniform state
    assert len(variables_for(GLSL_110, "vertex")) == 61
    # 5 special + 4 varyings + 39 uniform state
    assert len(variables_for(GLSL_110, "fragment")) == 48


def test_point_coord_needs_120():
    assert lookup_variable("gl_PointCoord", GLSL_110, "fragment") is None
    assert lookup_variable("gl_PointCoord", GLSL_120, "fragment").type == VEC2
    assert lookup_variable("gl_PointCoord", ESSL_100, "fragment") is not None


def test_outputs_are_writable_and_stage_bound():
    assert lookup_variable("gl_Position", GLSL_110, "vertex").access is Access.WRITE
    assert lookup_variable("gl_Position", GLSL_110, "fragment") is None
    assert lookup_variable("gl_FragColor", GLSL_110, "vertex") is None
    assert lookup_variable("gl_FragCoord", GLSL_110, "fragment").access is Access.READ_ONLY
    assert lookup_variable("gl_FragDepth", ESSL_100, "fragment") is None


def test_frag_color_removed_from_core():
    assert lookup_variable("gl_FragColor", GLSL_330_CORE, "fragment") is None
    assert lookup_variable("gl_FragColor", GLSL_330_COMPAT, "fragment") is not None
    assert lookup_variable("gl_FragColor", ESSL_300, "fragment") is None
    assert lookup_variable("gl_DepthRange", GLSL_330_CORE, "fragment") is not None


def test_array_sizes_come_from_constants():
    assert lookup_variable("gl_LightSource", GLSL_110, "vertex").type_in(GLSL_110) == ArrayType(
        STRUCTS["gl_LightSourceParameters"], 8)
    assert lookup_variable("gl_ClipPlane", GLSL_110, "vertex").type_in(GLSL_110).size == 6
    assert lookup_variable("gl_FragData", ESSL_100, "fragment").type_in(ESSL_100).size == 1
    tex = lookup_variable("gl_TexCoord", GLSL_110, "vertex")
    assert tex.type == ArrayType(VEC4, None) and tex.max_size == "gl_MaxTextureCoords"


def test_every_uniform_matrix_variant_exists():
    for base in ("ModelView", "Projection", "ModelViewProjection", "Texture"):
        for suffix in ("", "Inverse", "Transpose", "InverseTranspose"):
            name = f"gl_{base}Matrix{suffix}"
            row = lookup_variable(name, GLSL_110, "fragment")
            assert row is not None and row.storage == "uniform", name
            assert row.legacy
    assert lookup_variable("gl_NormalMatrix", GLSL_110, "vertex").type == matrix_of(3, 3)
    assert lookup_variable("gl_ModelViewMatrix", GLSL_110, "vertex").legacy == "GL_MODELVIEW matrix"


def test_builtin_structs_have_the_spec_fields():
    fields = lambda n: [f.name for f in STRUCTS[n].fields]  # noqa: E731
    assert fields("gl_DepthRangeParameters") == ["near", "far", "diff"]
    assert fields("gl_MaterialParameters") == ["emission", "ambient", "diffuse", "specular",
                                               "shininess"]
    assert len(fields("gl_LightSourceParameters")) == 12
    assert STRUCTS["gl_LightSourceParameters"].field_type("spotDirection") == VEC3
    assert fields("gl_FogParameters") == ["color", "density", "start", "end", "scale"]
    assert fields("gl_LightModelProducts") == ["sceneColor"]


def test_redeclarations():
    tex = lookup_variable("gl_TexCoord", GLSL_110, "vertex")
    assert tex.can_redeclare("size", GLSL_110)
    pos110 = lookup_variable("gl_Position", GLSL_110, "vertex")
    assert not pos110.can_redeclare("invariant", GLSL_110)
    assert pos110.can_redeclare("invariant", GLSL_120)
    assert lookup_variable("gl_Position", ESSL_100, "vertex").can_redeclare("invariant", ESSL_100)
    depth = lookup_variable("gl_FragDepth", Version(420), "fragment")
    assert depth.can_redeclare("layout", Version(420))
    assert not depth.can_redeclare("layout", GLSL_330_CORE)
    assert not lookup_variable("gl_ModelViewMatrix", GLSL_120, "vertex").can_redeclare(
        "invariant", GLSL_120)


def test_newer_variables():
    assert lookup_variable("gl_VertexID", GLSL_120, "vertex") is None
    assert lookup_variable("gl_VertexID", GLSL_130, "vertex").type == INT
    assert lookup_variable("gl_InstanceID", GLSL_130, "vertex") is None
    assert is_builtin_variable_name("gl_InstanceID", ESSL_300)


# -- constants --------------------------------------------------------------------------


@pytest.mark.parametrize("version", [GLSL_110, GLSL_120])
def test_110_and_120_constant_minimums(version):
    assert constants_for(version) == {
        "gl_MaxLights": 8, "gl_MaxClipPlanes": 6, "gl_MaxTextureUnits": 2,
        "gl_MaxTextureCoords": 2, "gl_MaxVertexAttribs": 16,
        "gl_MaxVertexUniformComponents": 512, "gl_MaxVaryingFloats": 32,
        "gl_MaxVertexTextureImageUnits": 0, "gl_MaxCombinedTextureImageUnits": 2,
        "gl_MaxTextureImageUnits": 2, "gl_MaxFragmentUniformComponents": 64,
        "gl_MaxDrawBuffers": 1}


def test_es100_constant_minimums():
    assert constants_for(ESSL_100) == {
        "gl_MaxVertexAttribs": 8, "gl_MaxVertexUniformVectors": 128, "gl_MaxVaryingVectors": 8,
        "gl_MaxVertexTextureImageUnits": 0, "gl_MaxCombinedTextureImageUnits": 8,
        "gl_MaxTextureImageUnits": 8, "gl_MaxFragmentUniformVectors": 16,
        "gl_MaxDrawBuffers": 1}


def test_130_constants_and_removal_of_legacy_ones():
    assert constant_value("gl_MaxClipDistances", GLSL_130) == 8
    assert constant_value("gl_MaxDrawBuffers", GLSL_130) == 8
    assert constant_value("gl_MaxLights", GLSL_130) == 8
    assert constant_value("gl_MaxLights", GLSL_330_CORE) is None
    assert constant_value("gl_MaxLights", GLSL_330_COMPAT) == 8
    assert constant_value("gl_MaxVaryingFloats", GLSL_330_CORE) == 60
    assert constant_value("gl_MaxClipDistances", GLSL_120) is None


# -- module docs ---------------------------------------------------------------------------


def test_docstring_examples():
    result = doctest.testmod(functions_module)
    assert result.failed == 0 and result.attempted > 0
