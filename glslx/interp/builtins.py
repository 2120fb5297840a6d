"""The built-in functions of GLSL 1.10/1.20 and ES 1.00, vectorised.

Each function takes the argument arrays (scalars ``(N,)``, vectors
``(N, k)``, matrices ``(N, cols, rows)``), computes in the float dtype of
the program (float32 unless float64 is asked for) and returns the result.
Component-wise functions replicate a scalar argument against a vector one,
as the ``genType f(genType, float)`` overloads specify (GLSL 1.10 §8).

Texture lookups (:mod:`.texture`), derivatives (:mod:`.derivatives`) and
``ftransform`` need the pipeline's state; :mod:`.compile` routes them.
Noise functions return 0, which GLSL 1.10 §8.9 allows only loosely ("the
noise functions ... return values in [-1, 1] with an average of 0"); Mesa
returns 0 as well.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

Builtin = Callable[..., np.ndarray]
BUILTINS: dict[str, Builtin] = {}


def builtin(*names: str):
    def register(function):
        for name in names:
            BUILTINS[name] = function
        return function
    return register


def componentwise(*arrays):
    """Scalars ``(N,)`` widened to ``(N, 1)`` when a vector takes part."""
    if any(np.ndim(a) == 2 for a in arrays):
        return [a[:, None] if np.ndim(a) == 1 else a for a in arrays]
    return list(arrays)


def _float(function):
    """A component-wise float function with IEEE results (no warnings)."""
    def apply(*args, **_):
        with np.errstate(all="ignore"):
            return function(*componentwise(*args))
    return apply


def _register_float(names_and_functions: dict[str, Callable]) -> None:
    for name, function in names_and_functions.items():
        BUILTINS[name] = _float(function)


# -- §8.1 angle and trigonometry, §8.2 exponential --------------------------


def _atan(y, x=None):
    """``atan(y, x)``: "Returns the angle whose tangent is y/x.  The signs
    of x and y are used to determine what quadrant the angle is in.  The
    range of values returned by this function is [-pi, pi]"; ``atan(y_over_x)``
    is in [-pi/2, pi/2]."""
    if x is None:
        return np.arctan(y)
    return np.arctan2(y, x).astype(y.dtype)


def _inversesqrt(x):
    """``inversesqrt(x) = 1 / sqrt(x)``."""
    return (1 / np.sqrt(x)).astype(x.dtype)


def _pow(x, y):
    """``pow(x, y)``: "Results are undefined if x < 0.  Results are
    undefined if x = 0 and y <= 0."  Computed as IEEE pow."""
    return np.power(x, y)


_register_float({
    "radians": lambda d: d * np.asarray(np.pi / 180, d.dtype),
    "degrees": lambda r: r * np.asarray(180 / np.pi, r.dtype),
    "sin": np.sin, "cos": np.cos, "tan": np.tan,
    "asin": np.arcsin, "acos": np.arccos, "atan": _atan,
    "sinh": np.sinh, "cosh": np.cosh, "tanh": np.tanh,
    "asinh": np.arcsinh, "acosh": np.arccosh, "atanh": np.arctanh,
    "pow": _pow, "exp": np.exp, "log": np.log, "exp2": np.exp2, "log2": np.log2,
    "sqrt": np.sqrt, "inversesqrt": _inversesqrt,
})


# -- §8.3 common functions ---------------------------------------------------


def _fract(x):
    """``fract(x) = x - floor(x)``."""
    return x - np.floor(x)


def _mod(x, y):
    """``mod(x, y) = x - y * floor(x / y)``."""
    return x - y * np.floor(x / y)


def _min(x, y):
    """``min(x, y)``: "Returns y if y < x, otherwise it returns x"."""
    return np.where(y < x, y, x)


def _max(x, y):
    """``max(x, y)``: "Returns y if x < y, otherwise it returns x"."""
    return np.where(x < y, y, x)


def _clamp(x, lo, hi):
    """``clamp(x, minVal, maxVal) = min(max(x, minVal), maxVal)``."""
    return _min(_max(x, lo), hi)


def _mix(x, y, a):
    """``mix(x, y, a) = x * (1 - a) + y * a``; a bool ``a`` (GLSL 1.30)
    selects y where true."""
    if a.dtype == np.bool_:
        return np.where(a, y, x)
    return x * (1 - a) + y * a


def _step(edge, x):
    """``step(edge, x)``: "Returns 0.0 if x < edge, otherwise it returns 1.0"."""
    return np.where(x < edge, 0, 1).astype(np.result_type(edge, x))


def _smoothstep(edge0, edge1, x):
    """``t = clamp((x - edge0) / (edge1 - edge0), 0, 1); return t * t * (3 - 2 * t)``."""
    t = _clamp((x - edge0) / (edge1 - edge0), 0, 1)
    return t * t * (3 - 2 * t)


def _sign(x):
    """"Returns 1.0 if x > 0, 0.0 if x = 0, or -1.0 if x < 0"."""
    return np.sign(x)


def _round_even(x):
    """``roundEven``: "A fractional part of 0.5 will round toward the nearest even whole number"."""
    return np.rint(x)


def _round(x):
    """``round``: the direction of 0.5 is up to the implementation; away from zero here."""
    return (np.sign(x) * np.floor(np.abs(x) + 0.5)).astype(x.dtype)


_register_float({
    "abs": np.abs, "sign": _sign, "floor": np.floor, "ceil": np.ceil, "fract": _fract,
    "trunc": np.trunc, "truncate": np.trunc, "round": _round, "roundEven": _round_even,
    "mod": _mod, "min": _min, "max": _max, "clamp": _clamp, "mix": _mix,
    "step": _step, "smoothstep": _smoothstep,
    "isnan": np.isnan, "isinf": np.isinf,
})


# -- §8.4 geometric functions ------------------------------------------------


def _sum_components(x):
    """The components of (N, k) vectors added in order, x[0] + x[1] + ... (as
    ``np.sum`` adds a handful of them, but one pass over N per component)."""
    if np.ndim(x) == 1:
        return x
    total = x[:, 0]
    for i in range(1, x.shape[1]):
        total = total + x[:, i]
    return total


@builtin("dot")
def dot(x, y, **_):
    """``dot(x, y) = x[0]*y[0] + x[1]*y[1] + ...``."""
    return _sum_components(x * y)


@builtin("length")
def length(x, **_):
    """``length(x) = sqrt(x[0]^2 + x[1]^2 + ...)``."""
    with np.errstate(all="ignore"):
        return np.sqrt(dot(x, x))


@builtin("distance")
def distance(p0, p1, **_):
    """``distance(p0, p1) = length(p0 - p1)``."""
    return length(p0 - p1)


@builtin("cross")
def cross(x, y, **_):
    """``cross(x, y) = (x1*y2 - y1*x2, x2*y0 - y2*x0, x0*y1 - y0*x1)``."""
    return np.stack([x[:, 1] * y[:, 2] - y[:, 1] * x[:, 2],
                     x[:, 2] * y[:, 0] - y[:, 2] * x[:, 0],
                     x[:, 0] * y[:, 1] - y[:, 0] * x[:, 1]], axis=1)


@builtin("normalize")
def normalize(x, **_):
    """``normalize(x) = x / length(x)``."""
    with np.errstate(all="ignore"):
        size = length(x)
        return x / (size[:, None] if np.ndim(x) == 2 else size)


def _per_invocation(scalar, like):
    return scalar[:, None] if np.ndim(like) == 2 else scalar


@builtin("faceforward")
def faceforward(n, i, nref, **_):
    """"If dot(Nref, I) < 0 return N, otherwise return -N"."""
    return np.where(_per_invocation(dot(nref, i) < 0, n), n, -n)


@builtin("reflect")
def reflect(i, n, **_):
    """``reflect(I, N) = I - 2 * dot(N, I) * N``."""
    return i - 2 * _per_invocation(dot(n, i), i) * n


@builtin("refract")
def refract(i, n, eta, **_):
    """``k = 1.0 - eta * eta * (1.0 - dot(N, I) * dot(N, I))``; "if (k < 0.0)
    return genType(0.0) else return eta * I - (eta * dot(N, I) + sqrt(k)) * N"."""
    d = dot(n, i)
    with np.errstate(all="ignore"):
        k = 1 - eta * eta * (1 - d * d)
        r = _per_invocation(eta, i) * i - _per_invocation(eta * d + np.sqrt(np.maximum(k, 0)), i) * n
    return np.where(_per_invocation(k < 0, i), 0, r).astype(i.dtype)


# -- §8.5 matrix functions ---------------------------------------------------


@builtin("matrixCompMult")
def matrix_comp_mult(x, y, **_):
    """"result[i][j] is the scalar product of x[i][j] and y[i][j]"."""
    return x * y


@builtin("outerProduct")
def outer_product(c, r, **_):
    """GLSL 1.20 §8.5: "Treats the first parameter c as a column vector ...
    and the second parameter r as a row vector ... and does a linear
    algebraic matrix multiply c * r"; result[col][row] = c[row] * r[col]."""
    return r[:, :, None] * c[:, None, :]


@builtin("transpose")
def transpose(m, **_):
    return np.swapaxes(m, 1, 2)


@builtin("determinant")
def determinant(m, **_):
    return np.linalg.det(m.astype(np.float64)).astype(m.dtype)


@builtin("inverse")
def inverse(m, **_):
    with np.errstate(all="ignore"):
        # Column-major storage is the transpose; inv(A^T) = inv(A)^T.
        try:
            return np.linalg.inv(m.astype(np.float64)).astype(m.dtype)
        except np.linalg.LinAlgError:
            return np.full_like(m, np.nan)


# -- §8.6 vector relational functions ----------------------------------------

for _name, _op in {"lessThan": np.less, "lessThanEqual": np.less_equal,
                   "greaterThan": np.greater, "greaterThanEqual": np.greater_equal,
                   "equal": np.equal, "notEqual": np.not_equal}.items():
    BUILTINS[_name] = (lambda op: lambda x, y, **_: op(x, y))(_op)


@builtin("any")
def any_(x, **_):
    return np.any(x, axis=-1)


@builtin("all")
def all_(x, **_):
    return np.all(x, axis=-1)


@builtin("not")
def not_(x, **_):
    return ~x


# -- §8.9 noise ---------------------------------------------------------------


def _noise(size):
    def apply(x, **_):
        n = x.shape[0]
        return np.zeros((n,) if size == 1 else (n, size), x.dtype if x.dtype.kind == "f" else np.float32)
    return apply


for _size in (1, 2, 3, 4):
    BUILTINS[f"noise{_size}"] = _noise(_size)


def integer_builtin(name: str, args):
    """Integer overloads of abs/sign/min/max/clamp (GLSL 1.30)."""
    args = componentwise(*args)
    if name == "abs":
        return np.abs(args[0])
    if name == "sign":
        return np.sign(args[0]).astype(args[0].dtype)
    if name == "min":
        return np.minimum(*args)
    if name == "max":
        return np.maximum(*args)
    if name == "clamp":
        return np.minimum(np.maximum(args[0], args[1]), args[2])
    raise KeyError(name)


def call_builtin(name: str, args: list[np.ndarray]) -> np.ndarray:
    """Apply the built-in ``name`` to already converted arguments."""
    if args and args[0].dtype.kind in "iu" and name in ("abs", "sign", "min", "max", "clamp"):
        return integer_builtin(name, args)
    return BUILTINS[name](*args)
