"""Constant-expression values and the folding of operators, constructors,
swizzles, indexing and field selection.

GLSL 1.20 §4.3.3 "Constant Expressions": a constant expression is a literal,
a ``const`` variable, a constructor or built-in call whose arguments are
constant expressions, or an operator applied to constant expressions (ES 1.00
§5.10 says the same).  The semantic checker decides *whether* an expression is
constant and what its type is; this module computes its *value*.

Value model (:class:`ConstValue`):

* scalars and vectors hold their components; matrices hold their components
  in column-major order (GLSL 1.20 §5.4.2: "Matrix components will be
  constructed and consumed in column major order");
* arrays hold a tuple of element values, structs a tuple of field values in
  declaration order;
* ``bool`` components are Python ``bool``, ``int``/``uint`` are Python ``int``
  wrapped to 32 bits, ``float`` is a Python ``float`` rounded to float32 after
  every operation, ``double`` a Python ``float``.

Every public function returns ``None`` for what it cannot fold (a shape the
checker has already reported as an error, an unknown operator) and raises
:class:`ConstantError` only for an error in the constant expression itself
(integer division by zero, an index out of range).  Float arithmetic follows
IEEE 754: no ``OverflowError``/``ValueError``/``ZeroDivisionError`` escapes.
"""

from __future__ import annotations

import math
import struct

from ..records import record
from ..types import (
    BOOL,
    SCALARS,
    ArrayType,
    ScalarKind,
    StructType,
    Type,
    vector_of,
)

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Callable, Iterable, Optional, Sequence

_BOOL, _INT, _UINT, _FLOAT, _DOUBLE = (ScalarKind.BOOL, ScalarKind.INT, ScalarKind.UINT,
                                        ScalarKind.FLOAT, ScalarKind.DOUBLE)
_FLOAT32 = struct.Struct("<f")
_INT_MIN, _INT_MAX, _UINT_MAX = -(2 ** 31), 2 ** 31 - 1, 2 ** 32 - 1


class ConstantError(Exception):
    """An error in a constant expression (integer division by zero, an index
    out of range, a shift count out of range); the message says what to do."""


@record(frozen=True, slots=True)
class ConstValue:
    """The value of a constant expression of GLSL type ``type``.

    ``data`` holds the components of a scalar, vector or matrix (matrices
    column-major: column 0 row 0, column 0 row 1, ...), the element values of
    an array or the field values of a struct.
    """

    type: Type
    data: tuple

    def scalar(self):
        """The Python value of a scalar constant."""
        if not self.type.is_scalar:
            raise ConstantError(f"expected a scalar constant, found a {self.type}; "
                                "select one component first")
        return self.data[0]

    def __str__(self) -> str:
        return to_glsl(self)


# ---------------------------------------------------------------------------
# Scalar representation and conversions


def round_float32(x: float) -> float:
    """``x`` rounded to the nearest float32 (round to nearest even), with
    overflow giving a signed infinity as in IEEE 754."""
    try:
        return _FLOAT32.unpack(_FLOAT32.pack(x))[0]
    except OverflowError:
        return math.copysign(math.inf, x)


def wrap_int(x: int) -> int:
    """``x`` wrapped to a 32-bit two's-complement ``int`` (GLSL 1.30 §4.1.3:
    integer overflow wraps, "the low-order 32 bits are kept")."""
    return ((x - _INT_MIN) & _UINT_MAX) + _INT_MIN


def wrap_uint(x: int) -> int:
    """``x`` modulo 2**32, as a ``uint``."""
    return x & _UINT_MAX


def normalize(kind: ScalarKind, x):
    """Bring the result ``x`` of an operation of scalar kind ``kind`` into the
    value model: bool, 32-bit wrapped int/uint, float32-rounded float."""
    if kind is _BOOL:
        return bool(x)
    if kind is _INT:
        return wrap_int(int(x))
    if kind is _UINT:
        return wrap_uint(int(x))
    if kind is _FLOAT:
        return round_float32(float(x))
    return float(x)


def convert(x, kind: ScalarKind):
    """Convert one scalar to ``kind`` by the constructor rules of GLSL 1.20
    §5.4.1: float -> int drops the fractional part; int or float -> bool is
    ``!= 0``; bool -> int or float is 1/0.  Conversions the spec leaves
    undefined (a NaN, infinite or out-of-range float to an integer) saturate
    to the integer range (NaN gives 0); int <-> uint keep the bit pattern
    (GLSL 1.30 §5.4.1)."""
    if kind is _BOOL:
        return x != 0
    if kind.is_integer:
        if isinstance(x, float):
            low, high = (_INT_MIN, _INT_MAX) if kind is _INT else (0, _UINT_MAX)
            if math.isnan(x):
                return 0
            if x <= low:
                return low
            if x >= high:
                return high
            return int(x)
        return normalize(kind, int(x))
    return normalize(kind, float(x))


_KIND_RANK = {_BOOL: 0, _INT: 1, _UINT: 2, _FLOAT: 3, _DOUBLE: 4}


def common_kind(*kinds: ScalarKind) -> ScalarKind:
    """The kind that implicit conversions (GLSL 1.20 §4.1.10, 4.00 §4.1.10)
    bring mixed operands to: double over float over uint over int."""
    return max(kinds, key=_KIND_RANK.__getitem__)


def components_as(value: ConstValue, kind: ScalarKind) -> tuple:
    """The components of a scalar, vector or matrix converted to ``kind``."""
    if value.type.base is kind:
        return value.data
    return tuple(convert(x, kind) for x in value.data)


def ieee_divide(a: float, b: float) -> float:
    """Floating-point division with IEEE 754 results for a zero divisor:
    ±inf for a non-zero dividend, NaN for 0/0 or NaN/0."""
    if b == 0:
        if a == 0 or math.isnan(a):
            return math.nan
        return math.copysign(math.inf, a) * math.copysign(1.0, b)
    return a / b


def exact_sum(values: Iterable[float]) -> float:
    """The sum of floats, exact where finite (``math.fsum``), IEEE where an
    infinity or NaN is involved."""
    values = list(values)
    try:
        return math.fsum(values)
    except (OverflowError, ValueError):
        return sum(values)


def make_value(result_type: Type, data: Iterable) -> Optional[ConstValue]:
    """A scalar, vector or matrix value of ``result_type`` from Python
    numbers, normalized to its kind; ``None`` if the component count does not
    match or ``result_type`` has no components (an erroneous expression)."""
    kind = result_type.base
    data = tuple(data)
    if kind is None or len(data) != result_type.components:
        return None
    return ConstValue(result_type, tuple(normalize(kind, x) for x in data))


def broadcast(*operands: Sequence) -> Optional[list[tuple]]:
    """Pair up components for a component-wise operation, replicating
    single-component (scalar) operands (GLSL 1.20 §5.9: "the scalar
    operation is applied independently to each component")."""
    size = max(len(o) for o in operands)
    columns = []
    for o in operands:
        if len(o) == size:
            columns.append(o)
        elif len(o) == 1:
            columns.append(tuple(o) * size)
        else:
            return None
    return list(zip(*columns))


def from_literal(value: "bool | int | float", type: Type) -> ConstValue:
    """The constant of a literal (``true``, ``3``, ``0xFFFFFFFF``, ``1.5``)
    of scalar type ``type``; ints wrap to 32 bits and floats round to
    float32."""
    if not type.is_scalar:
        raise ConstantError(f"a literal has a scalar type, not {type}")
    kind = type.base
    cls = value.__class__
    # Fast paths: what ``convert`` does for a literal of its own kind.
    if kind is _FLOAT and cls is float:
        return ConstValue(type, (round_float32(value),))
    if kind is _INT and cls is int:
        return ConstValue(type, (wrap_int(value),))
    return ConstValue(type, (convert(value, kind),))


def _guarded(fold: Callable) -> Callable:
    """Turn an arithmetic exception escaping a fold into 'not foldable'."""
    def guarded(*args):
        try:
            return fold(*args)
        except (ArithmeticError, ValueError):
            return None
    guarded.__name__ = fold.__name__
    guarded.__doc__ = fold.__doc__
    return guarded


# ---------------------------------------------------------------------------
# Unary operators (GLSL 1.20 §5.9; ``~`` from 1.30)


@_guarded
def fold_unary(op: str, value: ConstValue, result_type: Type) -> Optional[ConstValue]:
    """Fold ``+x``, ``-x`` (component-wise, ints wrap), ``!b`` (bool scalar)
    and ``~i`` (integer scalars and vectors, GLSL 1.30 §5.9)."""
    kind = value.type.base
    if kind is None:
        return None
    if op == "+" and kind.is_numeric:
        return make_value(result_type, value.data)
    if op == "-" and kind.is_numeric:
        return make_value(result_type, (-x for x in value.data))
    if op == "!" and value.type == BOOL:
        return make_value(result_type, (not value.data[0],))
    if op == "~" and kind.is_integer:
        return make_value(result_type, (~x for x in value.data))
    return None


# ---------------------------------------------------------------------------
# Binary operators (GLSL 1.20 §5.9, §5.11; bitwise and shifts from 1.30)


def _integer_divide(a: int, b: int) -> int:
    """Integer division truncated toward zero (GLSL 1.20 §5.9: "integer
    division ... truncated" ; GLSL 1.30: "rounded toward zero")."""
    if b == 0:
        raise ConstantError("integer division by zero in a constant expression; "
                            "change the divisor to a non-zero value")
    q = abs(a) // abs(b)
    return q if (a < 0) == (b < 0) else -q


def _integer_modulus(a: int, b: int) -> int:
    """``a % b`` with the sign of ``a``, consistent with truncated division
    (GLSL 1.30 §5.9 leaves negative operands undefined)."""
    if b == 0:
        raise ConstantError("integer modulus by zero in a constant expression; "
                            "change the divisor to a non-zero value")
    return a - b * _integer_divide(a, b)


def _arithmetic(op: str, kind: ScalarKind) -> Optional[Callable]:
    """The scalar operation of ``op`` on operands of ``kind``."""
    if kind.is_float_based:
        return {"+": lambda a, b: a + b, "-": lambda a, b: a - b,
                "*": lambda a, b: a * b, "/": ieee_divide}.get(op)
    if kind.is_integer:
        return {"+": lambda a, b: a + b, "-": lambda a, b: a - b,
                "*": lambda a, b: a * b, "/": _integer_divide, "%": _integer_modulus,
                "&": lambda a, b: a & b, "|": lambda a, b: a | b,
                "^": lambda a, b: a ^ b}.get(op)
    return None


def _columns(value: ConstValue, kind: ScalarKind) -> list[tuple]:
    """The columns of a matrix value (or the one column of a vector)."""
    data = components_as(value, kind)
    rows = value.type.row_count
    return [data[c * rows:(c + 1) * rows] for c in range(value.type.col_count)]


def _linear_product(left: ConstValue, right: ConstValue, result_type: Type) -> Optional[ConstValue]:
    """``matrix * vector``, ``vector * matrix`` and ``matrix * matrix``
    (GLSL 1.20 §5.11: "do a linear algebraic multiply").

    A vector on the right is a column vector, on the left a row vector.  Each
    result component is one dot product, summed exactly and rounded once."""
    kind = result_type.base
    if kind is None:
        return None
    lt, rt = left.type, right.type
    if lt.is_vector:  # row vector * matrix: one dot product per matrix column
        if lt.size != rt.rows:
            return None
        row = components_as(left, kind)
        return make_value(result_type, (exact_sum(a * b for a, b in zip(row, col))
                                        for col in _columns(right, kind)))
    if lt.cols != rt.row_count:
        return None
    left_columns = _columns(left, kind)
    data = []
    for right_column in _columns(right, kind):
        for r in range(lt.rows):
            data.append(exact_sum(left_columns[k][r] * right_column[k] for k in range(lt.cols)))
    return make_value(result_type, data)


def _component_wise(op: str, left: ConstValue, right: ConstValue,
                    result_type: Type) -> Optional[ConstValue]:
    """Arithmetic and bitwise operators applied per component, after
    converting both operands to the result's kind (GLSL 1.20 §4.1.10) and
    replicating a scalar operand."""
    kind = result_type.base
    if kind is None:
        return None
    operation = _arithmetic(op, kind)
    if operation is None:
        return None
    pairs = broadcast(components_as(left, kind), components_as(right, kind))
    if pairs is None:
        return None
    return make_value(result_type, (operation(a, b) for a, b in pairs))


def _shift(op: str, left: ConstValue, right: ConstValue, result_type: Type) -> Optional[ConstValue]:
    """``<<`` and ``>>`` (GLSL 1.30 §5.9): the result has the left operand's
    type; ``>>`` on a signed int is arithmetic (sign-extending).  A shift
    count that is negative or not less than 32 is undefined by the spec and
    reported as an error."""
    if not (left.type.is_integer_based and right.type.is_integer_based):
        return None
    pairs = broadcast(left.data, right.data)
    if pairs is None:
        return None
    results = []
    for a, count in pairs:
        if not 0 <= count < 32:
            raise ConstantError(f"shift count {count} in a constant expression is outside 0..31, "
                                "which makes the result undefined; use a count from 0 to 31")
        results.append(a << count if op == "<<" else a >> count)
    return make_value(result_type, results)


def values_equal(left: ConstValue, right: ConstValue) -> bool:
    """Whole-value equality (GLSL 1.20 §5.9: "==" and "!=" operate on all
    types ... the result is a scalar Boolean"); arrays and structs compare
    element by element, numbers after implicit conversion, floats as IEEE
    (NaN equals nothing)."""
    if left.type.is_array or left.type.is_struct:
        return (len(left.data) == len(right.data)
                and all(values_equal(a, b) for a, b in zip(left.data, right.data)))
    if left.type.base is None or right.type.base is None:
        return False
    kind = common_kind(left.type.base, right.type.base)
    a, b = components_as(left, kind), components_as(right, kind)
    return len(a) == len(b) and all(x == y for x, y in zip(a, b))


_RELATIONAL = {"<": lambda a, b: a < b, ">": lambda a, b: a > b,
               "<=": lambda a, b: a <= b, ">=": lambda a, b: a >= b}
_LOGICAL = {"&&": lambda a, b: a and b, "||": lambda a, b: a or b, "^^": lambda a, b: a != b}


@_guarded
def fold_binary(op: str, left: ConstValue, right: ConstValue, result_type: Type) -> Optional[ConstValue]:
    """Fold a binary operator (GLSL 1.20 §5.9, §5.11; ``% << >> & ^ |`` from
    GLSL 1.30 §5.9).

    Arithmetic is component-wise with a scalar operand replicated, except
    that ``*`` with a matrix and a vector or two matrices is the linear
    algebraic product.  ``== !=`` compare whole values, ``< > <= >=`` compare
    scalars, ``&& ^^ ||`` take bool scalars; these give a bool scalar."""
    lt, rt = left.type, right.type
    if op in ("==", "!="):
        equal = values_equal(left, right)
        return make_value(result_type, (equal if op == "==" else not equal,))
    if lt.base is None or rt.base is None:
        return None
    if op in _RELATIONAL:
        if not (lt.is_scalar and rt.is_scalar and lt.is_numeric and rt.is_numeric):
            return None
        kind = common_kind(lt.base, rt.base)
        return make_value(result_type, (_RELATIONAL[op](convert(left.data[0], kind),
                                                        convert(right.data[0], kind)),))
    if op in _LOGICAL:
        if lt != BOOL or rt != BOOL:
            return None
        return make_value(result_type, (_LOGICAL[op](left.data[0], right.data[0]),))
    if op in ("<<", ">>"):
        return _shift(op, left, right, result_type)
    if op == "*" and (lt.is_matrix or rt.is_matrix) and not (lt.is_scalar or rt.is_scalar):
        return _linear_product(left, right, result_type)
    return _component_wise(op, left, right, result_type)


def truthy(value: ConstValue) -> bool:
    """Whether a constant condition is true (a bool scalar; a numeric scalar
    counts as ``!= 0``)."""
    if not value.type.is_scalar:
        raise ConstantError(f"a condition must be a scalar bool, not a {value.type}")
    return value.data[0] != 0


def fold_conditional(condition: ConstValue, if_true: ConstValue, if_false: ConstValue) -> ConstValue:
    """``condition ? if_true : if_false`` (GLSL 1.20 §5.8): the chosen
    operand, converted to the other's type where implicit conversion made
    the two types differ (``true ? 1 : 2.0`` is ``1.0``)."""
    chosen, other = (if_true, if_false) if truthy(condition) else (if_false, if_true)
    ct, ot = chosen.type, other.type
    if (ct != ot and ct.base is not None and ot.base is not None
            and ct.components == ot.components and ct.is_matrix == ot.is_matrix
            and common_kind(ct.base, ot.base) is ot.base):
        return ConstValue(ot, components_as(chosen, ot.base))
    return chosen


# ---------------------------------------------------------------------------
# Constructors (GLSL 1.20 §5.4)


def _flatten(args: Sequence[ConstValue]) -> Optional[list]:
    """All components of the arguments, consumed left to right, each
    argument's components in order (matrices column-major) (§5.4.2)."""
    flat: list = []
    for a in args:
        if a.type.base is None:
            return None
        flat.extend(a.data)
    return flat


def _construct_scalar(result_type: Type, args: Sequence[ConstValue]) -> Optional[ConstValue]:
    """§5.4.1: "Scalar constructors with non-scalar parameters can be used to
    take the first element from a non-scalar"."""
    flat = _flatten(args)
    if not flat:
        return None
    return ConstValue(result_type, (convert(flat[0], result_type.base),))


def _construct_vector(result_type: Type, args: Sequence[ConstValue]) -> Optional[ConstValue]:
    """§5.4.2: a single scalar fills every component; otherwise components
    are taken in order from the arguments."""
    flat = _flatten(args)
    size = result_type.components
    if flat is None or not flat:
        return None
    if len(args) == 1 and args[0].type.is_scalar:
        flat = flat * size
    if len(flat) < size:
        return None
    kind = result_type.base
    return ConstValue(result_type, tuple(convert(x, kind) for x in flat[:size]))


def _construct_matrix(result_type: Type, args: Sequence[ConstValue]) -> Optional[ConstValue]:
    """§5.4.2: a single scalar sets the diagonal (zero elsewhere); a single
    matrix sets each (column, row) it has and the identity elsewhere;
    otherwise components are consumed in column-major order."""
    kind = result_type.base
    cols, rows = result_type.cols, result_type.rows
    one, zero = convert(1, kind), convert(0, kind)
    if len(args) == 1 and args[0].type.is_scalar:
        diagonal = convert(args[0].data[0], kind)
        return ConstValue(result_type, tuple(diagonal if c == r else zero
                                             for c in range(cols) for r in range(rows)))
    if len(args) == 1 and args[0].type.is_matrix:
        source = args[0]
        src_rows, src_cols = source.type.rows, source.type.cols
        data = []
        for c in range(cols):
            for r in range(rows):
                if c < src_cols and r < src_rows:
                    data.append(convert(source.data[c * src_rows + r], kind))
                else:
                    data.append(one if c == r else zero)
        return ConstValue(result_type, tuple(data))
    flat = _flatten(args)
    if flat is None or len(flat) < cols * rows:
        return None
    return ConstValue(result_type, tuple(convert(x, kind) for x in flat[:cols * rows]))


def convert_value(value: ConstValue, target: Type) -> Optional[ConstValue]:
    """``value`` as a value of ``target``: itself where the types are equal,
    a per-component conversion where only the scalar kind differs (the
    implicit conversions of GLSL 1.20 §4.1.10), else ``None``."""
    vt = value.type
    if vt == target:
        return value
    if (vt.base is not None and target.base is not None and vt.components == target.components
            and vt.is_matrix == target.is_matrix and vt.row_count == target.row_count):
        return ConstValue(target, components_as(value, target.base))
    return None


def _construct_struct(result_type: StructType, args: Sequence[ConstValue]) -> Optional[ConstValue]:
    """§5.4.3: one argument per field, in declaration order."""
    if len(args) != len(result_type.fields):
        return None
    fields = [convert_value(a, f.type) for a, f in zip(args, result_type.fields)]
    if any(f is None for f in fields):
        return None
    return ConstValue(result_type, tuple(fields))


def _construct_array(result_type: ArrayType, args: Sequence[ConstValue]) -> Optional[ConstValue]:
    """§5.4.4: "There must be exactly the same number of arguments as the
    size of the array being constructed. If no size is present in the
    constructor, then the array is explicitly sized to the number of
    arguments provided.\""""
    if result_type.size is None:
        result_type = ArrayType(result_type.element, len(args))
    if len(args) != result_type.size:
        return None
    elements = [convert_value(a, result_type.element) for a in args]
    if any(e is None for e in elements):
        return None
    return ConstValue(result_type, tuple(elements))


@_guarded
def fold_constructor(result_type: Type, args: list[ConstValue]) -> Optional[ConstValue]:
    """Fold a constructor call ``T(args)`` (GLSL 1.20 §5.4.1-5.4.4); an
    unsized array type takes its size from the argument count."""
    if not args:
        return None
    if result_type.is_scalar:
        return _construct_scalar(result_type, args)
    if result_type.is_vector:
        return _construct_vector(result_type, args)
    if result_type.is_matrix:
        return _construct_matrix(result_type, args)
    if isinstance(result_type, StructType):
        return _construct_struct(result_type, args)
    if isinstance(result_type, ArrayType):
        return _construct_array(result_type, args)
    return None


# ---------------------------------------------------------------------------
# Swizzles, indexing and field selection (GLSL 1.20 §5.5-5.7)


def fold_swizzle(value: ConstValue, indices: tuple[int, ...], result_type: Type) -> ConstValue:
    """``v.xzy`` as component indices (GLSL 1.20 §5.5); a scalar result
    for a one-component swizzle."""
    size = value.type.components if value.type.is_vector or value.type.is_scalar else 0
    for i in indices:
        if not 0 <= i < size:
            raise ConstantError(f"swizzle component {i} is outside a {value.type}; "
                                f"use components 0 to {size - 1}")
    return ConstValue(result_type, tuple(value.data[i] for i in indices))


def fold_index(value: ConstValue, index: int) -> ConstValue:
    """``a[i]``: an array element, a vector component or a matrix column
    (GLSL 1.20 §5.6, §5.7: "it is an error ... to index ... with a constant
    expression greater than or equal to" the size, or negative)."""
    t = value.type
    if t.is_array:
        count = len(value.data)
    elif t.is_vector or t.is_matrix:
        count = t.col_count if t.is_matrix else t.size
    else:
        raise ConstantError(f"a {t} cannot be indexed; only arrays, vectors and matrices can")
    if not 0 <= index < count:
        raise ConstantError(f"index {index} is out of range for a {t}; use an index from 0 to {count - 1}")
    if t.is_array:
        return value.data[index]
    if t.is_matrix:
        rows = t.rows
        return ConstValue(t.column_type, value.data[index * rows:(index + 1) * rows])
    return ConstValue(SCALARS[t.base], (value.data[index],))


_SWIZZLE_SETS = ("xyzw", "rgba", "stpq")


def fold_field(value: ConstValue, name: str) -> ConstValue:
    """``s.name`` for a struct (GLSL 1.20 §5.7); on a vector ``name`` is read
    as a swizzle (``v.yx``)."""
    t = value.type
    if isinstance(t, StructType):
        for f, field_value in zip(t.fields, value.data):
            if f.name == name:
                return field_value
        raise ConstantError(f"struct {t.name} has no field '{name}'")
    if t.is_vector or t.is_scalar:
        for letters in _SWIZZLE_SETS:
            if all(ch in letters for ch in name) and 1 <= len(name) <= 4:
                indices = tuple(letters.index(ch) for ch in name)
                return fold_swizzle(value, indices, vector_of(t.base, len(indices)))
    raise ConstantError(f"a {t} has no field '{name}'")


# ---------------------------------------------------------------------------
# GLSL spelling


def _float_text(x: float, kind: ScalarKind) -> str:
    """The shortest literal that reads back as ``x`` (a float32 for
    ``float``); infinities and NaN, which have no literal, as divisions."""
    if math.isnan(x):
        return "(0.0 / 0.0)"
    if math.isinf(x):
        return "(1.0 / 0.0)" if x > 0 else "(-1.0 / 0.0)"
    text = repr(x)
    if kind is _FLOAT:
        for precision in range(1, 10):
            text = f"{x:.{precision}g}"
            if round_float32(float(text)) == x:
                break
    mantissa, _, exponent = text.partition("e")
    if "." not in mantissa:
        mantissa += ".0"
    text = mantissa + (f"e{int(exponent)}" if exponent else "")
    return text + ("lf" if kind is _DOUBLE else "")


def _scalar_text(x, kind: ScalarKind) -> str:
    if kind is _BOOL:
        return "true" if x else "false"
    if kind is _INT:
        return str(x)
    if kind is _UINT:
        return f"{x}u"
    return _float_text(x, kind)


def _type_name(t: Type) -> str:
    return t.name if isinstance(t, StructType) else str(t)


def to_glsl(value: ConstValue) -> str:
    """The GLSL spelling of a constant: ``1.5``, ``-3``, ``7u``, ``true``,
    ``vec3(1.0, 2.0, 3.0)``, ``mat2(1.0, 0.0, 0.0, 1.0)`` (column-major),
    ``float[2](1.0, 2.0)``, ``S(1, vec2(0.0, 1.0))``."""
    t = value.type
    if t.is_scalar:
        return _scalar_text(value.data[0], t.base)
    if t.is_vector or t.is_matrix:
        return f"{t}({', '.join(_scalar_text(x, t.base) for x in value.data)})"
    if t.is_array or t.is_struct:
        return f"{_type_name(t)}({', '.join(to_glsl(v) for v in value.data)})"
    return f"<{t}>"
