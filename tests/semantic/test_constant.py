"""Constant folding: values of operators, constructors, swizzles, indexing
and built-in calls in constant expressions (GLSL 1.20 §4.3.3, §5, §8)."""

from __future__ import annotations

import math
import struct

import pytest

from glslx.semantic.constant import (
    ConstantError,
    ConstValue,
    fold_binary,
    fold_conditional,
    fold_constructor,
    fold_field,
    fold_index,
    fold_swizzle,
    fold_unary,
    from_literal,
    to_glsl,
    truthy,
)
from glslx.semantic.constant_builtins import fold_builtin, foldable_builtins
from glslx.types import (
    BOOL,
    DOUBLE,
    FLOAT,
    INT,
    UINT,
    ScalarKind,
    StructField,
    StructType,
    array_of,
    matrix_of,
    vector_of,
)

F, I, U, B = ScalarKind.FLOAT, ScalarKind.INT, ScalarKind.UINT, ScalarKind.BOOL
VEC2, VEC3, VEC4 = (vector_of(F, n) for n in (2, 3, 4))
IVEC2, IVEC3 = vector_of(I, 2), vector_of(I, 3)
UVEC2 = vector_of(U, 2)
BVEC2, BVEC3 = vector_of(B, 2), vector_of(B, 3)
MAT2, MAT3, MAT4 = (matrix_of(n, n) for n in (2, 3, 4))
MAT2X3, MAT3X2 = matrix_of(2, 3), matrix_of(3, 2)


def f(x):
    return from_literal(x, FLOAT)


def i(x):
    return from_literal(x, INT)


def u(x):
    return from_literal(x, UINT)


def b(x):
    return from_literal(x, BOOL)


def value(t, *components):
    """A vector or matrix value straight from its (column-major) components."""
    return fold_constructor(t, [from_literal(c, vector_of(t.base, 1)) for c in components])


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def builtin(name, result_type, *args):
    return fold_builtin(name, list(args), result_type)


def approx(actual: ConstValue, *expected, rel=1e-6):
    assert actual is not None
    assert len(actual.data) == len(expected)
    for got, want in zip(actual.data, expected):
        if isinstance(want, float) and math.isnan(want):
            assert math.isnan(got)
        else:
            assert got == pytest.approx(want, rel=rel, abs=1e-7)


# ---------------------------------------------------------------------------
# Literals and the value model


def test_float_literals_round_to_float32():
    assert f(0.1).scalar() == f32(0.1)
    assert f(0.1).scalar() != 0.1


def test_float_literal_too_large_for_float32_is_infinite():
    assert f(1e39).scalar() == math.inf


def test_int_literal_keeps_the_low_32_bits():
    assert i(0xFFFFFFFF).scalar() == -1
    assert u(0xFFFFFFFF).scalar() == 4294967295


def test_scalar_of_a_vector_is_a_constant_error():
    with pytest.raises(ConstantError):
        value(VEC2, 1.0, 2.0).scalar()


# ---------------------------------------------------------------------------
# Unary and binary operators


def test_float_results_round_to_float32():
    result = fold_binary("+", f(0.1), f(0.2), FLOAT)
    assert result.scalar() == f32(f32(0.1) + f32(0.2))
    third = fold_binary("/", f(1.0), f(3.0), FLOAT)
    assert third.scalar() == f32(1.0 / 3.0)


def test_int_division_truncates_toward_zero():
    assert fold_binary("/", i(7), i(2), INT).scalar() == 3
    assert fold_binary("/", i(-7), i(2), INT).scalar() == -3
    assert fold_binary("/", i(7), i(-2), INT).scalar() == -3


def test_int_modulus_takes_the_sign_of_the_dividend():
    assert fold_binary("%", i(7), i(3), INT).scalar() == 1
    assert fold_binary("%", i(-7), i(3), INT).scalar() == -1


def test_int_division_by_zero_is_a_constant_error():
    with pytest.raises(ConstantError, match="division by zero"):
        fold_binary("/", i(1), i(0), INT)


def test_int_modulus_by_zero_is_a_constant_error():
    with pytest.raises(ConstantError, match="modulus by zero"):
        fold_binary("%", value(IVEC2, 4, 5), i(0), IVEC2)


def test_int_arithmetic_wraps_to_32_bits():
    assert fold_binary("+", i(2147483647), i(1), INT).scalar() == -2147483648
    assert fold_binary("*", i(65536), i(65536), INT).scalar() == 0
    assert fold_binary("/", i(-2147483648), i(-1), INT).scalar() == -2147483648
    assert fold_binary("-", u(0), u(1), UINT).scalar() == 4294967295


def test_float_division_by_zero_is_ieee():
    assert fold_binary("/", f(1.0), f(0.0), FLOAT).scalar() == math.inf
    assert fold_binary("/", f(-1.0), f(0.0), FLOAT).scalar() == -math.inf
    assert math.isnan(fold_binary("/", f(0.0), f(0.0), FLOAT).scalar())


def test_float_overflow_is_infinite():
    assert fold_binary("*", f(3e38), f(10.0), FLOAT).scalar() == math.inf


def test_vector_scalar_operations_broadcast_the_scalar():
    assert fold_binary("*", value(VEC3, 1.0, 2.0, 3.0), f(2.0), VEC3).data == (2.0, 4.0, 6.0)
    assert fold_binary("-", f(10.0), value(VEC2, 1.0, 2.0), VEC2).data == (9.0, 8.0)


def test_int_operand_converts_to_float_implicitly():
    assert fold_binary("+", i(1), f(0.5), FLOAT).data == (1.5,)


def test_matrix_times_vector_is_column_major_product():
    # columns (1, 2) and (3, 4): the matrix [[1, 3], [2, 4]]
    m = value(MAT2, 1.0, 2.0, 3.0, 4.0)
    v = value(VEC2, 5.0, 6.0)
    assert fold_binary("*", m, v, VEC2).data == (1 * 5 + 3 * 6, 2 * 5 + 4 * 6)


def test_vector_times_matrix_dots_with_each_column():
    m = value(MAT2, 1.0, 2.0, 3.0, 4.0)
    v = value(VEC2, 5.0, 6.0)
    assert fold_binary("*", v, m, VEC2).data == (5 * 1 + 6 * 2, 5 * 3 + 6 * 4)


def test_matrix_times_matrix_is_linear_algebra_product():
    a = value(MAT2, 1.0, 2.0, 3.0, 4.0)   # [[1, 3], [2, 4]]
    b_ = value(MAT2, 5.0, 6.0, 7.0, 8.0)  # [[5, 7], [6, 8]]
    # [[1*5+3*6, 1*7+3*8], [2*5+4*6, 2*7+4*8]] = [[23, 31], [34, 46]]
    assert fold_binary("*", a, b_, MAT2).data == (23.0, 34.0, 31.0, 46.0)


def test_non_square_matrix_product_has_the_right_shape():
    a = value(MAT3X2, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0)  # 3 columns of vec2
    v = value(VEC3, 1.0, 1.0, 1.0)
    assert fold_binary("*", a, v, VEC2).data == (9.0, 12.0)
    c = value(MAT2X3, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0)  # 2 columns of vec3
    product = fold_binary("*", a, c, MAT2)  # mat3x2 * mat2x3 -> mat2
    assert product.data == (1.0, 2.0, 3.0, 4.0)


def test_matrix_addition_and_scaling_are_component_wise():
    m = value(MAT2, 1.0, 2.0, 3.0, 4.0)
    assert fold_binary("+", m, m, MAT2).data == (2.0, 4.0, 6.0, 8.0)
    assert fold_binary("*", m, f(0.5), MAT2).data == (0.5, 1.0, 1.5, 2.0)


def test_equality_compares_whole_values():
    assert fold_binary("==", value(VEC2, 1.0, 2.0), value(VEC2, 1.0, 2.0), BOOL).scalar() is True
    assert fold_binary("!=", value(VEC2, 1.0, 2.0), value(VEC2, 1.0, 3.0), BOOL).scalar() is True
    nan = fold_binary("/", f(0.0), f(0.0), FLOAT)
    assert fold_binary("==", nan, nan, BOOL).scalar() is False


def test_relational_operators_compare_scalars():
    assert fold_binary("<", i(1), i(2), BOOL).scalar() is True
    assert fold_binary(">=", f(1.0), f(2.0), BOOL).scalar() is False


def test_logical_operators_take_bools():
    assert fold_binary("^^", b(True), b(True), BOOL).scalar() is False
    assert fold_binary("||", b(False), b(True), BOOL).scalar() is True
    assert fold_binary("&&", b(True), b(False), BOOL).scalar() is False


def test_bitwise_operators_and_shifts():
    assert fold_binary("&", i(12), i(10), INT).scalar() == 8
    assert fold_binary("|", i(12), i(10), INT).scalar() == 14
    assert fold_binary("^", i(12), i(10), INT).scalar() == 6
    assert fold_binary("<<", i(1), i(31), INT).scalar() == -2147483648
    assert fold_binary(">>", i(-8), i(1), INT).scalar() == -4
    assert fold_binary(">>", u(0x80000000), u(31), UINT).scalar() == 1
    assert fold_binary("<<", value(IVEC2, 1, 2), i(2), IVEC2).data == (4, 8)


def test_shift_count_out_of_range_is_a_constant_error():
    with pytest.raises(ConstantError, match="shift count"):
        fold_binary("<<", i(1), i(32), INT)


def test_unary_operators():
    assert fold_unary("-", value(VEC2, 1.0, -2.0), VEC2).data == (-1.0, 2.0)
    assert fold_unary("-", i(-2147483648), INT).scalar() == -2147483648
    assert fold_unary("!", b(True), BOOL).scalar() is False
    assert fold_unary("~", i(0), INT).scalar() == -1
    assert fold_unary("~", u(0), UINT).scalar() == 4294967295
    assert fold_unary("+", f(2.0), FLOAT).scalar() == 2.0


def test_unknown_operator_or_erroneous_shape_is_not_folded():
    assert fold_binary("@", i(1), i(2), INT) is None
    assert fold_binary("+", value(VEC2, 1.0, 2.0), value(VEC3, 1.0, 2.0, 3.0), VEC3) is None
    assert fold_unary("!", i(1), BOOL) is None


def test_conditional_picks_by_condition():
    assert fold_conditional(b(True), i(1), i(2)).scalar() == 1
    assert fold_conditional(b(False), i(1), i(2)).scalar() == 2
    assert truthy(b(True)) and not truthy(b(False))


# ---------------------------------------------------------------------------
# Constructors (GLSL 1.20 §5.4)


def test_float_to_int_constructor_truncates():
    assert fold_constructor(INT, [f(-2.7)]).scalar() == -2
    assert fold_constructor(INT, [f(2.7)]).scalar() == 2


def test_bool_conversions_follow_the_scalar_constructor_rules():
    assert fold_constructor(BOOL, [f(0.0)]).scalar() is False
    assert fold_constructor(BOOL, [i(-3)]).scalar() is True
    assert fold_constructor(FLOAT, [b(True)]).scalar() == 1.0
    assert fold_constructor(INT, [b(False)]).scalar() == 0


def test_scalar_constructor_takes_the_first_component():
    assert fold_constructor(FLOAT, [value(VEC3, 4.0, 5.0, 6.0)]).scalar() == 4.0


def test_vector_from_one_scalar_replicates_it():
    assert fold_constructor(VEC3, [f(2.0)]).data == (2.0, 2.0, 2.0)


def test_vector_consumes_components_in_order():
    args = [value(VEC2, 1.0, 2.0), i(3), value(VEC3, 4.0, 5.0, 6.0)]
    assert fold_constructor(VEC4, args).data == (1.0, 2.0, 3.0, 4.0)


def test_vec4_from_mat2_takes_column_major_components():
    m = value(MAT2, 1.0, 2.0, 3.0, 4.0)
    assert fold_constructor(VEC4, [m]).data == (1.0, 2.0, 3.0, 4.0)


def test_ivec_from_vec_truncates_each_component():
    assert fold_constructor(IVEC2, [value(VEC2, 1.9, -1.9)]).data == (1, -1)


def test_matrix_from_scalar_sets_the_diagonal():
    assert fold_constructor(MAT2, [f(3.0)]).data == (3.0, 0.0, 0.0, 3.0)


def test_matrix_from_components_is_column_major():
    m = fold_constructor(MAT2, [value(VEC2, 1.0, 2.0), value(VEC2, 3.0, 4.0)])
    assert fold_index(m, 1).data == (3.0, 4.0)


def test_mat3_from_mat2_fills_identity():
    m = fold_constructor(MAT3, [value(MAT2, 1.0, 2.0, 3.0, 4.0)])
    assert m.data == (1.0, 2.0, 0.0,
                      3.0, 4.0, 0.0,
                      0.0, 0.0, 1.0)


def test_mat2_from_mat3_keeps_the_upper_left_part():
    m3 = fold_constructor(MAT3, [value(VEC3, 1.0, 2.0, 3.0), value(VEC3, 4.0, 5.0, 6.0),
                                 value(VEC3, 7.0, 8.0, 9.0)])
    assert fold_constructor(MAT2, [m3]).data == (1.0, 2.0, 4.0, 5.0)


def test_too_few_components_is_not_folded():
    assert fold_constructor(VEC3, [f(1.0), f(2.0)]) is None


def test_struct_constructor_and_field_selection():
    light = StructType("Light", (StructField("color", VEC3), StructField("power", FLOAT)), id=1)
    s = fold_constructor(light, [value(VEC3, 1.0, 0.5, 0.0), f(2.0)])
    assert fold_field(s, "power").scalar() == 2.0
    assert fold_field(s, "color").data == (1.0, 0.5, 0.0)
    assert to_glsl(s) == "Light(vec3(1.0, 0.5, 0.0), 2.0)"
    with pytest.raises(ConstantError):
        fold_field(s, "missing")


def test_array_constructor_sizes_an_unsized_array():
    a = fold_constructor(array_of(FLOAT), [f(1.0), f(2.0), f(3.0)])
    assert a.type == array_of(FLOAT, 3)
    assert fold_index(a, 2).scalar() == 3.0
    assert fold_constructor(array_of(FLOAT, 2), [f(1.0)]) is None


def test_array_equality_compares_every_element():
    a = fold_constructor(array_of(INT, 2), [i(1), i(2)])
    c = fold_constructor(array_of(INT, 2), [i(1), i(3)])
    assert fold_binary("==", a, a, BOOL).scalar() is True
    assert fold_binary("==", a, c, BOOL).scalar() is False


# ---------------------------------------------------------------------------
# Swizzles, indexing, spelling


def test_swizzle_reorders_components():
    v = value(VEC4, 1.0, 2.0, 3.0, 4.0)
    assert fold_swizzle(v, (2, 0), VEC2).data == (3.0, 1.0)
    assert fold_swizzle(v, (3,), FLOAT).scalar() == 4.0
    assert fold_field(v, "wzy").data == (4.0, 3.0, 2.0)


def test_index_selects_vector_component_and_matrix_column():
    assert fold_index(value(VEC3, 1.0, 2.0, 3.0), 1) == f(2.0)
    column = fold_index(value(MAT2, 1.0, 2.0, 3.0, 4.0), 0)
    assert column.type == VEC2 and column.data == (1.0, 2.0)


def test_index_out_of_range_is_a_constant_error():
    with pytest.raises(ConstantError, match="out of range"):
        fold_index(value(VEC2, 1.0, 2.0), 2)
    with pytest.raises(ConstantError):
        fold_index(fold_constructor(array_of(INT, 2), [i(1), i(2)]), -1)


def test_to_glsl_spells_values_as_glsl():
    assert to_glsl(value(VEC3, 1.0, 2.0, 3.0)) == "vec3(1.0, 2.0, 3.0)"
    assert to_glsl(f(0.1)) == "0.1"
    assert to_glsl(f(1e20)) == "1.0e20"
    assert to_glsl(i(-3)) == "-3"
    assert to_glsl(u(7)) == "7u"
    assert to_glsl(value(BVEC2, True, False)) == "bvec2(true, false)"
    assert to_glsl(fold_constructor(MAT2, [f(1.0)])) == "mat2(1.0, 0.0, 0.0, 1.0)"
    assert to_glsl(fold_constructor(array_of(INT), [i(1), i(2)])) == "int[2](1, 2)"
    assert to_glsl(from_literal(0.5, DOUBLE)) == "0.5lf"
    assert to_glsl(fold_binary("/", f(1.0), f(0.0), FLOAT)) == "(1.0 / 0.0)"


# ---------------------------------------------------------------------------
# Built-in functions, one family per test (GLSL 1.20 §8)


def test_angle_conversion_builtins():
    approx(builtin("radians", FLOAT, f(180.0)), math.pi)
    approx(builtin("degrees", VEC2, value(VEC2, math.pi, math.pi / 2)), 180.0, 90.0)


def test_trigonometry_builtins():
    approx(builtin("sin", FLOAT, f(math.pi / 2)), 1.0)
    approx(builtin("cos", FLOAT, f(0.0)), 1.0)
    approx(builtin("tan", FLOAT, f(math.pi / 4)), 1.0)
    approx(builtin("asin", FLOAT, f(1.0)), math.pi / 2)
    approx(builtin("acos", FLOAT, f(-1.0)), math.pi)
    approx(builtin("atan", FLOAT, f(1.0)), math.pi / 4)


def test_two_argument_atan_uses_the_quadrant_of_x_and_y():
    approx(builtin("atan", FLOAT, f(1.0), f(-1.0)), 3 * math.pi / 4)
    approx(builtin("atan", FLOAT, f(-1.0), f(-1.0)), -3 * math.pi / 4)


def test_hyperbolic_builtins():
    approx(builtin("sinh", FLOAT, f(1.0)), (math.e - 1 / math.e) / 2)
    approx(builtin("cosh", FLOAT, f(0.0)), 1.0)
    approx(builtin("tanh", FLOAT, f(0.0)), 0.0)
    approx(builtin("asinh", FLOAT, f(0.0)), 0.0)
    approx(builtin("acosh", FLOAT, f(1.0)), 0.0)
    assert builtin("atanh", FLOAT, f(1.0)).scalar() == math.inf
    assert builtin("cosh", FLOAT, f(1000.0)).scalar() == math.inf


def test_exponential_builtins():
    assert builtin("pow", FLOAT, f(2.0), f(10.0)).scalar() == 1024.0
    approx(builtin("exp", FLOAT, f(1.0)), math.e)
    approx(builtin("log", FLOAT, f(math.e)), 1.0)
    assert builtin("exp2", VEC2, value(VEC2, 3.0, -1.0)).data == (8.0, 0.5)
    assert builtin("log2", FLOAT, f(8.0)).scalar() == 3.0
    assert builtin("sqrt", FLOAT, f(16.0)).scalar() == 4.0
    assert builtin("inversesqrt", FLOAT, f(4.0)).scalar() == 0.5


def test_domain_errors_give_ieee_results():
    assert math.isnan(builtin("sqrt", FLOAT, f(-1.0)).scalar())
    assert builtin("log", FLOAT, f(0.0)).scalar() == -math.inf
    assert math.isnan(builtin("log2", FLOAT, f(-1.0)).scalar())
    assert math.isnan(builtin("pow", FLOAT, f(-1.0), f(0.5)).scalar())
    assert builtin("pow", FLOAT, f(0.0), f(-1.0)).scalar() == math.inf
    assert math.isnan(builtin("asin", FLOAT, f(2.0)).scalar())
    assert math.isnan(builtin("acos", FLOAT, f(-2.0)).scalar())
    assert builtin("inversesqrt", FLOAT, f(0.0)).scalar() == math.inf
    assert builtin("exp", FLOAT, f(100.0)).scalar() == math.inf
    infinity = fold_binary("/", f(1.0), f(0.0), FLOAT)
    assert math.isnan(builtin("sin", FLOAT, infinity).scalar())
    assert math.isnan(builtin("acosh", FLOAT, f(0.5)).scalar())


def test_abs_and_sign_builtins_on_floats_and_ints():
    assert builtin("abs", VEC2, value(VEC2, -1.5, 2.0)).data == (1.5, 2.0)
    assert builtin("abs", INT, i(-4)).scalar() == 4
    assert builtin("sign", VEC3, value(VEC3, -3.0, 0.0, 0.25)).data == (-1.0, 0.0, 1.0)
    assert builtin("sign", IVEC3, value(IVEC3, -3, 0, 7)).data == (-1, 0, 1)


def test_rounding_builtins():
    v = value(VEC4, -1.5, -0.5, 0.5, 2.5)
    assert builtin("floor", VEC4, v).data == (-2.0, -1.0, 0.0, 2.0)
    assert builtin("ceil", VEC4, v).data == (-1.0, -0.0, 1.0, 3.0)
    assert builtin("trunc", VEC4, v).data == (-1.0, -0.0, 0.0, 2.0)
    assert builtin("round", VEC4, v).data == (-2.0, -1.0, 1.0, 3.0)
    assert builtin("roundEven", VEC4, v).data == (-2.0, -0.0, 0.0, 2.0)
    assert builtin("fract", VEC2, value(VEC2, 1.25, -1.25)).data == (0.25, 0.75)


def test_mod_is_x_minus_y_times_floor_x_over_y():
    assert builtin("mod", FLOAT, f(5.5), f(2.0)).scalar() == 1.5
    assert builtin("mod", FLOAT, f(-1.0), f(3.0)).scalar() == 2.0
    assert builtin("mod", VEC2, value(VEC2, 7.0, -7.0), f(4.0)).data == (3.0, 1.0)
    assert math.isnan(builtin("mod", FLOAT, f(1.0), f(0.0)).scalar())


def test_min_max_clamp_with_scalar_limits():
    v = value(VEC3, -1.0, 0.5, 2.0)
    assert builtin("min", VEC3, v, f(0.0)).data == (-1.0, 0.0, 0.0)
    assert builtin("max", VEC3, v, f(0.0)).data == (0.0, 0.5, 2.0)
    assert builtin("clamp", VEC3, v, f(0.0), f(1.0)).data == (0.0, 0.5, 1.0)
    assert builtin("clamp", INT, i(7), i(0), i(5)).scalar() == 5
    assert builtin("min", IVEC2, value(IVEC2, 3, -3), i(0)).data == (0, -3)


def test_mix_with_scalar_and_bool_weights():
    assert builtin("mix", VEC2, value(VEC2, 0.0, 10.0), value(VEC2, 10.0, 20.0), f(0.25)).data == (2.5, 12.5)
    selected = builtin("mix", VEC2, value(VEC2, 1.0, 2.0), value(VEC2, 3.0, 4.0), value(BVEC2, True, False))
    assert selected.data == (3.0, 2.0)


def test_step_and_smoothstep():
    assert builtin("step", VEC3, f(0.5), value(VEC3, 0.0, 0.5, 1.0)).data == (0.0, 1.0, 1.0)
    # t = 0.25: 0.0625 * 2.5 = 0.15625
    assert builtin("smoothstep", FLOAT, f(0.0), f(4.0), f(1.0)).scalar() == 0.15625
    assert builtin("smoothstep", VEC3, f(0.0), f(1.0), value(VEC3, -1.0, 0.5, 2.0)).data == (0.0, 0.5, 1.0)


def test_isnan_and_isinf():
    nan = fold_binary("/", f(0.0), f(0.0), FLOAT)
    infinity = fold_binary("/", f(1.0), f(0.0), FLOAT)
    assert builtin("isnan", BOOL, nan).scalar() is True
    assert builtin("isinf", BOOL, infinity).scalar() is True
    assert builtin("isnan", BOOL, f(1.0)).scalar() is False


def test_geometric_length_distance_dot_cross():
    assert builtin("length", FLOAT, value(VEC2, 3.0, 4.0)).scalar() == 5.0
    assert builtin("distance", FLOAT, value(VEC2, 1.0, 1.0), value(VEC2, 4.0, 5.0)).scalar() == 5.0
    assert builtin("dot", FLOAT, value(VEC3, 1.0, 2.0, 3.0), value(VEC3, 4.0, 5.0, 6.0)).scalar() == 32.0
    x, y = value(VEC3, 1.0, 0.0, 0.0), value(VEC3, 0.0, 1.0, 0.0)
    assert builtin("cross", VEC3, x, y).data == (0.0, 0.0, 1.0)


def test_normalize_divides_by_length():
    assert builtin("normalize", VEC2, value(VEC2, 3.0, 4.0)).data == (f32(0.6), f32(0.8))
    assert all(math.isnan(c) for c in builtin("normalize", VEC2, value(VEC2, 0.0, 0.0)).data)


def test_faceforward_and_reflect():
    n, i_ = value(VEC2, 0.0, 1.0), value(VEC2, 1.0, -1.0)
    assert builtin("faceforward", VEC2, n, i_, n).data == (0.0, 1.0)
    assert builtin("faceforward", VEC2, n, value(VEC2, 1.0, 1.0), n).data == (-0.0, -1.0)
    assert builtin("reflect", VEC2, i_, n).data == (1.0, 1.0)


def test_refract_follows_the_spec_formula():
    i_, n = value(VEC2, 0.0, -1.0), value(VEC2, 0.0, 1.0)
    # dot(N, I) = -1, k = 1: eta * I - (eta * -1 + 1) * N
    assert builtin("refract", VEC2, i_, n, f(0.5)).data == (0.0, -1.0)
    grazing = value(VEC2, math.sqrt(0.5), -math.sqrt(0.5))
    # k = 1 - 4 * (1 - 0.5) < 0: total internal reflection gives zero
    assert builtin("refract", VEC2, grazing, n, f(2.0)).data == (0.0, 0.0)


def test_matrix_builtins():
    m = value(MAT2, 1.0, 2.0, 3.0, 4.0)
    assert builtin("matrixCompMult", MAT2, m, m).data == (1.0, 4.0, 9.0, 16.0)
    assert builtin("transpose", MAT2, m).data == (1.0, 3.0, 2.0, 4.0)
    outer = builtin("outerProduct", MAT3X2, value(VEC2, 1.0, 2.0), value(VEC3, 3.0, 4.0, 5.0))
    assert outer.data == (3.0, 6.0, 4.0, 8.0, 5.0, 10.0)
    assert builtin("transpose", MAT2X3, outer).data == (3.0, 4.0, 5.0, 6.0, 8.0, 10.0)


def test_determinant_and_inverse():
    m = value(MAT2, 1.0, 2.0, 3.0, 4.0)  # [[1, 3], [2, 4]], det -2
    assert builtin("determinant", FLOAT, m).scalar() == -2.0
    assert builtin("inverse", MAT2, m).data == (-2.0, 1.0, 1.5, -0.5)
    m3 = fold_constructor(MAT3, [f(2.0)])
    assert builtin("determinant", FLOAT, m3).scalar() == 8.0
    m4 = value(MAT4, 2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1)
    assert builtin("determinant", FLOAT, m4).scalar() == 8.0
    product = fold_binary("*", m4, builtin("inverse", MAT4, m4), MAT4)
    assert product == fold_constructor(MAT4, [f(1.0)])


def test_vector_relational_builtins():
    x, y = value(VEC3, 1.0, 2.0, 3.0), value(VEC3, 3.0, 2.0, 1.0)
    assert builtin("lessThan", BVEC3, x, y).data == (True, False, False)
    assert builtin("lessThanEqual", BVEC3, x, y).data == (True, True, False)
    assert builtin("greaterThan", BVEC3, x, y).data == (False, False, True)
    assert builtin("greaterThanEqual", BVEC3, x, y).data == (False, True, True)
    assert builtin("equal", BVEC3, x, y).data == (False, True, False)
    bools = value(BVEC2, True, False), value(BVEC2, True, True)
    assert builtin("notEqual", BVEC2, *bools).data == (False, True)


def test_any_all_not():
    v = value(BVEC3, True, False, True)
    assert builtin("any", BOOL, v).scalar() is True
    assert builtin("all", BOOL, v).scalar() is False
    assert builtin("not", BVEC3, v).data == (False, True, False)


def test_float_bit_casts():
    assert builtin("floatBitsToInt", INT, f(1.0)).scalar() == 0x3F800000
    assert builtin("floatBitsToUint", UINT, f(-0.0)).scalar() == 0x80000000
    assert builtin("intBitsToFloat", FLOAT, i(0x40000000)).scalar() == 2.0
    assert builtin("uintBitsToFloat", FLOAT, u(0xBF800000)).scalar() == -1.0


def test_fma_and_ldexp():
    assert builtin("fma", FLOAT, f(2.0), f(3.0), f(1.0)).scalar() == 7.0
    assert builtin("ldexp", VEC2, value(VEC2, 1.0, 3.0), value(IVEC2, 3, -1)).data == (8.0, 1.5)


def test_pack_and_unpack_builtins():
    assert builtin("packUnorm2x16", UINT, value(VEC2, 1.0, 0.0)).scalar() == 0x0000FFFF
    assert builtin("packSnorm4x8", UINT, value(VEC4, 1.0, -1.0, 0.0, 0.0)).scalar() == 0x0000817F
    assert builtin("packHalf2x16", UINT, value(VEC2, 1.0, -2.0)).scalar() == 0xC0003C00
    assert builtin("unpackHalf2x16", VEC2, u(0xC0003C00)).data == (1.0, -2.0)
    assert builtin("unpackUnorm4x8", VEC4, u(0xFF0000FF)).data == (1.0, 0.0, 0.0, 1.0)
    assert builtin("unpackSnorm2x16", VEC2, u(0x80017FFF)).data == (1.0, -1.0)


def test_integer_bit_builtins():
    assert builtin("bitCount", INT, i(-1)).scalar() == 32
    assert builtin("findLSB", IVEC2, value(IVEC2, 8, 0)).data == (3, -1)
    assert builtin("findMSB", IVEC3, value(IVEC3, 8, -1, -8)).data == (3, -1, 2)
    assert builtin("bitfieldReverse", UINT, u(1)).scalar() == 0x80000000
    assert builtin("bitfieldExtract", INT, i(0xF0), i(4), i(4)).scalar() == -1
    assert builtin("bitfieldExtract", UINT, u(0xF0), i(4), i(4)).scalar() == 15
    assert builtin("bitfieldInsert", UINT, u(0xFFFF), u(0), i(4), i(8)).scalar() == 0xF00F


def test_int_arguments_convert_for_float_builtins():
    assert builtin("sqrt", FLOAT, i(9)).scalar() == 3.0


def test_non_constant_builtins_are_not_folded():
    v = value(VEC2, 0.5, 0.5)
    for name in ("texture2D", "noise1", "dFdx", "fwidth", "ftransform", "modf", "no_such_function"):
        assert builtin(name, FLOAT, v) is None


def test_wrong_argument_count_is_not_folded():
    assert builtin("smoothstep", FLOAT, f(1.0)) is None
    assert builtin("determinant", FLOAT, value(MAT2X3, 1, 2, 3, 4, 5, 6)) is None


def test_conditional_converts_to_the_other_branch_type():
    assert fold_conditional(b(True), i(1), f(2.5)) == f(1.0)


def test_folding_does_not_import_numpy():
    import subprocess
    import sys

    code = ("import sys, glslx.semantic.constant, glslx.semantic.constant_builtins; "
            "sys.exit('numpy' in sys.modules)")
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


def test_every_constant_builtin_of_the_registry_is_foldable():
    from glslx.builtins import functions

    registry = {sig.name for sigs in functions._index().values() for sig in sigs
                if functions.is_constant_foldable(sig)}
    assert registry <= foldable_builtins()
