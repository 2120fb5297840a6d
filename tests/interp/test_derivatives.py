"""dFdx / dFdy / fwidth from 2x2 quads (invocations 4q .. 4q+3)."""

from __future__ import annotations

import numpy as np

from glslx.interp.derivatives import dfdx, dfdy, fwidth


def quad_of(x0, y0):
    # (x, y), (x+1, y), (x, y+1), (x+1, y+1)
    return np.array([[x0, y0], [x0 + 1, y0], [x0, y0 + 1], [x0 + 1, y0 + 1]], float)


def test_dfdx_of_x_is_one_and_of_y_is_zero():
    p = np.concatenate([quad_of(0, 0), quad_of(2, 0)])
    f = 3 * p[:, 0] + 5 * p[:, 1]
    assert dfdx(f).tolist() == [3.0] * 8
    assert dfdy(f).tolist() == [5.0] * 8


def test_fwidth_is_the_sum_of_absolute_derivatives():
    p = quad_of(0, 0)
    f = -2 * p[:, 0] + 1 * p[:, 1]
    assert fwidth(f).tolist() == [3.0] * 4


def test_derivatives_are_zero_without_quads():
    assert dfdx(np.arange(3.0), quads=False).tolist() == [0.0, 0.0, 0.0]
