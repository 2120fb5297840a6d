"""The GLSL type model.

Types are frozen, hashable dataclasses that compare by value, so building
``vector_of(FLOAT, 3)`` twice gives equal objects (the common ones are module
constants).  Structs compare by declaration (``id``), not by shape.

Spec references:

* GLSL 1.10 §4.1 "Basic Types": void, bool, int, float, vec2-4, bvec2-4,
  ivec2-4, mat2-4, sampler1D/2D/3D/Cube, sampler1DShadow/2DShadow; §4.1.8
  structures; §4.1.9 arrays.  sampler2DRect / sampler2DRectShadow are
  reserved keywords there (GL_ARB_texture_rectangle makes them types).
* GLSL 1.20 §4.1: adds the non-square matrices ``matCxR``; §4.1.10
  "Implicit Conversions": "int -> float, ivec2 -> vec2, ivec3 -> vec3,
  ivec4 -> vec4" and nothing else.
* GLSL 1.30 §4.1: uint/uvec, samplerCubeShadow, 1D/2D array samplers,
  isampler*/usampler*; §4.1.10 adds uint -> float.
* GLSL 1.40: sampler2DRect(Shadow), samplerBuffer in core.  1.50:
  sampler2DMS(Array).  4.00: double, dvec, dmat, samplerCubeArray; §4.1.10
  adds int -> uint, int/uint/float -> double and matrix -> dmatrix.
* GLSL ES 1.00 §4.1: only void, bool, int, float, the bool/int/float
  vectors, mat2-4, sampler2D and samplerCube; §4.1.10: "There are no
  implicit conversions between types."  (samplerExternalOES with
  GL_OES_EGL_image_external, sampler3D with GL_OES_texture_3D, and
  sampler2DShadow with GL_EXT_shadow_samplers.)

``ERROR_TYPE`` is the type of an erroneous expression: equality stays strict
(so types hash consistently) but :func:`types_compatible`,
:func:`can_implicitly_convert` and :meth:`Type.compatible_with` accept it
against everything, so one error does not cascade.
"""

from __future__ import annotations

from enum import Enum
from functools import lru_cache

from .records import field, record

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

    from .version import Version


class ScalarKind(Enum):
    BOOL = "bool"
    INT = "int"
    UINT = "uint"
    FLOAT = "float"
    DOUBLE = "double"

    @property
    def is_numeric(self) -> bool:
        return self is not ScalarKind.BOOL

    @property
    def is_float_based(self) -> bool:
        return self in (ScalarKind.FLOAT, ScalarKind.DOUBLE)

    @property
    def is_integer(self) -> bool:
        return self in (ScalarKind.INT, ScalarKind.UINT)

    @property
    def vector_prefix(self) -> str:
        return _VEC_PREFIX[self]


_VEC_PREFIX = {
    ScalarKind.BOOL: "b",
    ScalarKind.INT: "i",
    ScalarKind.UINT: "u",
    ScalarKind.FLOAT: "",
    ScalarKind.DOUBLE: "d",
}


class Type:
    """Base of every GLSL type; the defaults describe a type that is none of
    the special cases (void, struct)."""

    __slots__ = ()

    # -- classification ------------------------------------------------
    # Constant per class: plain class attributes (each subclass sets its
    # own), read on every expression the checker types, where a property
    # would be a call.
    is_void = False
    is_error = False
    is_scalar = False
    is_vector = False
    is_matrix = False
    is_array = False
    is_struct = False
    is_sampler = False

    @property
    def is_opaque(self) -> bool:
        """Opaque types (samplers) may only be uniforms or function
        parameters (GLSL 1.10 §4.1.7)."""
        return self.is_sampler

    @property
    def base(self) -> Optional[ScalarKind]:
        """The scalar kind of a scalar, vector or matrix; ``None`` otherwise."""
        return None

    @property
    def is_numeric(self) -> bool:
        return self.base is not None and self.base.is_numeric

    @property
    def is_float_based(self) -> bool:
        return self.base is not None and self.base.is_float_based

    @property
    def is_bool_based(self) -> bool:
        return self.base is ScalarKind.BOOL

    @property
    def is_integer_based(self) -> bool:
        return self.base is not None and self.base.is_integer

    @property
    def components(self) -> int:
        """Number of scalar components (1 for a scalar, N for a vector,
        cols*rows for a matrix); 0 for other types."""
        return 0

    @property
    def row_count(self) -> int:
        return 0

    @property
    def col_count(self) -> int:
        return 0

    @property
    def column_type(self) -> Optional["Type"]:
        """The type of ``m[i]`` for a matrix; ``None`` otherwise."""
        return None

    @property
    def component_type(self) -> Optional["Type"]:
        """Scalar type of one component (``vec3`` -> ``float``)."""
        return SCALARS[self.base] if self.base is not None else None

    @property
    def contains_sampler(self) -> bool:
        return self.is_sampler

    @property
    def contains_array(self) -> bool:
        return self.is_array

    def compatible_with(self, other: "Type") -> bool:
        return types_compatible(self, other)


# ---------------------------------------------------------------------------
# Concrete types


@record(frozen=True, slots=True)
class VoidType(Type):
    """``void``: the type of a function that returns nothing."""

    is_void = True

    def __str__(self) -> str:
        return "void"


@record(frozen=True, slots=True)
class ErrorType(Type):
    """The type of an expression that already produced a diagnostic."""

    is_error = True

    def __str__(self) -> str:
        return "<error>"


@record(frozen=True, slots=True)
class ScalarType(Type):
    """``bool``, ``int``, ``uint``, ``float`` or ``double``."""

    kind: ScalarKind

    is_scalar = True

    @property
    def base(self) -> ScalarKind:
        return self.kind

    @property
    def components(self) -> int:
        return 1

    @property
    def row_count(self) -> int:
        return 1

    @property
    def col_count(self) -> int:
        return 1

    def __str__(self) -> str:
        return self.kind.value


@record(frozen=True, slots=True)
class VectorType(Type):
    """A vector of 2-4 components of one scalar kind: ``vec3``, ``ivec2``, ``bvec4``."""

    kind: ScalarKind
    size: int

    def __post_init__(self) -> None:
        if not 2 <= self.size <= 4:
            raise ValueError(f"vector size must be 2..4, not {self.size}")

    is_vector = True

    @property
    def base(self) -> ScalarKind:
        return self.kind

    @property
    def components(self) -> int:
        return self.size

    @property
    def row_count(self) -> int:
        return self.size

    @property
    def col_count(self) -> int:
        return 1

    def __str__(self) -> str:
        return f"{self.kind.vector_prefix}vec{self.size}"


@record(frozen=True, slots=True)
class MatrixType(Type):
    """``cols`` columns of ``rows``-component vectors (GLSL ``matCxR``)."""

    cols: int
    rows: int
    kind: ScalarKind = ScalarKind.FLOAT

    def __post_init__(self) -> None:
        if not (2 <= self.cols <= 4 and 2 <= self.rows <= 4):
            raise ValueError(f"matrix dimensions must be 2..4, not {self.cols}x{self.rows}")
        if not self.kind.is_float_based:
            raise ValueError("matrices are float or double")

    is_matrix = True

    @property
    def is_square(self) -> bool:
        return self.cols == self.rows

    @property
    def base(self) -> ScalarKind:
        return self.kind

    @property
    def components(self) -> int:
        return self.cols * self.rows

    @property
    def row_count(self) -> int:
        return self.rows

    @property
    def col_count(self) -> int:
        return self.cols

    @property
    def column_type(self) -> "VectorType":
        return VectorType(self.kind, self.rows)

    @property
    def transposed(self) -> "MatrixType":
        return MatrixType(self.rows, self.cols, self.kind)

    def __str__(self) -> str:
        prefix = "d" if self.kind is ScalarKind.DOUBLE else ""
        if self.cols == self.rows:
            return f"{prefix}mat{self.cols}"
        return f"{prefix}mat{self.cols}x{self.rows}"

    @property
    def long_name(self) -> str:
        """Always ``matCxR`` (``mat2x2`` for ``mat2``)."""
        prefix = "d" if self.kind is ScalarKind.DOUBLE else ""
        return f"{prefix}mat{self.cols}x{self.rows}"


@record(frozen=True, slots=True)
class SamplerType(Type):
    """A sampler: ``dim`` is one of 1D 2D 3D Cube 2DRect Buffer 2DMS
    External; ``kind`` the result scalar (FLOAT for ``sampler*``, INT for
    ``isampler*``, UINT for ``usampler*``)."""

    dim: str
    kind: ScalarKind = ScalarKind.FLOAT
    shadow: bool = False
    arrayed: bool = False

    is_sampler = True

    @property
    def name(self) -> str:
        if self.dim == "External":
            return "samplerExternalOES"
        prefix = self.kind.vector_prefix
        return f"{prefix}sampler{self.dim}{'Array' if self.arrayed else ''}{'Shadow' if self.shadow else ''}"

    @property
    def result_type(self) -> Type:
        """What a lookup returns: ``float`` for shadow samplers in 1.30+
        functions, ``gvec4`` otherwise."""
        return FLOAT if self.shadow else VectorType(self.kind, 4)

    def __str__(self) -> str:
        return self.name


@record(frozen=True, slots=True)
class StructField:
    """One member of a struct type."""

    name: str
    type: Type

    def __str__(self) -> str:
        return declarator(self.type, self.name)


@record(frozen=True, slots=True)
class StructType(Type):
    """A struct; two declarations with the same name and fields are still
    different types, so identity is ``(name, id)`` and ``fields`` take no
    part in equality.  ``id`` is any hashable: a declaration's offset for
    user structs, ``"builtin"`` for built-in ones."""

    name: str
    fields: tuple[StructField, ...] = field(compare=False)
    id: object = None

    is_struct = True

    def field_type(self, name: str) -> Optional[Type]:
        for f in self.fields:
            if f.name == name:
                return f.type
        return None

    @property
    def contains_sampler(self) -> bool:
        return any(f.type.contains_sampler for f in self.fields)

    @property
    def contains_array(self) -> bool:
        return any(f.type.contains_array for f in self.fields)

    @property
    def is_opaque(self) -> bool:
        return False

    def __str__(self) -> str:
        return f"struct {self.name}"


@record(frozen=True, slots=True)
class ArrayType(Type):
    """``element[size]``; ``size`` is ``None`` for an unsized array."""

    element: Type
    size: Optional[int] = None

    is_array = True

    @property
    def is_sized(self) -> bool:
        return self.size is not None

    @property
    def contains_sampler(self) -> bool:
        return self.element.contains_sampler

    @property
    def contains_array(self) -> bool:
        return True

    def __str__(self) -> str:
        inner = self.element
        dims = [self.size]
        while isinstance(inner, ArrayType):
            dims.append(inner.size)
            inner = inner.element
        head = inner.name if isinstance(inner, StructType) else str(inner)
        return head + "".join(f"[{'' if d is None else d}]" for d in dims)


def declarator(t: Type, name: str) -> str:
    """GLSL declaration text: ``vec4 a``, ``float b[3]``, ``S s``."""
    suffix = ""
    while isinstance(t, ArrayType):
        suffix += f"[{'' if t.size is None else t.size}]"
        t = t.element
    head = t.name if isinstance(t, StructType) else str(t)
    return f"{head} {name}{suffix}"


# ---------------------------------------------------------------------------
# Constants and constructors

VOID = VoidType()
ERROR_TYPE = ErrorType()

BOOL = ScalarType(ScalarKind.BOOL)
INT = ScalarType(ScalarKind.INT)
UINT = ScalarType(ScalarKind.UINT)
FLOAT = ScalarType(ScalarKind.FLOAT)
DOUBLE = ScalarType(ScalarKind.DOUBLE)
SCALARS: dict[ScalarKind, ScalarType] = {t.kind: t for t in (BOOL, INT, UINT, FLOAT, DOUBLE)}


@lru_cache(maxsize=None)
def vector_of(kind: ScalarKind, n: int) -> Type:
    """``vector_of(FLOAT, 3)`` is ``vec3``; ``n == 1`` gives the scalar."""
    if n == 1:
        return SCALARS[kind]
    return VectorType(kind, n)


@lru_cache(maxsize=None)
def matrix_of(cols: int, rows: int, kind: ScalarKind = ScalarKind.FLOAT) -> MatrixType:
    return MatrixType(cols, rows, kind)


def array_of(element: Type, size: Optional[int] = None) -> ArrayType:
    return ArrayType(element, size)


def component_type(t: Type) -> Optional[Type]:
    """The scalar type of one component of ``t`` (``None`` if it has none)."""
    return t.component_type


VEC2, VEC3, VEC4 = (vector_of(ScalarKind.FLOAT, n) for n in (2, 3, 4))
IVEC2, IVEC3, IVEC4 = (vector_of(ScalarKind.INT, n) for n in (2, 3, 4))
UVEC2, UVEC3, UVEC4 = (vector_of(ScalarKind.UINT, n) for n in (2, 3, 4))
BVEC2, BVEC3, BVEC4 = (vector_of(ScalarKind.BOOL, n) for n in (2, 3, 4))
MAT2, MAT3, MAT4 = (matrix_of(n, n) for n in (2, 3, 4))


# ---------------------------------------------------------------------------
# Built-in type keywords and their availability
#
# Row: (keyword, desktop since, ES since, extension-gated ranges)
#   desktop since / ES since: first version where the keyword is a type in
#   the core language, None where never.
#   extensions: ((extension, "desktop"|"es", from, until), ...) where the
#   type exists only with that extension.

_F, _I, _U, _B, _D = (ScalarKind.FLOAT, ScalarKind.INT, ScalarKind.UINT, ScalarKind.BOOL,
                      ScalarKind.DOUBLE)


@record(frozen=True, slots=True)
class TypeRow:
    """A type keyword with the versions and extensions that provide it."""

    name: str
    type: Type
    since: Optional[int]
    es_since: Optional[int]
    extensions: tuple[tuple[str, str, int, Optional[int]], ...] = ()


def _sampler_rows() -> list[TypeRow]:
    S = SamplerType
    rows: list[TypeRow] = []

    def add(t: SamplerType, since, es_since, *ext):
        rows.append(TypeRow(t.name, t, since, es_since, tuple(ext)))

    # GLSL 1.10 §4.1.7 / ES 1.00 §4.1.7
    add(S("1D"), 110, None)
    add(S("2D"), 110, 100)
    add(S("3D"), 110, 300, ("GL_OES_texture_3D", "es", 100, 300))
    add(S("Cube"), 110, 100)
    add(S("1D", shadow=True), 110, None)
    add(S("2D", shadow=True), 110, 300, ("GL_EXT_shadow_samplers", "es", 100, 300))
    # GL_ARB_texture_rectangle before 1.40 core
    rect = ("GL_ARB_texture_rectangle", "desktop", 110, 140)
    add(S("2DRect"), 140, None, rect, ("GL_EXT_gpu_shader4", "desktop", 110, 140))
    add(S("2DRect", shadow=True), 140, None, rect, ("GL_EXT_gpu_shader4", "desktop", 110, 140))
    # GLSL 1.30 §4.1.7
    # GL_EXT_gpu_shader4 (desktop before 1.30): "samplerCubeShadow", the
    # array samplers, "isampler*"/"usampler*" of 1D, 2D, 3D, Cube, 2DRect,
    # 1DArray, 2DArray and the Buffer samplers are new sampler types.
    gpu4 = ("GL_EXT_gpu_shader4", "desktop", 110, 130)
    gpu4_rect = ("GL_EXT_gpu_shader4", "desktop", 110, 140)
    add(S("Cube", shadow=True), 130, 300, gpu4)
    # GL_EXT_texture_array before 1.30: "sampler1DArray, sampler2DArray,
    # sampler1DArrayShadow, and sampler2DArrayShadow" are new sampler types.
    array = ("GL_EXT_texture_array", "desktop", 110, 130)
    add(S("1D", arrayed=True), 130, None, array, gpu4)
    add(S("2D", arrayed=True), 130, 300, array, gpu4)
    add(S("1D", arrayed=True, shadow=True), 130, None, array, gpu4)
    add(S("2D", arrayed=True, shadow=True), 130, 300, array, gpu4)
    for k in (_I, _U):
        add(S("1D", k), 130, None, gpu4)
        add(S("2D", k), 130, 300, gpu4)
        add(S("3D", k), 130, 300, gpu4)
        add(S("Cube", k), 130, 300, gpu4)
        add(S("1D", k, arrayed=True), 130, None, gpu4)
        add(S("2D", k, arrayed=True), 130, 300, gpu4)
        add(S("2DRect", k), 140, None, gpu4_rect)
    for k in (_F, _I, _U):
        add(S("Buffer", k), 140, 320, gpu4_rect)  # GLSL 1.40; ES 3.20
        add(S("2DMS", k), 150, 310)             # GLSL 1.50; ES 3.10
        add(S("2DMS", k, arrayed=True), 150, 320)
        add(S("Cube", k, arrayed=True), 400, 320)
    add(S("Cube", arrayed=True, shadow=True), 400, 320)
    add(S("External"), None, None,
        ("GL_OES_EGL_image_external", "es", 100, 300),
        ("GL_OES_EGL_image_external_essl3", "es", 300, None))
    return rows


def _type_rows() -> list[TypeRow]:
    rows = [TypeRow("void", VOID, 110, 100)]
    # GL_EXT_gpu_shader4 (desktop before 1.30): "unsigned int" and the
    # unsigned vectors "uvec2, uvec3, uvec4" (Mesa also takes `uint`).
    gpu4 = (("GL_EXT_gpu_shader4", "desktop", 110, 130),)
    for kind, since, es_since in ((_B, 110, 100), (_I, 110, 100), (_F, 110, 100),
                                  (_U, 130, 300), (_D, 400, None)):
        ext = gpu4 if kind is _U else ()
        rows.append(TypeRow(kind.value, SCALARS[kind], since, es_since, ext))
        for n in (2, 3, 4):
            v = vector_of(kind, n)
            rows.append(TypeRow(str(v), v, since, es_since, ext))
    rows.append(TypeRow("unsigned int", SCALARS[_U], None, None, gpu4))
    for kind, prefix, since in ((_F, "", 110), (_D, "d", 400)):
        es_since = 100 if kind is _F else None
        for n in (2, 3, 4):
            m = matrix_of(n, n, kind)
            rows.append(TypeRow(f"{prefix}mat{n}", m, since, es_since))
            # matNxN spellings arrived with the non-square types (1.20 §4.1.6)
            rows.append(TypeRow(f"{prefix}mat{n}x{n}", m, max(since, 120),
                                300 if es_since else None))
        for c in (2, 3, 4):
            for r in (2, 3, 4):
                if c != r:
                    m = matrix_of(c, r, kind)
                    rows.append(TypeRow(str(m), m, max(since, 120), 300 if es_since else None))
    return rows + _sampler_rows()


TYPE_ROWS: tuple[TypeRow, ...] = tuple(_type_rows())
_BY_NAME: dict[str, TypeRow] = {row.name: row for row in TYPE_ROWS}


def type_by_name(name: str) -> Optional[Type]:
    """The built-in type a keyword names (``mat2`` and ``mat2x2`` are the
    same type), or ``None``.  Availability is :func:`type_available`'s job."""
    row = _BY_NAME.get(name)
    return row.type if row else None


def type_since(name: str, es: bool) -> Optional[int]:
    """The first desktop (or, with ``es``, ES) version in which the keyword
    ``name`` is a type; None when it never is one there."""
    row = _BY_NAME.get(name)
    return None if row is None else (row.es_since if es else row.since)


def type_available(name: str, version: "Version", extensions=()) -> bool:
    """Whether the keyword ``name`` is a type in ``version`` (core language,
    or through one of the enabled ``extensions``)."""
    row = _BY_NAME.get(name)
    if row is None:
        return False
    since = row.es_since if version.is_es else row.since
    if since is not None and version.number >= since:
        return True
    if not extensions:
        return False
    enabled = set(extensions)
    profile = "es" if version.is_es else "desktop"
    return any(ext in enabled and where == profile and version.number >= start
               and (until is None or version.number < until)
               for ext, where, start, until in row.extensions)


def type_extension(name: str, version: "Version") -> Optional[str]:
    """The extension that makes ``name`` a type in ``version`` where the core
    language lacks it (``sampler2DRect`` in 1.10 -> GL_ARB_texture_rectangle)."""
    row = _BY_NAME.get(name)
    if row is None:
        return None
    profile = "es" if version.is_es else "desktop"
    for ext, where, start, until in row.extensions:
        if where == profile and version.number >= start and (until is None or version.number < until):
            return ext
    return None


# ---------------------------------------------------------------------------
# Conversions


def types_compatible(a: Type, b: Type) -> bool:
    """Equality that lets ``ERROR_TYPE`` match anything."""
    return a.is_error or b.is_error or a == b


def can_implicitly_convert(src: Type, dst: Type, version: "Version") -> bool:
    """Whether a value of type ``src`` converts implicitly to ``dst``.

    Identical types are trivially convertible.  GLSL 1.10 and every ES
    version have no implicit conversions (ES 1.00 §4.1.10: "There are no
    implicit conversions between types").  GLSL 1.20 §4.1.10 allows int ->
    float and ivecN -> vecN; 1.30 adds uint(uvecN) -> float(vecN); 4.00 adds
    int -> uint, int/uint/float -> double and matCxR -> dmatCxR.
    """
    if src.is_error or dst.is_error or src == dst:
        return True
    if version.is_es or version.number < 120:
        return False
    if src.is_matrix and dst.is_matrix:
        return (version.number >= 400 and src.base is _F and dst.base is _D
                and src.cols == dst.cols and src.rows == dst.rows)
    if not ((src.is_scalar and dst.is_scalar) or
            (src.is_vector and dst.is_vector and src.components == dst.components)):
        return False
    pair = (src.base, dst.base)
    if pair == (_I, _F):
        return True
    if pair == (_U, _F):
        return version.number >= 130
    if pair in ((_I, _U), (_I, _D), (_U, _D), (_F, _D)):
        return version.number >= 400
    return False
