"""dFdx, dFdy and fwidth from 2x2 pixel quads.

The pipeline runs fragments in quads: invocations ``4q + 0 .. 4q + 3`` are
the pixels (x, y), (x+1, y), (x, y+1), (x+1, y+1) of quad ``q`` (helper
invocations fill a quad's uncovered pixels).  GLSL 1.10 §8.8: "Derivatives
are computed using local differencing"; "dFdx(p) ... derivative in x using
local differencing", "fwidth(p) = abs(dFdx(p)) + abs(dFdy(p))".  Here each
pixel uses the difference along its own row (dFdx) or column (dFdy) of its
quad.  Outside a fragment shader (or without quads) derivatives are 0, as
§8.8 specifies for the vertex shader: "derivatives ... return 0".
"""

from __future__ import annotations

import numpy as np


def _quads(value):
    return value.reshape((-1, 4) + value.shape[1:])


def dfdx(value: np.ndarray, quads: bool = True) -> np.ndarray:
    if not quads or value.shape[0] % 4:
        return np.zeros_like(value)
    q = _quads(value)
    top = q[:, 1] - q[:, 0]
    bottom = q[:, 3] - q[:, 2]
    return np.stack([top, top, bottom, bottom], axis=1).reshape(value.shape)


def dfdy(value: np.ndarray, quads: bool = True) -> np.ndarray:
    if not quads or value.shape[0] % 4:
        return np.zeros_like(value)
    q = _quads(value)
    left = q[:, 2] - q[:, 0]
    right = q[:, 3] - q[:, 1]
    return np.stack([left, right, left, right], axis=1).reshape(value.shape)


def fwidth(value: np.ndarray, quads: bool = True) -> np.ndarray:
    return np.abs(dfdx(value, quads)) + np.abs(dfdy(value, quads))
