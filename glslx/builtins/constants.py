"""Built-in constants (``const int gl_Max...``) with the minimum values the
specs require; an implementation may report larger ones.

* GLSL 1.10 and 1.20 §7.4 "Built-in Constants" (same list and values).
* GLSL 1.30 §7.4 (also 1.40): new minimums; gl_MaxVaryingComponents and
  gl_MaxClipDistances appear; gl_MaxTextureUnits, gl_MaxTextureCoords,
  gl_MaxClipPlanes, gl_MaxLights and gl_MaxVaryingFloats are deprecated.
  The 1.30 and 1.40 documents print gl_MaxTextureUnits as 16; 1.50 corrects
  it to 2 (the GL 3.0 minimum), and 2 is recorded here.
* GLSL 1.50 §7.4 (also 3.30): geometry-stage limits; the deprecated ones
  stay only in the compatibility profile.  GLSL 4.20 §7.3.1 moves
  gl_MaxVaryingFloats to the compatibility profile too.  GLSL 4.10 adds the vector forms
  (``gl_MaxVertexUniformVectors`` ...).  The higher 4.x minimums are not
  tabulated: those versions use the 1.50 values.
* GLSL ES 1.00 §7.4 and ES 3.00 §7.3.
"""

from __future__ import annotations

from ..records import record
from ..types import INT, Type
from ..version import Version
from .signatures import Availability

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional


@record(frozen=True, slots=True)
class BuiltinConstant(Availability):
    name: str
    value: int

    @property
    def type(self) -> Type:
        return INT


C = BuiltinConstant
_GL1 = dict(until=130)                          # GLSL 1.10 / 1.20
_GL13 = dict(since=130, until=150)              # GLSL 1.30 / 1.40
_GL13_OLD = dict(since=130, until=150, deprecated_in=130, removed_in=140)
_GL15 = dict(since=150)                         # GLSL 1.50 and later
_GL15_COMPAT = dict(since=150, deprecated_in=130, removed_in=140)
_ES1 = dict(since=None, es_since=100, es_until=300)
_ES3 = dict(since=None, es_since=300)

CONSTANT_ROWS: tuple[BuiltinConstant, ...] = (
    # GLSL 1.10 / 1.20 §7.4
    C("gl_MaxLights", 8, **_GL1),
    C("gl_MaxClipPlanes", 6, **_GL1),
    C("gl_MaxTextureUnits", 2, **_GL1),
    C("gl_MaxTextureCoords", 2, **_GL1),
    C("gl_MaxVertexAttribs", 16, **_GL1),
    C("gl_MaxVertexUniformComponents", 512, **_GL1),
    C("gl_MaxVaryingFloats", 32, **_GL1),
    C("gl_MaxVertexTextureImageUnits", 0, **_GL1),
    C("gl_MaxCombinedTextureImageUnits", 2, **_GL1),
    C("gl_MaxTextureImageUnits", 2, **_GL1),
    C("gl_MaxFragmentUniformComponents", 64, **_GL1),
    C("gl_MaxDrawBuffers", 1, **_GL1),
    # GLSL 1.30 / 1.40 §7.4
    C("gl_MaxVertexAttribs", 16, **_GL13),
    C("gl_MaxVertexUniformComponents", 1024, **_GL13),
    C("gl_MaxVaryingFloats", 64, **dict(_GL13, deprecated_in=130)),
    C("gl_MaxVaryingComponents", 64, **_GL13),
    C("gl_MaxVertexTextureImageUnits", 16, **_GL13),
    C("gl_MaxCombinedTextureImageUnits", 16, **_GL13),
    C("gl_MaxTextureImageUnits", 16, **_GL13),
    C("gl_MaxFragmentUniformComponents", 1024, **_GL13),
    C("gl_MaxDrawBuffers", 8, **_GL13),
    C("gl_MaxClipDistances", 8, **_GL13),
    C("gl_MaxTextureUnits", 2, **_GL13_OLD),
    C("gl_MaxTextureCoords", 8, **_GL13_OLD),
    C("gl_MaxClipPlanes", 8, **_GL13_OLD),
    C("gl_MaxLights", 8, **_GL13_OLD),
    # GLSL 1.50 / 3.30 §7.4
    C("gl_MaxVertexAttribs", 16, **_GL15),
    C("gl_MaxVertexUniformComponents", 1024, **_GL15),
    # GLSL 4.20 §7.3.1 lists gl_MaxVaryingFloats among the compatibility
    # profile's constants only: the core profile drops it from 4.20.
    C("gl_MaxVaryingFloats", 60, **dict(_GL15, deprecated_in=130, removed_in=420)),
    C("gl_MaxVaryingComponents", 60, **dict(_GL15, deprecated_in=130)),
    C("gl_MaxVertexOutputComponents", 64, **_GL15),
    C("gl_MaxGeometryInputComponents", 64, **_GL15),
    C("gl_MaxGeometryOutputComponents", 128, **_GL15),
    C("gl_MaxFragmentInputComponents", 128, **_GL15),
    C("gl_MaxVertexTextureImageUnits", 16, **_GL15),
    C("gl_MaxCombinedTextureImageUnits", 48, **_GL15),
    C("gl_MaxTextureImageUnits", 16, **_GL15),
    C("gl_MaxFragmentUniformComponents", 1024, **_GL15),
    C("gl_MaxDrawBuffers", 8, **_GL15),
    C("gl_MaxClipDistances", 8, **_GL15),
    C("gl_MaxGeometryTextureImageUnits", 16, **_GL15),
    C("gl_MaxGeometryOutputVertices", 256, **_GL15),
    C("gl_MaxGeometryTotalOutputComponents", 1024, **_GL15),
    C("gl_MaxGeometryUniformComponents", 1024, **_GL15),
    C("gl_MaxGeometryVaryingComponents", 64, **_GL15),
    C("gl_MaxTextureUnits", 2, **_GL15_COMPAT),
    C("gl_MaxTextureCoords", 8, **_GL15_COMPAT),
    C("gl_MaxClipPlanes", 8, **_GL15_COMPAT),
    C("gl_MaxLights", 8, **_GL15_COMPAT),
    # GLSL 4.10 §7.3
    C("gl_MaxViewports", 16, since=410),
    C("gl_MaxVertexUniformVectors", 256, since=410),
    C("gl_MaxFragmentUniformVectors", 256, since=410),
    C("gl_MaxVaryingVectors", 15, since=410),
    # GLSL ES 1.00 §7.4
    C("gl_MaxVertexAttribs", 8, **_ES1),
    C("gl_MaxVertexUniformVectors", 128, **_ES1),
    C("gl_MaxVaryingVectors", 8, **_ES1),
    C("gl_MaxVertexTextureImageUnits", 0, **_ES1),
    C("gl_MaxCombinedTextureImageUnits", 8, **_ES1),
    C("gl_MaxTextureImageUnits", 8, **_ES1),
    C("gl_MaxFragmentUniformVectors", 16, **_ES1),
    C("gl_MaxDrawBuffers", 1, **_ES1),
    # GLSL ES 3.00 §7.3
    C("gl_MaxVertexAttribs", 16, **_ES3),
    C("gl_MaxVertexUniformVectors", 256, **_ES3),
    C("gl_MaxVertexOutputVectors", 16, **_ES3),
    C("gl_MaxFragmentInputVectors", 15, **_ES3),
    C("gl_MaxVertexTextureImageUnits", 16, **_ES3),
    C("gl_MaxCombinedTextureImageUnits", 32, **_ES3),
    C("gl_MaxTextureImageUnits", 16, **_ES3),
    C("gl_MaxFragmentUniformVectors", 224, **_ES3),
    C("gl_MaxDrawBuffers", 4, **_ES3),
    C("gl_MinProgramTexelOffset", -8, **_ES3),
    C("gl_MaxProgramTexelOffset", 7, **_ES3),
)


def lookup_constant(name: str, version: Version) -> Optional[BuiltinConstant]:
    """The row of constant ``name`` in ``version``, or ``None``."""
    for row in CONSTANT_ROWS:
        if row.name == name and row.in_version(version):
            return row
    return None


def constant_value(name: str, version: Version) -> Optional[int]:
    """The spec's minimum value of ``name`` in ``version``."""
    row = lookup_constant(name, version)
    return row.value if row else None


def constants_for(version: Version) -> dict[str, int]:
    """Every built-in constant of ``version`` with its minimum value."""
    return {row.name: row.value for row in CONSTANT_ROWS if row.in_version(version)}


def is_builtin_constant_name(name: str, version: Version) -> bool:
    return lookup_constant(name, version) is not None
