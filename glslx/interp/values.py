"""Value layout of N invocations.

* a scalar is an array of shape ``(N,)``, a vector ``(N, k)``, a matrix
  ``(N, cols, rows)``: ``m[c]`` is column ``c`` (GLSL 1.10 §5.6: "matrix
  components ... are accessed as columns");
* an array of scalars, vectors or matrices has the element axis after the
  invocation axis: ``(N, size, ...)``; indexing takes per invocation
  (``arr[lanes, index]``) and writes put per active invocation;
* a struct is a ``dict`` field name -> value; an array of structs (or of
  arrays) is a Python ``list`` of element values.

Booleans are ``np.bool_``, ints ``np.int32`` (two's-complement wrap), floats
``float32`` unless the program is compiled with ``dtype=np.float64``.
Values are never modified in place: an assignment builds a new array, so a
uniform may be a broadcast view shared by all invocations.
"""

from __future__ import annotations

import numpy as np

from ..types import ArrayType, MatrixType, ScalarKind, StructType, Type

#: The size given to an unsized built-in array (gl_TexCoord[]: gl_MaxTextureCoords).
UNSIZED_BUILTIN_ARRAY = 8


def numpy_dtype(kind: ScalarKind, float_dtype=np.float32):
    if kind is ScalarKind.BOOL:
        return np.bool_
    if kind is ScalarKind.INT:
        return np.int32
    if kind is ScalarKind.UINT:
        return np.uint32
    return float_dtype


def element_shape(t: Type) -> tuple[int, ...]:
    """The per-invocation shape of a scalar, vector or matrix type."""
    if isinstance(t, MatrixType):
        return (t.col_count, t.row_count)
    if t.is_vector:
        return (t.components,)
    return ()


def is_packed_array(t: Type) -> bool:
    """Arrays of scalars, vectors or matrices are one ndarray with an element axis."""
    return isinstance(t, ArrayType) and not (t.element.is_struct or t.element.is_array)


def zeros(t: Type, n: int, float_dtype=np.float32):
    """A zero value of type ``t`` for ``n`` invocations (GLSL leaves
    uninitialised variables undefined; zero is one such value)."""
    if isinstance(t, StructType):
        return {f.name: zeros(f.type, n, float_dtype) for f in t.fields}
    if isinstance(t, ArrayType):
        size = t.size or UNSIZED_BUILTIN_ARRAY
        if is_packed_array(t):
            dtype = numpy_dtype(t.element.base, float_dtype) if t.element.base else float_dtype
            return np.zeros((n, size) + element_shape(t.element), dtype)
        return [zeros(t.element, n, float_dtype) for _ in range(size)]
    if t.is_sampler:
        return np.zeros((n,), np.int32)
    dtype = numpy_dtype(t.base, float_dtype) if t.base is not None else float_dtype
    return np.zeros((n,) + element_shape(t), dtype)


def shared_zeros(t: Type, n: int, float_dtype=np.float32):
    """:func:`zeros` for ``n`` invocations as one row broadcast to all of them
    (read only; values are never modified in place, so nothing is allocated
    per invocation until the value is replaced)."""
    return broadcast_value(zeros(t, 1, float_dtype), n)


def from_components(t: Type, data, n: int, float_dtype=np.float32):
    """A value of type ``t`` broadcast to ``n`` invocations from flat
    components (matrices column-major, GLSL 1.10 §5.4.2)."""
    dtype = numpy_dtype(t.base, float_dtype)
    one = np.asarray(data, dtype=dtype).reshape(element_shape(t))
    return np.broadcast_to(one, (n,) + one.shape)


def from_constant(cv, n: int, float_dtype=np.float32):
    """The value of a folded :class:`~glslx.semantic.constant.ConstValue`."""
    t = cv.type
    if isinstance(t, StructType):
        return {f.name: from_constant(v, n, float_dtype) for f, v in zip(t.fields, cv.data)}
    if isinstance(t, ArrayType):
        elements = [from_constant(v, n, float_dtype) for v in cv.data]
        if is_packed_array(t):
            return np.stack(elements, axis=1) if elements else zeros(t, n, float_dtype)
        return elements
    return from_components(t, cv.data, n, float_dtype)


def mask_for(mask: np.ndarray, value: np.ndarray) -> np.ndarray:
    """``mask`` (shape (N,)) reshaped to broadcast against ``value``."""
    return mask.reshape(mask.shape + (1,) * (np.ndim(value) - 1))


def select(mask, new, old):
    """Per invocation: ``new`` where ``mask``, else ``old`` (any value layout).

    Where every invocation is active (no divergence, the common case) the
    result is ``new`` itself when it already has the layout ``np.where``
    would give; values are never modified in place, so sharing it is safe."""
    if mask is None:
        return new
    return _select(mask, bool(mask.all()), new, old)


def _select(mask, everywhere, new, old):
    if isinstance(old, dict):
        return {k: _select(mask, everywhere, new[k], old[k]) for k in old}
    if isinstance(old, list):
        return [_select(mask, everywhere, a, b) for a, b in zip(new, old)]
    if everywhere and isinstance(new, np.ndarray) and new.shape == old.shape and new.dtype == old.dtype:
        return new
    return np.where(mask_for(mask, old), new, old)


def broadcast_value(value, n: int):
    """``value`` with its invocation axis expanded to ``n`` (for a value
    computed once, like a uniform or a constant)."""
    if isinstance(value, dict):
        return {k: broadcast_value(v, n) for k, v in value.items()}
    if isinstance(value, list):
        return [broadcast_value(v, n) for v in value]
    if value.shape[0] == n:
        return value
    return np.broadcast_to(value, (n,) + value.shape[1:])


def take_rows(value, rows: np.ndarray):
    """The invocations ``rows`` of a value (any layout)."""
    if isinstance(value, dict):
        return {k: take_rows(v, rows) for k, v in value.items()}
    if isinstance(value, list):
        return [take_rows(v, rows) for v in value]
    return value[rows]


def clamp_index(index: np.ndarray, size: int) -> np.ndarray:
    """GLSL 1.10 §4.1.9: "Reading from or writing to an array with a
    non-constant index of less than 0 or greater than or equal to the
    array's size ... results in undefined behavior"; we clamp."""
    return np.clip(index.astype(np.int64), 0, max(size - 1, 0))


def index_read(value, index: np.ndarray, size: int):
    """``value[index]`` per invocation for a packed array, a list of
    elements, a vector (N, k) or a matrix (N, c, r)."""
    index = clamp_index(np.asarray(index), size)
    if isinstance(value, list):
        result = value[0]
        for j in range(1, size):
            result = select(index == j, value[j], result)
        return result
    n = value.shape[0]
    lanes = np.arange(n)
    return value[lanes, np.broadcast_to(index, (n,))]


def index_write(value, index: np.ndarray, size: int, element, mask):
    """``value`` with ``value[index] = element`` in the invocations of ``mask``."""
    index = clamp_index(np.asarray(index), size)
    if isinstance(value, list):
        out = []
        for j, old in enumerate(value):
            hit = index == j if mask is None else (mask & (index == j))
            out.append(select(np.broadcast_to(hit, (len_of(old),)), element, old))
        return out
    n = value.shape[0]
    index = np.broadcast_to(index, (n,))
    active = np.ones(n, bool) if mask is None else mask
    lanes = np.nonzero(active)[0]
    out = np.array(value, copy=True)
    element = np.broadcast_to(element, (n,) + out.shape[2:])
    out[lanes, index[lanes]] = element[lanes]
    return out


def len_of(value) -> int:
    """The number of invocations a value holds."""
    while isinstance(value, (dict, list)):
        value = next(iter(value.values())) if isinstance(value, dict) else value[0]
    return value.shape[0]


def convert(value: np.ndarray, kind: ScalarKind, float_dtype=np.float32) -> np.ndarray:
    """GLSL 1.10 §5.4.1 conversions: "When constructors are used to convert
    a float to an int, the fractional part of the floating-point value is
    dropped"; to bool, "0 or 0.0 is converted to false, and non-zero values
    are converted to true"; from bool, true is 1 and false is 0."""
    target = numpy_dtype(kind, float_dtype)
    if value.dtype == target:
        return value
    if kind is ScalarKind.BOOL:
        return value != 0
    if kind.is_integer and value.dtype.kind == "f":
        with np.errstate(invalid="ignore"):
            clean = np.where(np.isfinite(value), np.trunc(value), 0)
            return np.clip(clean, -2**31, 2**31 - 1).astype(target)
    return value.astype(target)


def flatten_components(value) -> np.ndarray:
    """A scalar/vector/matrix value as (N, components), matrices column-major."""
    return value.reshape(value.shape[0], -1)
