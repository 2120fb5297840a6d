"""Evaluation of built-in function calls in constant expressions.

GLSL 1.20 §4.3.3: a constant expression may be "a built-in function call
whose arguments are all constant expressions, with the exception of the
texture lookup functions"; 1.20 also excludes the noise functions, and
derivatives, ``ftransform`` and functions with ``out`` parameters (``modf``,
``frexp``) have no constant value.  :func:`fold_builtin` returns ``None`` for
those and for names it does not know.

Definitions follow the spec chapters: §8.1 angle and trigonometry, §8.2
exponential, §8.3 common, §8.4 geometric, §8.5 matrix, §8.6 vector
relational (1.10/1.20/ES 1.00), plus the GLSL 1.30-4.00 additions that have a
closed form (hyperbolic functions, ``trunc round roundEven isnan isinf``,
integer ``abs sign min max clamp``, ``determinant inverse``, float bit casts,
``fma ldexp``, packing and the integer bit functions of 4.00 §8.8).

Functions apply component-wise over vectors, with a scalar argument
replicated for the scalar overloads (``mod(vec3, float)``,
``clamp(vec3, float, float)``, ``mix(vec3, vec3, float)``,
``step(float, vec3)``).  Float results are computed in double precision and
rounded to float32 once per component; ``mod`` follows its defining formula
with float32 rounding after each step.  Domain errors give IEEE results
(``sqrt(-1)`` is NaN, ``log(0)`` is -inf), never a Python exception.
"""

from __future__ import annotations

import math
import struct

from ..types import ScalarKind, Type
from .constant import (
    ConstantError,
    ConstValue,
    broadcast,
    common_kind,
    components_as,
    exact_sum,
    ieee_divide,
    make_value,
    round_float32,
    wrap_uint,
)

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Callable, Optional, Sequence

    Folder = Callable[[Sequence[ConstValue], Type], Optional[ConstValue]]

_BOOL, _INT, _UINT, _FLOAT, _DOUBLE = (ScalarKind.BOOL, ScalarKind.INT, ScalarKind.UINT,
                                        ScalarKind.FLOAT, ScalarKind.DOUBLE)

_FOLDERS: dict[str, Folder] = {}


def _folds(*names: str) -> Callable[[Folder], Folder]:
    """Register a folder for the built-in functions ``names``."""
    def register(folder: Folder) -> Folder:
        for name in names:
            _FOLDERS[name] = folder
        return folder
    return register


def foldable_builtins() -> frozenset[str]:
    """The names :func:`fold_builtin` can evaluate."""
    return frozenset(_FOLDERS)


def fold_builtin(name: str, args: list[ConstValue], result_type: Type) -> Optional[ConstValue]:
    """The value of the call ``name(args)`` whose type the checker resolved
    to ``result_type``; ``None`` for a function without a constant value
    (texture lookups, noise, derivatives, ``ftransform``), an unknown name
    or arguments that do not fit an overload (a wrong count included)."""
    folder = _FOLDERS.get(name)
    if folder is None or not args or any(a.type.base is None for a in args):
        return None
    try:
        return folder(args, result_type)
    except (ArithmeticError, ValueError, IndexError, TypeError):
        return None


# ---------------------------------------------------------------------------
# Helpers


def _float_kind(args: Sequence[ConstValue], result_type: Type) -> ScalarKind:
    """The float kind a float function computes in: the result's, or double
    when an argument is double, else float (int arguments convert by GLSL
    1.20 §4.1.10)."""
    if result_type.base is not None and result_type.base.is_float_based:
        return result_type.base
    return _DOUBLE if any(a.type.base is _DOUBLE for a in args) else _FLOAT


def _rounding(kind: ScalarKind) -> Callable[[float], float]:
    return round_float32 if kind is _FLOAT else float


def _map(function: Callable, args: Sequence[ConstValue], result_type: Type,
         kind: ScalarKind) -> Optional[ConstValue]:
    """Apply ``function`` per component to the arguments converted to
    ``kind``, replicating scalar arguments."""
    rows = broadcast(*(components_as(a, kind) for a in args))
    if rows is None:
        return None
    return make_value(result_type, (function(*xs) for xs in rows))


def _float_function(function: Callable[..., float]) -> Folder:
    """A folder for a component-wise float function (genType f(genType...))."""
    def folder(args, result_type):
        return _map(function, args, result_type, _float_kind(args, result_type))
    return folder


def _vector(value: ConstValue, kind: ScalarKind) -> tuple:
    return components_as(value, kind)


# ---------------------------------------------------------------------------
# §8.1 Angle and trigonometry functions (hyperbolic ones from GLSL 1.30)


def _periodic(function: Callable[[float], float]) -> Callable[[float], float]:
    """sin/cos/tan: NaN for an infinite argument."""
    return lambda x: function(x) if math.isfinite(x) else math.nan


def _asin(x: float) -> float:
    return math.asin(x) if abs(x) <= 1 else math.nan


def _acos(x: float) -> float:
    return math.acos(x) if abs(x) <= 1 else math.nan


def _sinh(x: float) -> float:
    try:
        return math.sinh(x)
    except OverflowError:
        return math.copysign(math.inf, x)


def _cosh(x: float) -> float:
    try:
        return math.cosh(x)
    except OverflowError:
        return math.inf


def _acosh(x: float) -> float:
    return math.acosh(x) if x >= 1 else math.nan


def _atanh(x: float) -> float:
    if abs(x) == 1:
        return math.copysign(math.inf, x)
    return math.atanh(x) if abs(x) < 1 else math.nan


_folds("radians")(_float_function(lambda x: x * (math.pi / 180.0)))
_folds("degrees")(_float_function(lambda x: x * (180.0 / math.pi)))
_folds("sin")(_float_function(_periodic(math.sin)))
_folds("cos")(_float_function(_periodic(math.cos)))
_folds("tan")(_float_function(_periodic(math.tan)))
_folds("asin")(_float_function(_asin))
_folds("acos")(_float_function(_acos))
_folds("sinh")(_float_function(_sinh))
_folds("cosh")(_float_function(_cosh))
_folds("tanh")(_float_function(math.tanh))
_folds("asinh")(_float_function(math.asinh))
_folds("acosh")(_float_function(_acosh))
_folds("atanh")(_float_function(_atanh))


@_folds("atan")
def _fold_atan(args, result_type):
    """``atan(y_over_x)`` in [-pi/2, pi/2]; ``atan(y, x)`` in [-pi, pi]
    with the quadrant from the signs of x and y."""
    function = math.atan if len(args) == 1 else math.atan2
    return _map(function, args, result_type, _float_kind(args, result_type))


# ---------------------------------------------------------------------------
# §8.2 Exponential functions


def _is_odd_integer(y: float) -> bool:
    return math.isfinite(y) and y == math.floor(y) and math.fmod(y, 2.0) != 0


def _pow(x: float, y: float) -> float:
    """``x`` to the ``y`` as IEEE ``pow``: NaN for a negative base and a
    non-integer exponent (the spec leaves x < 0 undefined), inf for a zero
    base and a negative exponent."""
    try:
        return math.pow(x, y)
    except OverflowError:
        return -math.inf if x < 0 and _is_odd_integer(y) else math.inf
    except ValueError:
        if x == 0 and y < 0:
            return -math.inf if math.copysign(1.0, x) < 0 and _is_odd_integer(y) else math.inf
        return math.nan


def _exp(x: float) -> float:
    try:
        return math.exp(x)
    except OverflowError:
        return math.inf


def _logarithm(function: Callable[[float], float]) -> Callable[[float], float]:
    """log/log2: -inf at 0, NaN below."""
    def logarithm(x: float) -> float:
        if x == 0:
            return -math.inf
        if x < 0:
            return math.nan
        return function(x)
    return logarithm


def _sqrt(x: float) -> float:
    return math.sqrt(x) if not x < 0 else math.nan


def _inversesqrt(x: float) -> float:
    if x == 0:
        return math.copysign(math.inf, x)
    return 1.0 / math.sqrt(x) if not x < 0 else math.nan


_folds("pow")(_float_function(_pow))
_folds("exp")(_float_function(_exp))
_folds("log")(_float_function(_logarithm(math.log)))
_folds("exp2")(_float_function(lambda x: _pow(2.0, x)))
_folds("log2")(_float_function(_logarithm(math.log2)))
_folds("sqrt")(_float_function(_sqrt))
_folds("inversesqrt")(_float_function(_inversesqrt))


# ---------------------------------------------------------------------------
# §8.3 Common functions


def _integral(function: Callable[[float], int]) -> Callable[[float], float]:
    """floor/ceil/trunc/round over floats: infinities and NaN pass through,
    a zero result keeps the argument's sign (``ceil(-0.5)`` is -0.0)."""
    def integral(x: float) -> float:
        if not math.isfinite(x):
            return x
        result = float(function(x))
        return math.copysign(result, x) if result == 0 else result
    return integral


def _round_half_away(x: float) -> int:
    """``round``: the spec lets the implementation choose the direction of
    a .5 fraction; this rounds it away from zero (as C ``round``)."""
    if abs(x) >= 2.0 ** 52:
        return int(x)
    return int(math.copysign(math.floor(abs(x) + 0.5), x))


def _round_half_even(x: float) -> int:
    """``roundEven``: "a fractional part of 0.5 will round toward the
    nearest even whole number" (GLSL 1.30 §8.3)."""
    return round(x)


_floor, _ceil = _integral(math.floor), _integral(math.ceil)
_folds("floor")(_float_function(_floor))
_folds("ceil")(_float_function(_ceil))
_folds("trunc")(_float_function(_integral(math.trunc)))
# GL_EXT_gpu_shader4 §8.3: "truncate" is GLSL 1.30's trunc under its older name.
_folds("truncate")(_float_function(_integral(math.trunc)))
_folds("round")(_float_function(_integral(_round_half_away)))
_folds("roundEven")(_float_function(_integral(_round_half_even)))
_folds("fract")(_float_function(lambda x: x - _floor(x)))


@_folds("mod")
def _fold_mod(args, result_type):
    """``mod(x, y) = x - y * floor(x / y)``, rounding after each step."""
    kind = _float_kind(args, result_type)
    rnd = _rounding(kind)

    def mod(x, y):
        return x - rnd(y * _floor(rnd(ieee_divide(x, y))))
    return _map(mod, args, result_type, kind)


def _generic_kind(args: Sequence[ConstValue], result_type: Type) -> ScalarKind:
    """The kind of a genType/genIType/genUType function: the result's."""
    return result_type.base or common_kind(*(a.type.base for a in args))


def _min(x, y):
    """``min(x, y)``: "Returns y if y < x, otherwise it returns x"."""
    return y if y < x else x


def _max(x, y):
    """``max(x, y)``: "Returns y if x < y, otherwise it returns x"."""
    return y if x < y else x


def _abs(x):
    return abs(x)


def _sign(x):
    """1 if x > 0, 0 if x = 0, -1 if x < 0 (NaN stays NaN, zero keeps its
    sign)."""
    if x > 0:
        return type(x)(1)
    if x < 0:
        return type(x)(-1)
    return x


def _generic_function(function: Callable) -> Folder:
    def folder(args, result_type):
        return _map(function, args, result_type, _generic_kind(args, result_type))
    return folder


_folds("abs")(_generic_function(_abs))
_folds("sign")(_generic_function(_sign))
_folds("min")(_generic_function(_min))
_folds("max")(_generic_function(_max))
_folds("clamp")(_generic_function(lambda x, low, high: _min(_max(x, low), high)))


@_folds("mix")
def _fold_mix(args, result_type):
    """``mix(x, y, a) = x * (1 - a) + y * a``; with a bool ``a`` (GLSL 1.30)
    it selects y where ``a`` is true and x elsewhere."""
    if len(args) != 3:
        return None
    if args[2].type.base is _BOOL:
        kind = _generic_kind(args[:2], result_type)
        rows = broadcast(components_as(args[0], kind), components_as(args[1], kind), args[2].data)
        return None if rows is None else make_value(result_type, (y if a else x for x, y, a in rows))
    return _map(lambda x, y, a: x * (1.0 - a) + y * a, args, result_type,
                _float_kind(args, result_type))


_folds("step")(_float_function(lambda edge, x: 0.0 if x < edge else 1.0))


def _smoothstep(edge0: float, edge1: float, x: float) -> float:
    """``t = clamp((x - edge0) / (edge1 - edge0), 0, 1); t * t * (3 - 2t)``."""
    t = _min(_max(ieee_divide(x - edge0, edge1 - edge0), 0.0), 1.0)
    return t * t * (3.0 - 2.0 * t)


_folds("smoothstep")(_float_function(_smoothstep))


def _fma(a: float, b: float, c: float) -> float:
    """``a * b + c`` with one rounding (GLSL 4.00 §8.3)."""
    if all(math.isfinite(v) for v in (a, b, c)):
        from fractions import Fraction  # only here: fractions imports decimal, a cost at every start

        return float(Fraction(a) * Fraction(b) + Fraction(c))
    return a * b + c


_folds("fma")(_float_function(_fma))


def _bool_result(test: Callable[[float], bool]) -> Folder:
    def folder(args, result_type):
        kind = _DOUBLE if args[0].type.base is _DOUBLE else _FLOAT
        return _map(test, args, result_type, kind)
    return folder


_folds("isnan")(_bool_result(math.isnan))
_folds("isinf")(_bool_result(math.isinf))


@_folds("ldexp")
def _fold_ldexp(args, result_type):
    """``ldexp(x, exp) = x * 2**exp`` (GLSL 4.00 §8.3)."""
    kind = _float_kind(args[:1], result_type)
    rows = broadcast(components_as(args[0], kind), components_as(args[1], _INT))

    def ldexp(x, e):
        try:
            return math.ldexp(x, e)
        except OverflowError:
            return math.copysign(math.inf, x)
    return None if rows is None else make_value(result_type, (ldexp(x, e) for x, e in rows))


_INT_BITS, _UINT_BITS, _FLOAT_BITS = struct.Struct("<i"), struct.Struct("<I"), struct.Struct("<f")


def _bits_to_int(x: float) -> int:
    return _INT_BITS.unpack(_FLOAT_BITS.pack(x))[0]


def _bits_to_uint(x: float) -> int:
    return _UINT_BITS.unpack(_FLOAT_BITS.pack(x))[0]


def _int_bits_to_float(i: int) -> float:
    return _FLOAT_BITS.unpack(_UINT_BITS.pack(wrap_uint(i)))[0]


@_folds("floatBitsToInt", "floatBitsToUint")
def _fold_float_bits(args, result_type):
    """The bit pattern of a float as int/uint (GLSL 3.30 §8.3)."""
    function = _bits_to_int if result_type.base is _INT else _bits_to_uint
    return _map(function, args, result_type, _FLOAT)


@_folds("intBitsToFloat", "uintBitsToFloat")
def _fold_bits_float(args, result_type):
    """The float whose bit pattern is the int/uint argument (GLSL 3.30
    §8.3).  The result is kept bit-exact, NaN payloads included."""
    rows = [_int_bits_to_float(i) for i in args[0].data]
    if len(rows) != result_type.components or result_type.base is not _FLOAT:
        return None
    return ConstValue(result_type, tuple(rows))


# ---------------------------------------------------------------------------
# §8.4 Geometric functions


def _dot(x: Sequence[float], y: Sequence[float]) -> float:
    return exact_sum(a * b for a, b in zip(x, y))


def _length(x: Sequence[float]) -> float:
    return _sqrt(_dot(x, x))


def _geometric_args(args: Sequence[ConstValue], result_type: Type) -> tuple[ScalarKind, list[tuple]]:
    kind = _float_kind(args, result_type)
    return kind, [_vector(a, kind) for a in args]


@_folds("length")
def _fold_length(args, result_type):
    """``length(x) = sqrt(x[0]^2 + x[1]^2 + ...)``."""
    _, (x,) = _geometric_args(args, result_type)
    return make_value(result_type, (_length(x),))


@_folds("distance")
def _fold_distance(args, result_type):
    """``distance(p0, p1) = length(p0 - p1)``."""
    _, (p0, p1) = _geometric_args(args, result_type)
    return make_value(result_type, (_length([a - b for a, b in zip(p0, p1)]),))


@_folds("dot")
def _fold_dot(args, result_type):
    """``dot(x, y) = x[0]*y[0] + x[1]*y[1] + ...``."""
    _, (x, y) = _geometric_args(args, result_type)
    return make_value(result_type, (_dot(x, y),)) if len(x) == len(y) else None


@_folds("cross")
def _fold_cross(args, result_type):
    """``cross(x, y) = (x1*y2 - y1*x2, x2*y0 - y2*x0, x0*y1 - y0*x1)``."""
    _, (x, y) = _geometric_args(args, result_type)
    if len(x) != 3 or len(y) != 3:
        return None
    return make_value(result_type, (x[1] * y[2] - y[1] * x[2],
                                    x[2] * y[0] - y[2] * x[0],
                                    x[0] * y[1] - y[0] * x[1]))


@_folds("normalize")
def _fold_normalize(args, result_type):
    """``normalize(x) = x / length(x)`` (NaN for a zero vector)."""
    _, (x,) = _geometric_args(args, result_type)
    size = _length(x)
    return make_value(result_type, (ieee_divide(c, size) for c in x))


@_folds("faceforward")
def _fold_faceforward(args, result_type):
    """``faceforward(N, I, Nref)``: "If dot(Nref, I) < 0 return N, otherwise
    return -N"."""
    _, (n, i, nref) = _geometric_args(args, result_type)
    sign = 1.0 if _dot(nref, i) < 0 else -1.0
    return make_value(result_type, (sign * c for c in n))


@_folds("reflect")
def _fold_reflect(args, result_type):
    """``reflect(I, N) = I - 2 * dot(N, I) * N``."""
    _, (i, n) = _geometric_args(args, result_type)
    d = _dot(n, i)
    return make_value(result_type, (a - 2.0 * d * b for a, b in zip(i, n)))


@_folds("refract")
def _fold_refract(args, result_type):
    """``refract(I, N, eta)``: ``k = 1 - eta^2 * (1 - dot(N, I)^2)``; zero
    if ``k < 0``, else ``eta * I - (eta * dot(N, I) + sqrt(k)) * N``."""
    _, (i, n, (eta,)) = _geometric_args(args, result_type)
    d = _dot(n, i)
    k = 1.0 - eta * eta * (1.0 - d * d)
    if k < 0:
        return make_value(result_type, (0.0 for _ in i))
    factor = eta * d + math.sqrt(k)
    return make_value(result_type, (eta * a - factor * b for a, b in zip(i, n)))


# ---------------------------------------------------------------------------
# §8.5 Matrix functions (outerProduct, transpose: 1.20; determinant: 1.50;
# inverse: 1.40)


def _rows_of(value: ConstValue, kind: ScalarKind) -> list[list[float]]:
    """A matrix as a list of rows (``m[r][c]``) from column-major data."""
    data, rows, cols = _vector(value, kind), value.type.rows, value.type.cols
    return [[data[c * rows + r] for c in range(cols)] for r in range(rows)]


def _column_major(rows: list[list[float]]) -> list[float]:
    return [rows[r][c] for c in range(len(rows[0])) for r in range(len(rows))]


@_folds("matrixCompMult")
def _fold_matrix_comp_mult(args, result_type):
    """``matrixCompMult(x, y)``: ``result[i][j] = x[i][j] * y[i][j]``."""
    if len(args) != 2 or args[0].type != args[1].type or not args[0].type.is_matrix:
        return None
    return _map(lambda a, b: a * b, args, result_type, _float_kind(args, result_type))


@_folds("outerProduct")
def _fold_outer_product(args, result_type):
    """``outerProduct(c, r)``: column vector ``c`` times row vector ``r``,
    a matrix of ``len(r)`` columns and ``len(c)`` rows."""
    _, (c, r) = _geometric_args(args, result_type)
    return make_value(result_type, (c[i] * r[j] for j in range(len(r)) for i in range(len(c))))


@_folds("transpose")
def _fold_transpose(args, result_type):
    """``transpose(m)``."""
    (m,) = args
    if not m.type.is_matrix:
        return None
    rows = _rows_of(m, m.type.base)
    return make_value(result_type, _column_major([list(col) for col in zip(*rows)]))


def _minor(m: list[list[float]], row: int, col: int) -> list[list[float]]:
    return [[v for c, v in enumerate(line) if c != col] for r, line in enumerate(m) if r != row]


def _determinant(m: list[list[float]]) -> float:
    """Laplace expansion along the first row."""
    if len(m) == 1:
        return m[0][0]
    if len(m) == 2:
        return m[0][0] * m[1][1] - m[0][1] * m[1][0]
    return exact_sum((-1.0) ** c * m[0][c] * _determinant(_minor(m, 0, c)) for c in range(len(m)))


def _square_rows(args: Sequence[ConstValue], result_type: Type) -> Optional[list[list[float]]]:
    (m,) = args
    if not (m.type.is_matrix and m.type.is_square):
        return None
    return _rows_of(m, _float_kind(args, result_type))


@_folds("determinant")
def _fold_determinant(args, result_type):
    """``determinant(m)`` of a square matrix."""
    rows = _square_rows(args, result_type)
    return None if rows is None else make_value(result_type, (_determinant(rows),))


@_folds("inverse")
def _fold_inverse(args, result_type):
    """``inverse(m)``: the adjugate divided by the determinant (the spec
    leaves a singular matrix undefined; this gives IEEE infinities/NaN)."""
    rows = _square_rows(args, result_type)
    if rows is None:
        return None
    n, det = len(rows), _determinant(rows)
    inverse = [[ieee_divide((-1.0) ** (r + c) * _determinant(_minor(rows, c, r)), det)
                for c in range(n)] for r in range(n)]
    return make_value(result_type, _column_major(inverse))


# ---------------------------------------------------------------------------
# §8.6 Vector relational functions


def _comparison(test: Callable) -> Folder:
    def folder(args, result_type):
        kind = common_kind(*(a.type.base for a in args))
        return _map(test, args, result_type, kind)
    return folder


_folds("lessThan")(_comparison(lambda x, y: x < y))
_folds("lessThanEqual")(_comparison(lambda x, y: x <= y))
_folds("greaterThan")(_comparison(lambda x, y: x > y))
_folds("greaterThanEqual")(_comparison(lambda x, y: x >= y))
_folds("equal")(_comparison(lambda x, y: x == y))
_folds("notEqual")(_comparison(lambda x, y: x != y))


@_folds("any")
def _fold_any(args, result_type):
    """``any(x)``: true if any component of ``x`` is true."""
    return make_value(result_type, (any(args[0].data),))


@_folds("all")
def _fold_all(args, result_type):
    """``all(x)``: true only if all components of ``x`` are true."""
    return make_value(result_type, (all(args[0].data),))


@_folds("not")
def _fold_not(args, result_type):
    """``not(x)``: the component-wise logical complement."""
    return make_value(result_type, (not b for b in args[0].data))


# ---------------------------------------------------------------------------
# GLSL 4.00 §8.4 floating-point pack and unpack functions


def _pack(values: Sequence[float], bits: int, encode: Callable[[float], int]) -> int:
    word = 0
    for i, v in enumerate(values):
        word |= (encode(v) & ((1 << bits) - 1)) << (i * bits)
    return word


def _unpack(word: int, bits: int, count: int) -> list[int]:
    return [(word >> (i * bits)) & ((1 << bits) - 1) for i in range(count)]


def _to_signed(value: int, bits: int) -> int:
    return value - (1 << bits) if value & (1 << (bits - 1)) else value


def _nearest(x: float) -> int:
    return math.floor(x + 0.5)


def _unorm(scale: int) -> Callable[[float], int]:
    """``round(clamp(c, 0, 1) * scale)``."""
    return lambda c: _nearest(_min(_max(c, 0.0), 1.0) * scale) if not math.isnan(c) else 0


def _snorm(scale: int) -> Callable[[float], int]:
    """``round(clamp(c, -1, 1) * scale)``."""
    return lambda c: _nearest(_min(_max(c, -1.0), 1.0) * scale) if not math.isnan(c) else 0


def _half_bits(x: float) -> int:
    try:
        return struct.unpack("<H", struct.pack("<e", x))[0]
    except OverflowError:
        return 0xFC00 if x < 0 else 0x7C00


_PACKINGS = {  # name: (components, bits per component, encoder)
    "packUnorm2x16": (2, 16, _unorm(65535)),
    "packSnorm2x16": (2, 16, _snorm(32767)),
    "packUnorm4x8": (4, 8, _unorm(255)),
    "packSnorm4x8": (4, 8, _snorm(127)),
    "packHalf2x16": (2, 16, _half_bits),
}


def _fold_pack(name: str) -> Folder:
    count, bits, encode = _PACKINGS[name]

    def folder(args, result_type):
        values = _vector(args[0], _FLOAT)
        return make_value(result_type, (_pack(values, bits, encode),)) if len(values) == count else None
    return folder


_UNPACKINGS = {  # name: (components, bits per component, decoder)
    "unpackUnorm2x16": (2, 16, lambda u: u / 65535.0),
    "unpackSnorm2x16": (2, 16, lambda u: _max(_to_signed(u, 16) / 32767.0, -1.0)),
    "unpackUnorm4x8": (4, 8, lambda u: u / 255.0),
    "unpackSnorm4x8": (4, 8, lambda u: _max(_to_signed(u, 8) / 127.0, -1.0)),
    "unpackHalf2x16": (2, 16, lambda u: struct.unpack("<e", struct.pack("<H", u))[0]),
}


def _fold_unpack(name: str) -> Folder:
    count, bits, decode = _UNPACKINGS[name]

    def folder(args, result_type):
        word = wrap_uint(args[0].data[0])
        return make_value(result_type, (decode(u) for u in _unpack(word, bits, count)))
    return folder


for _name in _PACKINGS:
    _folds(_name)(_fold_pack(_name))
for _name in _UNPACKINGS:
    _folds(_name)(_fold_unpack(_name))


@_folds("packDouble2x32")
def _fold_pack_double(args, result_type):
    """A double from a uvec2 (low word, high word)."""
    low, high = (wrap_uint(x) for x in args[0].data)
    return make_value(result_type, struct.unpack("<d", struct.pack("<II", low, high)))


@_folds("unpackDouble2x32")
def _fold_unpack_double(args, result_type):
    """A uvec2 (low word, high word) from a double."""
    return make_value(result_type, struct.unpack("<II", struct.pack("<d", args[0].data[0])))


# ---------------------------------------------------------------------------
# GLSL 4.00 §8.8 integer functions (those without out parameters)


def _check_bit_range(offset: int, bits: int) -> None:
    if offset < 0 or bits < 0 or offset + bits > 32:
        raise ConstantError(f"bit range offset {offset}, bits {bits} in a constant expression is "
                            "outside the 32-bit value, which makes the result undefined; "
                            "use offset >= 0, bits >= 0 and offset + bits <= 32")


@_folds("bitfieldExtract")
def _fold_bitfield_extract(args, result_type):
    """``bitfieldExtract(value, offset, bits)``: bits ``[offset, offset +
    bits - 1]`` in the low bits, sign-extended for signed ints."""
    value, offset, bits = args[0], args[1].data[0], args[2].data[0]
    _check_bit_range(offset, bits)
    signed = value.type.base is _INT

    def extract(v):
        field = (wrap_uint(v) >> offset) & ((1 << bits) - 1)
        return _to_signed(field, bits) if signed and bits else field
    return make_value(result_type, (extract(v) for v in value.data))


@_folds("bitfieldInsert")
def _fold_bitfield_insert(args, result_type):
    """``bitfieldInsert(base, insert, offset, bits)``: ``base`` with bits
    ``[offset, offset + bits - 1]`` replaced by the low bits of ``insert``."""
    base, insert, offset, bits = args[0], args[1], args[2].data[0], args[3].data[0]
    _check_bit_range(offset, bits)
    mask = ((1 << bits) - 1) << offset
    rows = broadcast(base.data, insert.data)
    return make_value(result_type, ((wrap_uint(b) & ~mask) | ((wrap_uint(i) << offset) & mask)
                                    for b, i in rows))


def _reverse_bits(v: int) -> int:
    return int(f"{wrap_uint(v):032b}"[::-1], 2)


def _find_msb(v: int) -> int:
    """The most significant 1 bit (0 bit for a negative int); -1 for 0 and
    -1."""
    if v < 0:
        v = ~v
    return v.bit_length() - 1


def _find_lsb(v: int) -> int:
    v = wrap_uint(v)
    return (v & -v).bit_length() - 1


def _integer_function(function: Callable[[int], int]) -> Folder:
    def folder(args, result_type):
        return make_value(result_type, (function(v) for v in args[0].data))
    return folder


_folds("bitfieldReverse")(_integer_function(_reverse_bits))
_folds("bitCount")(_integer_function(lambda v: bin(wrap_uint(v)).count("1")))
_folds("findMSB")(_integer_function(_find_msb))
_folds("findLSB")(_integer_function(_find_lsb))
