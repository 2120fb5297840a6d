"""The GLSL type model (glslx.types)."""

from __future__ import annotations

import pytest

from glslx.types import (
    BOOL,
    DOUBLE,
    ERROR_TYPE,
    FLOAT,
    INT,
    IVEC3,
    MAT2,
    MAT3,
    UINT,
    VEC2,
    VEC3,
    VEC4,
    VOID,
    ArrayType,
    ScalarKind,
    StructField,
    StructType,
    can_implicitly_convert,
    component_type,
    matrix_of,
    type_available,
    type_by_name,
    type_extension,
    types_compatible,
    vector_of,
)
from glslx.version import ESSL_100, GLSL_110, GLSL_120, Version

GLSL_130 = Version(130)
GLSL_400 = Version(400)
ESSL_300 = Version(300, "es")


def test_vector_and_matrix_spelling():
    assert str(vector_of(ScalarKind.FLOAT, 3)) == "vec3"
    assert str(vector_of(ScalarKind.BOOL, 2)) == "bvec2"
    assert str(vector_of(ScalarKind.UINT, 4)) == "uvec4"
    assert str(matrix_of(2, 3)) == "mat2x3"
    assert str(matrix_of(3, 3)) == "mat3"
    assert str(matrix_of(4, 2, ScalarKind.DOUBLE)) == "dmat4x2"


def test_array_and_struct_spelling():
    assert str(ArrayType(FLOAT, 3)) == "float[3]"
    assert str(ArrayType(VEC4)) == "vec4[]"
    s = StructType("S", (StructField("a", FLOAT),), id=1)
    assert str(s) == "struct S"
    assert str(ArrayType(s, 2)) == "S[2]"


def test_vector_of_one_is_the_scalar():
    assert vector_of(ScalarKind.INT, 1) is INT


def test_types_are_hashable_values():
    assert vector_of(ScalarKind.FLOAT, 3) == VEC3
    assert hash(matrix_of(2, 2)) == hash(MAT2)
    assert {VEC3, vector_of(ScalarKind.FLOAT, 3)} == {VEC3}
    with pytest.raises(AttributeError):  # FrozenInstanceError
        VEC3.size = 4  # frozen


def test_mat2_and_mat2x2_are_the_same_type():
    assert type_by_name("mat2") == type_by_name("mat2x2") == MAT2
    assert type_by_name("mat4x4") is type_by_name("mat4")


def test_type_by_name_unknown_is_none():
    assert type_by_name("vec5") is None
    assert type_by_name("gl_LightSourceParameters") is None


def test_matrix_properties():
    m = matrix_of(2, 3)  # 2 columns of vec3
    assert m.is_matrix and m.is_numeric and m.is_float_based
    assert m.col_count == 2 and m.row_count == 3 and m.components == 6
    assert m.column_type == VEC3
    assert m.base is ScalarKind.FLOAT
    assert m.component_type == FLOAT
    assert m.transposed == matrix_of(3, 2)


def test_scalar_and_vector_properties():
    assert FLOAT.is_scalar and FLOAT.components == 1 and FLOAT.column_type is None
    assert IVEC3.is_vector and IVEC3.components == 3 and not IVEC3.is_float_based
    assert component_type(IVEC3) == INT
    assert not BOOL.is_numeric and BOOL.is_scalar
    assert not VOID.is_numeric and VOID.components == 0 and VOID.base is None


def test_vector_and_matrix_sizes_are_checked():
    with pytest.raises(ValueError):
        vector_of(ScalarKind.FLOAT, 5)
    with pytest.raises(ValueError):
        matrix_of(1, 3)
    with pytest.raises(ValueError):
        matrix_of(2, 2, ScalarKind.INT)


def test_samplers_are_opaque():
    s = type_by_name("sampler2DShadow")
    assert s.is_sampler and s.is_opaque and not s.is_numeric
    assert str(s) == "sampler2DShadow"
    assert str(type_by_name("isampler2DArray")) == "isampler2DArray"
    assert str(type_by_name("samplerCubeShadow")) == "samplerCubeShadow"
    assert str(type_by_name("samplerExternalOES")) == "samplerExternalOES"
    assert type_by_name("usampler2DMS").is_sampler


def test_struct_identity_is_by_declaration():
    fields = (StructField("x", FLOAT),)
    a = StructType("S", fields, id=10)
    b = StructType("S", fields, id=20)
    assert a != b
    assert a == StructType("S", fields, id=10)


def test_struct_contains_sampler_and_array():
    inner = StructType("In", (StructField("t", type_by_name("sampler2D")),), id=1)
    outer = StructType("Out", (StructField("i", inner), StructField("f", FLOAT)), id=2)
    assert outer.contains_sampler and not outer.is_opaque
    assert not outer.contains_array
    arr = StructType("A", (StructField("v", ArrayType(FLOAT, 2)),), id=3)
    assert arr.contains_array and not arr.contains_sampler
    assert outer.field_type("f") == FLOAT and outer.field_type("nope") is None


def test_error_type_is_compatible_with_everything():
    assert types_compatible(ERROR_TYPE, VEC3)
    assert types_compatible(MAT2, ERROR_TYPE)
    assert ERROR_TYPE.compatible_with(FLOAT)
    assert can_implicitly_convert(ERROR_TYPE, VEC4, GLSL_110)
    assert can_implicitly_convert(VEC4, ERROR_TYPE, ESSL_100)
    assert not types_compatible(VEC3, VEC4)


def test_nonsquare_matrices_need_120():
    assert not type_available("mat2x3", GLSL_110)
    assert type_available("mat2x3", GLSL_120)
    assert not type_available("mat2x2", GLSL_110)
    assert type_available("mat2", GLSL_110)


def test_nonsquare_matrices_are_desktop_only_in_es100():
    assert not type_available("mat3x4", ESSL_100)
    assert type_available("mat3x4", ESSL_300)


def test_uint_needs_130():
    for name in ("uint", "uvec2", "uvec4"):
        assert not type_available(name, GLSL_120)
        assert type_available(name, GLSL_130)
        assert not type_available(name, ESSL_100)


def test_sampler_cube_shadow_needs_130():
    assert not type_available("samplerCubeShadow", GLSL_120)
    assert type_available("samplerCubeShadow", GLSL_130)


def test_sampler2drect_needs_an_extension_before_140():
    assert not type_available("sampler2DRect", GLSL_110)
    assert type_extension("sampler2DRect", GLSL_110) == "GL_ARB_texture_rectangle"
    assert type_available("sampler2DRect", GLSL_110, ["GL_ARB_texture_rectangle"])
    assert type_available("sampler2DRect", Version(140))


def test_es100_has_only_the_small_type_set():
    allowed = {"void", "bool", "int", "float", "vec2", "vec3", "vec4", "bvec2", "bvec3", "bvec4",
               "ivec2", "ivec3", "ivec4", "mat2", "mat3", "mat4", "sampler2D", "samplerCube"}
    from glslx.types import TYPE_ROWS
    available = {row.name for row in TYPE_ROWS if type_available(row.name, ESSL_100)}
    assert available == allowed


def test_es100_extension_types():
    assert type_extension("samplerExternalOES", ESSL_100) == "GL_OES_EGL_image_external"
    assert type_extension("sampler3D", ESSL_100) == "GL_OES_texture_3D"
    assert type_available("sampler3D", ESSL_100, ["GL_OES_texture_3D"])
    assert type_extension("sampler2DShadow", ESSL_100) == "GL_EXT_shadow_samplers"


def test_double_needs_400():
    assert not type_available("dvec3", GLSL_130)
    assert type_available("dmat2x3", GLSL_400)
    assert not type_available("double", ESSL_300)


def test_int_to_float_conversion_only_from_120():
    assert not can_implicitly_convert(INT, FLOAT, GLSL_110)
    assert can_implicitly_convert(INT, FLOAT, GLSL_120)
    assert can_implicitly_convert(IVEC3, VEC3, GLSL_120)


def test_no_implicit_conversions_in_es():
    assert not can_implicitly_convert(INT, FLOAT, ESSL_100)
    assert not can_implicitly_convert(IVEC3, VEC3, ESSL_300)


def test_conversions_in_120_are_only_int_to_float():
    assert not can_implicitly_convert(FLOAT, INT, GLSL_120)
    assert not can_implicitly_convert(IVEC3, VEC2, GLSL_120)
    assert not can_implicitly_convert(INT, VEC2, GLSL_120)
    assert not can_implicitly_convert(BOOL, FLOAT, GLSL_120)
    assert not can_implicitly_convert(MAT2, matrix_of(2, 2, ScalarKind.DOUBLE), GLSL_120)


def test_uint_to_float_from_130():
    assert can_implicitly_convert(UINT, FLOAT, GLSL_130)
    assert not can_implicitly_convert(INT, UINT, GLSL_130)


def test_glsl400_adds_double_and_uint_conversions():
    assert can_implicitly_convert(INT, UINT, GLSL_400)
    assert can_implicitly_convert(FLOAT, DOUBLE, GLSL_400)
    assert can_implicitly_convert(MAT3, matrix_of(3, 3, ScalarKind.DOUBLE), GLSL_400)
    assert not can_implicitly_convert(DOUBLE, FLOAT, GLSL_400)
    assert not can_implicitly_convert(UINT, INT, GLSL_400)


def test_identity_converts():
    assert can_implicitly_convert(VEC2, VEC2, GLSL_110)
