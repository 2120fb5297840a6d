"""Vectorised built-ins against hand values and the constant folder's scalar definitions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from glslx.interp.builtins import call_builtin
from glslx.semantic.constant import make_value
from glslx.semantic.constant_builtins import fold_builtin
from glslx.types import FLOAT, ScalarKind, vector_of

VEC3 = vector_of(ScalarKind.FLOAT, 3)


def f32(*values):
    return np.array(values, np.float32)


def test_mod_follows_x_minus_y_floor_x_over_y_for_negative_operands():
    assert call_builtin("mod", [f32(-1.5, 5.5), f32(1.0, -2.0)]).tolist() == [0.5, -0.5]


def test_atan_of_two_arguments_uses_the_quadrant_of_x_and_y():
    result = call_builtin("atan", [f32(1.0, -1.0), f32(-1.0, -1.0)])
    assert result == pytest.approx([3 * math.pi / 4, -3 * math.pi / 4], rel=1e-6)


def test_min_returns_y_only_when_y_is_less_than_x():
    assert call_builtin("min", [f32(1.0, 3.0), f32(2.0, 2.0)]).tolist() == [1.0, 2.0]


def test_clamp_with_scalar_bounds_applies_to_every_component():
    x = np.array([[-1.0, 0.5, 2.0]], np.float32)
    assert call_builtin("clamp", [x, f32(0.0), f32(1.0)]).tolist() == [[0.0, 0.5, 1.0]]


def test_smoothstep_is_hermite_between_the_edges():
    assert call_builtin("smoothstep", [f32(0.0), f32(1.0), f32(0.5)]).tolist() == [0.5]


def test_step_is_zero_below_the_edge_and_one_at_it():
    assert call_builtin("step", [f32(1.0, 1.0), f32(0.5, 1.0)]).tolist() == [0.0, 1.0]


def test_refract_is_zero_on_total_internal_reflection():
    i = np.array([[1.0, 0.0, 0.0]], np.float32)
    n = np.array([[0.0, 1.0, 0.0]], np.float32)
    assert call_builtin("refract", [i, n, f32(2.0)]).tolist() == [[0.0, 0.0, 0.0]]


def test_cross_product_of_x_and_y_is_z():
    x = np.array([[1.0, 0, 0]], np.float32)
    y = np.array([[0.0, 1, 0]], np.float32)
    assert call_builtin("cross", [x, y]).tolist() == [[0.0, 0.0, 1.0]]


def test_outer_product_puts_c_in_the_columns_scaled_by_r():
    c = np.array([[1.0, 2.0]], np.float32)
    r = np.array([[3.0, 4.0, 5.0]], np.float32)
    m = call_builtin("outerProduct", [c, r])  # mat3x2: 3 columns of 2 rows
    assert m.shape == (1, 3, 2)
    assert m[0].tolist() == [[3.0, 6.0], [4.0, 8.0], [5.0, 10.0]]


def test_float_builtins_return_float32_by_default_and_float64_on_request():
    assert call_builtin("sin", [f32(1.0)]).dtype == np.float32
    assert call_builtin("sin", [np.array([1.0])]).dtype == np.float64


@pytest.mark.parametrize("name", ["sin", "cos", "exp", "log2", "sqrt", "inversesqrt", "floor",
                                  "fract", "abs", "sign", "radians", "degrees", "ceil"])
def test_unary_builtins_match_the_scalar_constant_folder(name):
    rng = np.random.default_rng(7)
    xs = rng.uniform(0.01, 20, 64).astype(np.float32)
    got = call_builtin(name, [xs])
    for x, value in zip(xs, got):
        want = fold_builtin(name, [make_value(FLOAT, [float(x)])], FLOAT).data[0]
        assert value == pytest.approx(want, rel=2e-6, abs=1e-6)


@pytest.mark.parametrize("name", ["pow", "mod", "min", "max", "atan", "step", "distance", "dot"])
def test_binary_builtins_match_the_scalar_constant_folder(name):
    rng = np.random.default_rng(11)
    a = rng.uniform(0.1, 10, (32, 3)).astype(np.float32)
    b = rng.uniform(0.1, 10, (32, 3)).astype(np.float32)
    result_type = FLOAT if name in ("distance", "dot") else VEC3
    got = call_builtin(name, [a, b])
    for i in range(a.shape[0]):
        want = fold_builtin(name, [make_value(VEC3, a[i].tolist()), make_value(VEC3, b[i].tolist())],
                            result_type).data
        assert np.atleast_1d(got[i]) == pytest.approx(list(want), rel=1e-5, abs=1e-6)


@pytest.mark.parametrize("size", [2, 3, 4])
def test_dot_adds_the_products_in_component_order_as_numpy_sums_them(size):
    rng = np.random.default_rng(size)
    x = rng.uniform(-1e3, 1e3, (500, size)).astype(np.float32)
    y = rng.uniform(-1, 1, (500, size)).astype(np.float32)
    for a, b in ((x, y), (np.asfortranarray(x), np.asfortranarray(y))):
        result = call_builtin("dot", [a, b])
        assert result.dtype == np.float32
        assert np.array_equal(result, np.sum(x * y, axis=-1, dtype=np.float32))
