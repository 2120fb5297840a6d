"""Row machinery shared by the built-in tables: stages, version ranges, and a
small parser that turns a row's signature string into expanded overloads.

A signature string is ``RET NAME(PARAM, ...)`` where a parameter is
``[in|out|inout] TYPE`` and a type is a GLSL keyword or one of the generic
placeholders of the specs' function chapters (GLSL 1.10 §8: "genType"):

=============  ==========================================================
placeholder    expands to (all placeholders of a row share one index)
=============  ==========================================================
``genType``    float vec2 vec3 vec4
``genIType``   int ivec2 ivec3 ivec4   (``genUType``, ``genBType``,
               ``genDType`` likewise for uint, bool, double)
``vec``        vec2 vec3 vec4          (``ivec``, ``uvec``, ``bvec``,
               ``dvec`` likewise)
``mat``        mat2 mat3 mat4
``matNS``      mat2x3 mat2x4 mat3x2 mat3x4 mat4x2 mat4x3
``dmat``       dmat2 dmat3 dmat4 (``dmatNS`` likewise)
``g``          a ``g`` prefix (``gvec4``, ``gsampler2D``) expands to
               "", "i", "u" (float, int, uint results), GLSL 1.30 §8.7
=============  ==========================================================
"""

from __future__ import annotations

import re
from enum import Enum

from ..records import field, record
from ..types import Type, type_by_name
from ..version import Version

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Iterable, Optional


class Stage(str, Enum):
    VERTEX = "vertex"
    TESS_CONTROL = "tess_control"
    TESS_EVALUATION = "tess_evaluation"
    GEOMETRY = "geometry"
    FRAGMENT = "fragment"
    COMPUTE = "compute"

    def __str__(self) -> str:
        return self.value


VERTEX = frozenset({Stage.VERTEX})
FRAGMENT = frozenset({Stage.FRAGMENT})
GEOMETRY = frozenset({Stage.GEOMETRY})
TESS_CONTROL = frozenset({Stage.TESS_CONTROL})
COMPUTE = frozenset({Stage.COMPUTE})
ALL = frozenset(Stage)
#: Everything but fragment: where lookups compute no implicit derivatives.
NOT_FRAGMENT = ALL - FRAGMENT


def as_stage(stage: "Stage | str") -> Stage:
    return stage if isinstance(stage, Stage) else Stage(str(stage))


@record(frozen=True, slots=True, kw_only=True)
class Availability:
    """Version columns shared by every built-in row.

    ``since``: first desktop version (``None``: not on desktop).
    ``until``: first desktop version without the row, in every profile
    (used where a row's *stages* change, e.g. ``*Lod`` vertex-only < 1.30).
    ``deprecated_in``: desktop version that deprecates it.
    ``removed_in``: first desktop version whose *core* profile drops it; the
    compatibility profile keeps it (GLSL 1.40 has no profiles: removed).
    ``es_since`` / ``es_until``: ES range, ``es_until`` exclusive.
    ``extension``: the row exists only while this extension is enabled.
    """

    since: Optional[int] = 110
    until: Optional[int] = None
    deprecated_in: Optional[int] = None
    removed_in: Optional[int] = None
    es_since: Optional[int] = None
    es_until: Optional[int] = None
    extension: Optional[str] = None

    def in_version(self, version: Version) -> bool:
        n = version.number
        if version.is_es:
            return (self.es_since is not None and n >= self.es_since
                    and (self.es_until is None or n < self.es_until))
        if self.since is None or n < self.since:
            return False
        if self.until is not None and n >= self.until:
            return False
        if self.removed_in is not None and n >= self.removed_in:
            return version.profile == "compatibility"
        return True

    def is_deprecated(self, version: Version) -> bool:
        return (not version.is_es and self.deprecated_in is not None
                and version.number >= self.deprecated_in)


# ---------------------------------------------------------------------------
# Signature strings

_GEN = {
    "genType": ("float", "vec2", "vec3", "vec4"),
    "genIType": ("int", "ivec2", "ivec3", "ivec4"),
    "genUType": ("uint", "uvec2", "uvec3", "uvec4"),
    "genBType": ("bool", "bvec2", "bvec3", "bvec4"),
    "genDType": ("double", "dvec2", "dvec3", "dvec4"),
    "vec": ("vec2", "vec3", "vec4"),
    "ivec": ("ivec2", "ivec3", "ivec4"),
    "uvec": ("uvec2", "uvec3", "uvec4"),
    "bvec": ("bvec2", "bvec3", "bvec4"),
    "dvec": ("dvec2", "dvec3", "dvec4"),
    "mat": ("mat2", "mat3", "mat4"),
    "dmat": ("dmat2", "dmat3", "dmat4"),
    "matNS": ("mat2x3", "mat2x4", "mat3x2", "mat3x4", "mat4x2", "mat4x3"),
    "dmatNS": ("dmat2x3", "dmat2x4", "dmat3x2", "dmat3x4", "dmat4x2", "dmat4x3"),
}
_G_PREFIXES = ("", "i", "u")
_SIG = re.compile(r"^\s*(\w+)\s+(\w+)\s*\((.*)\)\s*$")
_QUALIFIERS = ("in", "out", "inout")


@record(frozen=True, slots=True)
class Param:
    """A parameter of a built-in function: its type and ``in``/``out``/``inout``."""

    type: Type
    qualifier: str = "in"  # "in", "out" or "inout"

    def __str__(self) -> str:
        return f"{self.qualifier} {self.type}" if self.qualifier != "in" else str(self.type)


@record(frozen=True, slots=True)
class FunctionSignature:
    """One concrete overload.  ``row`` is the table row it came from (its
    stages, version columns and ``constant`` flag); it takes no part in
    equality."""

    name: str
    return_type: Type
    params: tuple[Param, ...]
    row: object = field(default=None, compare=False, repr=False)

    @property
    def param_types(self) -> tuple[Type, ...]:
        return tuple(p.type for p in self.params)

    def __str__(self) -> str:
        return f"{self.return_type} {self.name}({', '.join(map(str, self.params))})"


@record(frozen=True, slots=True)
class ParsedSignature:
    """A table row's signature string split into return type, name and parameters."""

    return_type: str
    name: str
    params: tuple[tuple[str, str], ...]  # (qualifier, type word)


def parse_signature(text: str) -> ParsedSignature:
    """``"genType modf(genType, out genType)"`` -> words, not yet expanded."""
    m = _SIG.match(text)
    if not m:
        raise ValueError(f"bad built-in signature {text!r}")
    ret, name, body = m.groups()
    params: list[tuple[str, str]] = []
    for part in filter(None, (p.strip() for p in body.split(","))):
        words = part.split()
        qualifier = "in"
        if words[0] in _QUALIFIERS:
            qualifier, words = words[0], words[1:]
        if len(words) != 1:  # a parameter name may follow the type; ignore it
            words = words[:1]
        params.append((qualifier, words[0]))
    if params == [("in", "void")]:
        params = []
    return ParsedSignature(ret, name, tuple(params))


def _words(parsed: ParsedSignature) -> list[str]:
    return [parsed.return_type] + [w for _, w in parsed.params]


def _expansions(parsed: ParsedSignature) -> list[dict[str, str]]:
    """Substitution maps for every overload a row stands for."""
    words = _words(parsed)
    gens = sorted({w for w in words if w in _GEN})
    sizes = {len(_GEN[g]) for g in gens}
    if len(sizes) > 1:
        raise ValueError(f"placeholders of different lengths in {parsed}")
    count = sizes.pop() if sizes else 1
    uses_g = any(w.startswith("g") and w[1:] and type_by_name(w[1:]) is not None
                 and w not in _GEN for w in words)
    maps: list[dict[str, str]] = []
    for prefix in (_G_PREFIXES if uses_g else ("",)):
        for i in range(count):
            subst = {g: _GEN[g][i] for g in gens}
            if uses_g:
                for w in words:
                    if w.startswith("g") and w not in _GEN and type_by_name(w[1:]) is not None:
                        subst[w] = prefix + w[1:]
            maps.append(subst)
    return maps


def _resolve(word: str) -> Type:
    t = type_by_name(word)
    if t is None:
        raise ValueError(f"unknown type {word!r} in a built-in signature")
    return t


def expand_signature(text: str, row: object = None) -> list[FunctionSignature]:
    """Every concrete overload a signature string stands for."""
    parsed = parse_signature(text)
    out = []
    for subst in _expansions(parsed):
        ret = _resolve(subst.get(parsed.return_type, parsed.return_type))
        params = tuple(Param(_resolve(subst.get(w, w)), q) for q, w in parsed.params)
        out.append(FunctionSignature(parsed.name, ret, params, row))
    return out


def signature_name(text: str) -> str:
    """The function name of a signature string: the word before ``(``
    (cheap: the rows are indexed by name before any is parsed)."""
    head = text.split("(", 1)[0].split()
    if len(head) != 2:
        return parse_signature(text).name  # malformed: let the parser say so
    return head[1]


def dedupe(signatures: Iterable[FunctionSignature]) -> list[FunctionSignature]:
    """Keep the first of overloads with equal parameter types
    (``min(genType, float)`` and ``min(genType, genType)`` meet at float)."""
    seen: set[tuple[str, tuple[Type, ...]]] = set()
    out = []
    for sig in signatures:
        key = (sig.name, sig.param_types)
        if key not in seen:
            seen.add(key)
            out.append(sig)
    return out


@record(frozen=True, slots=True)
class Builtin(Availability):
    """One row of a function table: a signature string (possibly generic),
    the stages it exists in, its version columns, and whether a call with
    constant arguments is a constant expression (GLSL 1.20 §4.3.3 / ES 1.00
    §5.10: "a built-in function call whose arguments are all constant
    expressions, with the exception of the texture lookup functions")."""

    signature: str
    stages: frozenset = ALL
    constant: bool = True

    @property
    def name(self) -> str:
        return signature_name(self.signature)

    def in_stage(self, stage: "Stage | str") -> bool:
        return as_stage(stage) in self.stages

    def expand(self) -> list[FunctionSignature]:
        return expand_signature(self.signature, self)
