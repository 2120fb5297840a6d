"""The built-in function registry: every row of :mod:`.functions_common`,
:mod:`.functions_texture` and :mod:`.functions_gpu_shader4`, expanded once into concrete overloads and indexed
by name, so a lookup is a dict hit plus a filter on the row's columns.

>>> from glslx.version import GLSL_110, ESSL_100
>>> [str(s) for s in lookup_functions("texture2DLod", GLSL_110, "vertex")]
['vec4 texture2DLod(sampler2D, vec2, float)']
>>> lookup_functions("texture2DLod", GLSL_110, "fragment")
[]
>>> lookup_functions("texture1D", ESSL_100, "fragment")
[]
"""

from __future__ import annotations

from functools import lru_cache

from ..records import record
from ..version import Version
from . import functions_common, functions_gpu_shader4, functions_texture
from .signatures import Availability, Builtin, FunctionSignature, Stage, as_stage, dedupe

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Iterable, Optional

#: Every function row, in spec order (common functions first, then lookups).
FUNCTION_ROWS: tuple[Builtin, ...] = functions_common.ROWS + functions_texture.ROWS + functions_gpu_shader4.ROWS


@record(frozen=True, slots=True)
class ReservedFunctionName(Availability):
    """A built-in function of a newer language that the tables list by name
    only (image and atomic-counter functions, subgroup-free 4.60 votes).  A
    translator must not emit a user function with this name."""

    name: str


_IMAGE = dict(since=420, es_since=310)
RESERVED_NAMES: tuple[ReservedFunctionName, ...] = (
    # GLSL 4.20 §8.10 atomic counters, §8.12 image functions (ES 3.10)
    ReservedFunctionName("atomicCounterIncrement", **_IMAGE),
    ReservedFunctionName("atomicCounterDecrement", **_IMAGE),
    ReservedFunctionName("atomicCounter", **_IMAGE),
    *(ReservedFunctionName(n, **_IMAGE) for n in (
        "imageLoad", "imageStore", "imageAtomicAdd", "imageAtomicMin", "imageAtomicMax",
        "imageAtomicAnd", "imageAtomicOr", "imageAtomicXor", "imageAtomicExchange",
        "imageAtomicCompSwap")),
    ReservedFunctionName("imageSize", since=430, es_since=310),
    ReservedFunctionName("imageSamples", since=450),
    # GLSL 4.60 §8.18 shader invocation group functions
    ReservedFunctionName("anyInvocation", since=460),
    ReservedFunctionName("allInvocations", since=460),
    ReservedFunctionName("allInvocationsEqual", since=460),
    # GLSL 4.60 atomic counter arithmetic
    *(ReservedFunctionName(n, since=460) for n in (
        "atomicCounterAdd", "atomicCounterSubtract", "atomicCounterMin", "atomicCounterMax",
        "atomicCounterAnd", "atomicCounterOr", "atomicCounterXor", "atomicCounterExchange",
        "atomicCounterCompSwap")),
)


@lru_cache(maxsize=1)
def _rows_by_name() -> dict[str, tuple[Builtin, ...]]:
    by_name: dict[str, list[Builtin]] = {}
    for row in FUNCTION_ROWS:
        by_name.setdefault(row.name, []).append(row)
    return {name: tuple(rows) for name, rows in by_name.items()}


_OVERLOADS: dict[str, tuple[FunctionSignature, ...]] = {}


def _overloads(name: str) -> tuple[FunctionSignature, ...]:
    """The expanded overloads of one name, in row order; expanded on first lookup."""
    sigs = _OVERLOADS.get(name)
    if sigs is None:
        sigs = tuple(sig for row in _rows_by_name().get(name, ()) for sig in row.expand())
        _OVERLOADS[name] = sigs
    return sigs


@lru_cache(maxsize=1)
def _index() -> dict[str, tuple[FunctionSignature, ...]]:
    return {name: _overloads(name) for name in _rows_by_name()}


def _applies(row: Builtin, version: Version, stage: Optional[Stage],
             extensions: frozenset[str]) -> bool:
    if not row.in_version(version):
        return False
    if stage is not None and stage not in row.stages:
        return False
    return row.extension is None or row.extension in extensions


def lookup_functions(name: str, version: Version, stage: "Stage | str | None",
                     extensions: Iterable[str] = ()) -> list[FunctionSignature]:
    """The overloads of built-in ``name`` callable in ``version`` and
    ``stage`` (``None``: any stage), with rows behind an extension included
    only when that extension is in ``extensions``.  Each overload's ``row``
    gives its columns (``constant``, ``deprecated_in`` ...)."""
    sigs = _overloads(name)
    if not sigs:
        return []
    st = as_stage(stage) if stage is not None else None
    exts = frozenset(extensions)
    return dedupe(s for s in sigs if _applies(s.row, version, st, exts))


def all_overloads(name: str) -> tuple[FunctionSignature, ...]:
    """Every overload of ``name`` in any version, stage or extension: for
    diagnostics such as "texture2DLod is vertex-only in GLSL 1.10" or
    "dFdx needs GL_OES_standard_derivatives"."""
    return _overloads(name)


def is_builtin_function_name(name: str, version: Version, *, include_extensions: bool = True) -> bool:
    """Whether ``name`` names a built-in function in ``version`` in any stage
    (so a user function of that name would hide or clash with it).  With
    ``include_extensions`` (the default) extension-only names count too."""
    for sig in _overloads(name):
        row = sig.row
        if row.in_version(version) and (include_extensions or row.extension is None):
            return True
    return any(r.name == name and r.in_version(version) for r in RESERVED_NAMES)


def builtin_function_names(version: Version, *, include_extensions: bool = False) -> frozenset[str]:
    """Every built-in function name of ``version`` (the namer's reserved set)."""
    names = {sig.name for sigs in _index().values() for sig in sigs
             if sig.row.in_version(version) and (include_extensions or sig.row.extension is None)}
    names.update(r.name for r in RESERVED_NAMES if r.in_version(version))
    return frozenset(names)


def all_signatures(version: Version, stage: "Stage | str | None" = None,
                   extensions: Iterable[str] = ()) -> list[FunctionSignature]:
    """Every overload available in ``version`` (and ``stage``), deduplicated."""
    st = as_stage(stage) if stage is not None else None
    exts = frozenset(extensions)
    out: list[FunctionSignature] = []
    for sigs in _index().values():
        out.extend(dedupe(s for s in sigs if _applies(s.row, version, st, exts)))
    return out


def is_constant_foldable(sig: FunctionSignature) -> bool:
    """Whether a call of ``sig`` with constant arguments is a constant
    expression (GLSL 1.20 §4.3.3, ES 1.00 §5.10)."""
    return bool(getattr(sig.row, "constant", False))
