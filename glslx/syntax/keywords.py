"""Version-dependent keyword and reserved-word tables for the lexer.

Every word lexes as ``IDENTIFIER``; :func:`keyword_table` says, for one
version, which words are keywords (and which grammar terminal they become)
and which are reserved (an error, code S003).  Sources:

* GLSL 1.10 §3.6 and GLSL 1.20 §3.6 (keywords, "reserved for future use");
* GLSL ES 1.00 §3.7;
* GLSL 1.30-4.60 §3.6 for the words a translator emits (those tables are
  kept approximate: a word is a keyword from the version that introduced it).
"""

from __future__ import annotations

from functools import lru_cache

from ..version import Version

RESERVED = "RESERVED"

_VECTORS = "vec2 vec3 vec4 bvec2 bvec3 bvec4 ivec2 ivec3 ivec4"
_MATRICES_SQUARE = "mat2 mat3 mat4"
_MATRICES_NONSQUARE = "mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4"

_CONTROL = {
    "struct": "STRUCT",
    "if": "IF",
    "else": "ELSE",
    "for": "FOR",
    "while": "WHILE",
    "do": "DO",
    "break": "BREAK",
    "continue": "CONTINUE",
    "return": "RETURN",
    "discard": "DISCARD",
    "true": "BOOLCONSTANT",
    "false": "BOOLCONSTANT",
}

# GLSL 1.10 §3.6.
_DESKTOP_110_TYPES = f"void bool int float {_VECTORS} {_MATRICES_SQUARE} sampler1D sampler2D sampler3D samplerCube sampler1DShadow sampler2DShadow"
_DESKTOP_110_QUALIFIERS = "attribute const uniform varying in out inout"
_DESKTOP_110_RESERVED = (
    "asm class union enum typedef template this packed goto switch default inline noinline volatile "
    "public static extern external interface long short double half fixed unsigned input output "
    "hvec2 hvec3 hvec4 dvec2 dvec3 dvec4 fvec2 fvec3 fvec4 sampler2DRect sampler3DRect "
    "sampler2DRectShadow sizeof cast namespace using"
)
# GLSL 1.20 §3.6 adds keywords and reserves the precision words.
_DESKTOP_120_TYPES = _MATRICES_NONSQUARE
_DESKTOP_120_QUALIFIERS = "invariant centroid"
_DESKTOP_120_RESERVED = "lowp mediump highp precision"

# GLSL ES 1.00 §3.7.
_ES_100_TYPES = f"void bool int float {_VECTORS} {_MATRICES_SQUARE} sampler2D samplerCube"
_ES_100_QUALIFIERS = "attribute const uniform varying in out inout invariant"
_ES_100_RESERVED = (
    "asm class union enum typedef template this packed goto switch default inline noinline volatile "
    "public static extern external interface flat long short double half fixed unsigned superp input "
    "output hvec2 hvec3 hvec4 dvec2 dvec3 dvec4 fvec2 fvec3 fvec4 sampler1D sampler3D sampler1DShadow "
    "sampler2DShadow sampler2DRect sampler3DRect sampler2DRectShadow sizeof cast namespace using"
)

# Extensions that turn reserved words of the legacy languages into types.
_EXTENSION_TYPES = {
    "GL_ARB_texture_rectangle": "sampler2DRect sampler2DRectShadow",
    "GL_OES_texture_3D": "sampler3D",
    "GL_OES_EGL_image_external": "samplerExternalOES",
    "GL_OES_EGL_image_external_essl3": "samplerExternalOES",
    "GL_EXT_shadow_samplers": "sampler2DShadow",
    "GL_EXT_texture_array": "sampler1DArray sampler2DArray sampler1DArrayShadow sampler2DArrayShadow",
    # GL_EXT_gpu_shader4 §4.1: "unsigned int" (``unsigned`` joins the next
    # ``int``; see UNSIGNED), the unsigned vectors and the new samplers.
    "GL_EXT_gpu_shader4": (
        "uint uvec2 uvec3 uvec4 samplerCubeShadow sampler1DArray sampler2DArray sampler1DArrayShadow "
        "sampler2DArrayShadow sampler2DRect sampler2DRectShadow samplerBuffer isampler1D isampler2D "
        "isampler3D isamplerCube isampler2DRect isampler1DArray isampler2DArray isamplerBuffer usampler1D "
        "usampler2D usampler3D usamplerCube usampler2DRect usampler1DArray usampler2DArray usamplerBuffer"
    ),
}

#: Extensions that turn words into qualifiers of the legacy languages.
#: GL_EXT_gpu_shader4 §4.3.6 (Interpolation): "flat", "noperspective" and
#: "centroid" qualify varyings.
_EXTENSION_QUALIFIERS = {"GL_EXT_gpu_shader4": "flat noperspective centroid"}

#: The table entry of ``unsigned`` where GL_EXT_gpu_shader4 makes
#: ``unsigned int`` a type: the lexer joins ``unsigned`` and the ``int``
#: after it into one BUILTIN_TYPE token ``unsigned int`` (so the grammar
#: needs no new rule); ``unsigned`` before anything else stays reserved.
UNSIGNED = "UNSIGNED"

def extension_of_type_word(word: str) -> str | None:
    """The extension that makes the reserved ``word`` a type (``sampler2DRect``
    -> GL_ARB_texture_rectangle), or None."""
    return next((ext for ext, words in _EXTENSION_TYPES.items() if word in words.split()), None)


# GLSL 1.30-4.60: (desktop version introducing it, terminal, words).
_MODERN = [
    (130, "SWITCH", "switch"),
    (130, "CASE", "case"),
    (130, "DEFAULT", "default"),
    (130, "PRECISION", "precision"),
    (130, "PRECISION_QUALIFIER", "lowp mediump highp"),
    (130, "QUALIFIER", "flat smooth noperspective"),
    (
        130,
        "BUILTIN_TYPE",
        "uint uvec2 uvec3 uvec4 sampler1DArray sampler2DArray sampler1DArrayShadow sampler2DArrayShadow "
        "samplerCubeShadow isampler1D isampler2D isampler3D isamplerCube isampler1DArray isampler2DArray "
        "usampler1D usampler2D usampler3D usamplerCube usampler1DArray usampler2DArray",
    ),
    (140, "LAYOUT", "layout"),
    (
        140,
        "BUILTIN_TYPE",
        "sampler2DRect sampler2DRectShadow isampler2DRect usampler2DRect samplerBuffer isamplerBuffer usamplerBuffer",
    ),
    (150, "BUILTIN_TYPE", "sampler2DMS isampler2DMS usampler2DMS sampler2DMSArray isampler2DMSArray usampler2DMSArray"),
    (400, "QUALIFIER", "patch sample precise"),
    (
        400,
        "BUILTIN_TYPE",
        "double dvec2 dvec3 dvec4 dmat2 dmat3 dmat4 dmat2x2 dmat2x3 dmat2x4 dmat3x2 dmat3x3 dmat3x4 "
        "dmat4x2 dmat4x3 dmat4x4 samplerCubeArray samplerCubeArrayShadow isamplerCubeArray usamplerCubeArray",
    ),
    (420, "QUALIFIER", "coherent volatile restrict readonly writeonly"),
    (
        420,
        "BUILTIN_TYPE",
        "atomic_uint "
        + " ".join(
            prefix + "image" + dim
            for dim in ("1D", "2D", "3D", "2DRect", "Cube", "Buffer", "1DArray", "2DArray", "CubeArray", "2DMS", "2DMSArray")
            for prefix in ("", "i", "u")
        ),
    ),
    (430, "QUALIFIER", "buffer shared"),
]
_MODERN_RESERVED = (
    "common partition active asm class union enum typedef template this resource goto inline noinline "
    "public static extern external interface long short half fixed unsigned superp input output "
    "hvec2 hvec3 hvec4 fvec2 fvec3 fvec4 sampler3DRect filter sizeof cast namespace using"
)
# Modern ES versions read like the desktop version with the same features.
_ES_AS_DESKTOP = {300: 330, 310: 430, 320: 450}


class Joined:
    """A match-like record of ``unsigned int`` joined into one word: the
    token ``text`` from ``end(1)`` to ``end()`` (as the lexer's matches,
    whose first group is the spaces before the token)."""

    __slots__ = ("lastgroup", "text", "_start", "_end")

    def __init__(self, kind: str, text: str, start: int, end: int):
        self.lastgroup, self.text, self._start, self._end = kind, text, start, end

    def end(self, group: int = 0) -> int:
        return self._start if group == 1 else self._end


def join_unsigned(matches, ignore, identifier: str = "IDENTIFIER"):
    """Lexer matches with each ``unsigned`` + ``int`` (comments and spaces
    between them allowed) joined into one IDENTIFIER match ``unsigned int``
    spanning both words; used while the keyword table maps ``unsigned`` to
    :data:`UNSIGNED`.  An ``unsigned`` before anything else passes through
    unchanged (and stays a reserved word)."""
    pending = None
    skipped = []
    for m in matches:
        word = m.string[m.end(1):m.end()] if m.lastgroup == identifier else None
        if pending is not None:
            if m.lastgroup in ignore:
                skipped.append(m)
                continue
            if word == "int":
                yield Joined(identifier, "unsigned int", pending.end(1), m.end())
                pending, skipped = None, []
                continue
            yield pending
            yield from skipped
            pending, skipped = None, []
        if word == "unsigned":
            pending = m
            continue
        yield m
    if pending is not None:
        yield pending
        yield from skipped


def _add(table: dict[str, str], words: str, kind: str) -> None:
    for word in words.split():
        table[word] = kind


@lru_cache(maxsize=64)
def keyword_table(version: Version, extensions: frozenset[str] = frozenset()) -> dict[str, str]:
    """Word -> grammar terminal (or :data:`RESERVED`) for ``version``.

    ``extensions`` are the names enabled by ``#extension`` directives; a few
    make reserved legacy words into types (``GL_OES_texture_3D``).
    """
    table: dict[str, str] = {}
    if version.is_es and version.number < 300:
        _add(table, _ES_100_RESERVED, RESERVED)
        _add(table, _ES_100_TYPES, "BUILTIN_TYPE")
        _add(table, _ES_100_QUALIFIERS, "QUALIFIER")
        _add(table, "lowp mediump highp", "PRECISION_QUALIFIER")
        table["precision"] = "PRECISION"
    elif version.is_desktop and version.number < 130:
        _add(table, _DESKTOP_110_RESERVED, RESERVED)
        _add(table, _DESKTOP_110_TYPES, "BUILTIN_TYPE")
        _add(table, _DESKTOP_110_QUALIFIERS, "QUALIFIER")
        if version.number >= 120:
            _add(table, _DESKTOP_120_RESERVED, RESERVED)
            _add(table, _DESKTOP_120_TYPES, "BUILTIN_TYPE")
            _add(table, _DESKTOP_120_QUALIFIERS, "QUALIFIER")
    else:
        number = _ES_AS_DESKTOP.get(version.number, 450) if version.is_es else version.number
        _add(table, _MODERN_RESERVED, RESERVED)
        if number < 400:
            _add(table, "double dvec2 dvec3 dvec4", RESERVED)
        if number < 420:
            table["volatile"] = RESERVED
        _add(table, _DESKTOP_110_TYPES, "BUILTIN_TYPE")
        _add(table, _DESKTOP_120_TYPES, "BUILTIN_TYPE")
        _add(table, _DESKTOP_110_QUALIFIERS, "QUALIFIER")
        _add(table, _DESKTOP_120_QUALIFIERS, "QUALIFIER")
        for since, kind, words in _MODERN:
            if number >= since:
                _add(table, words, kind)
        if version.is_es:
            _add(table, "attribute varying", RESERVED)
    for extension in extensions:
        words = _EXTENSION_TYPES.get(extension)
        if words:
            for word in words.split():
                if table.get(word) == RESERVED or word not in table:
                    table[word] = "BUILTIN_TYPE"
        for word in _EXTENSION_QUALIFIERS.get(extension, "").split():
            if table.get(word) == RESERVED or word not in table:
                table[word] = "QUALIFIER"
    if "GL_EXT_gpu_shader4" in extensions and version.is_desktop and version.number < 130 \
            and table.get("unsigned") == RESERVED:
        table["unsigned"] = UNSIGNED
        table["unsigned int"] = "BUILTIN_TYPE"
    table.update(_CONTROL)
    return table
