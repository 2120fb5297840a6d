"""Translation targets: the modern language a legacy program is moved to.

A target is a class with flags (naga's back-end options, sqlglot dialects):
every difference between target languages that a rewrite acts on is a named
flag here, so a rewrite reads ``target.UNIFORM_INITIALIZERS`` and never
``target.is_es`` or a version number.  The legacy language a shader is
written in is described the same way, by :class:`SourceLanguage`.

>>> Target.named("330 core").VERSION
Version(number=330, profile='core')
>>> Target.named("300 es").NEEDS_DEFAULT_PRECISION
True
>>> SourceLanguage.of(Version(120)).IMPLICIT_CONVERSIONS
True
"""

from __future__ import annotations

import re
from functools import lru_cache

from ..builtins.functions import builtin_function_names
from ..syntax.keywords import keyword_table
from ..version import Version


class Target:
    VERSION: Version = Version(330, "core")
    #: GLSL ES 3.00 §4.5.4: "The fragment language has no default precision
    #: qualifier for floating point types" -> a ``precision`` statement.
    NEEDS_DEFAULT_PRECISION = False
    #: Precision written on generated fragment outputs (ES only).
    FRAGMENT_OUTPUT_PRECISION: str | None = None
    #: gl_ClipDistance exists (GLSL 1.30 §7.1); ES 3.00 has none.
    HAS_CLIP_DISTANCE = True
    #: 1D and rectangle textures exist (ES 3.00 has neither).
    HAS_TEXTURE_1D = True
    HAS_TEXTURE_RECT = True
    #: 1D array textures (GLSL 1.30 §4.1.7 ``sampler1DArray``); ES 3.00 has
    #: only ``sampler2DArray`` (§4.1.7).
    HAS_TEXTURE_1D_ARRAY = True
    #: Buffer textures (GLSL 1.40 §4.1.7 ``samplerBuffer``); ES 3.00 has none.
    HAS_TEXTURE_BUFFER = True
    #: The ``noperspective`` qualifier (GLSL 1.30 §4.3.9); ES 3.00 reserves it.
    HAS_NOPERSPECTIVE = True
    #: ``gl_PrimitiveID`` as a fragment input (GLSL 1.50 §7.1); ES 3.00 lacks it.
    HAS_FRAGMENT_PRIMITIVE_ID = True
    #: glBindFragDataLocation binds an output without a layout location
    #: (GLSL 1.30 §4.3.6); ES 3.00 has no such call and wants a location on
    #: each of several outputs (§4.3.8.2).
    BINDS_FRAG_DATA_LOCATION = True
    #: An external-image sampler (``samplerExternalOES``) through an
    #: extension the target has: ES 3.00 with GL_OES_EGL_image_external_essl3;
    #: desktop GLSL has none.
    EXTERNAL_IMAGE_EXTENSION: str | None = None
    #: GLSL 4.20 §3.2 and ES 3.00 §3.1 splice backslash-newline ("line
    #: continuation"); 3.30 and 4.10 do not (glslang rejects it there).
    HAS_LINE_CONTINUATION = False
    #: GLSL 1.20 §4.1.10 and 3.30 convert int -> float implicitly; ES 3.00
    #: §4.1.10: "There are no implicit conversions between types."
    IMPLICIT_CONVERSIONS = True
    #: Generated declarations carry a precision word (``highp vec4``), so
    #: they do not depend on a stage's default precision (ES only).
    WRITES_PRECISION = False
    #: GLSL 1.20 §4.3.5 lets a uniform have an initializer; GLSL ES 3.00
    #: §4.3.5 does not (uniforms are "initialized ... through the API").
    UNIFORM_INITIALIZERS = True
    #: GLSL 1.10/3.30 let a plain global be initialised from a non-constant
    #: expression; GLSL ES 3.00 §4.3: "any initializer must be a constant
    #: expression".
    NONCONSTANT_GLOBAL_INITIALIZERS = True
    #: GLSL 1.20 §4.1.9 sizes an unsized array from its largest constant
    #: index; GLSL ES 3.00 §4.1.9 has no implicitly sized arrays.
    IMPLICIT_ARRAY_SIZES = True
    #: GLSL ES 3.00 §3.4 defines the macro ``GL_ES`` (to 1); desktop does not.
    DEFINES_GL_ES = False
    #: ``#version`` goes on the very first line (GLSL ES 3.00 implementations,
    #: WebGL 2 and glslang, want it there); desktop ones take it after
    #: leading comments.
    VERSION_ON_FIRST_LINE = False
    #: An ES program links one shader per stage, so the shaders of a stage
    #: are merged into one source (else M011).
    ONE_SHADER_PER_STAGE = False
    #: which column of an "in core since (desktop, ES)" table applies
    CORE_COLUMN = 0

    def core_since(self, desktop: int | None, es: int | None) -> bool:
        """Whether a feature that became core in desktop GLSL ``desktop`` and
        GLSL ES ``es`` (``None``: never) is core in this target."""
        first = (desktop, es)[self.CORE_COLUMN]
        return first is not None and self.VERSION.number >= first
    #: ``invariant`` on a fragment input: GLSL 1.20 §4.6.1 requires it to
    #: match the vertex output's; ES 3.00 §4.6.1 and GLSL 4.30 §4.6.1 "Only
    #: variables output from a shader can be candidates for invariance"
    #: (glslang rejects an invariant input in 4.50 and ES 3.00).
    INVARIANT_INPUTS = True

    @property
    def version(self) -> Version:
        return self.VERSION

    @property
    def is_es(self) -> bool:
        return self.VERSION.is_es

    @property
    def name(self) -> str:
        return str(self.VERSION)

    @property
    def version_line(self) -> str:
        return f"#version {self.VERSION.number} {self.VERSION.profile}".rstrip()

    #: words the keyword tables leave out for this target
    EXTRA_RESERVED = ""
    #: A geometry stage (GLSL 1.50 §4.3.4); ES 3.00 has vertex and fragment
    #: shaders only.
    HAS_GEOMETRY_STAGE = True
    #: Arrays of arrays (GLSL 4.30 §4.1.9): a geometry input that is an array
    #: per vertex (``in float x[3][2]``).
    HAS_ARRAYS_OF_ARRAYS = False
    #: A fragment output array indexed with a variable (desktop GLSL; ES 3.00
    #: takes constant integral expressions only: glslang "variable indexing
    #: fragment shader output array ... not supported with this profile: es").
    HAS_DYNAMIC_OUTPUT_INDEXING = True

    def reserved_words(self) -> frozenset[str]:
        """Keywords, reserved words and built-in function names of the
        target: a user identifier spelled like one must be renamed."""
        return _reserved(self.VERSION) | frozenset(self.EXTRA_RESERVED.split())

    @staticmethod
    def named(name: str) -> "Target":
        canonical = canonical_target_name(name)
        for cls in TARGETS:
            if str(cls.VERSION) == canonical:
                return cls()
        raise ValueError(f"unknown target {name!r}: use one of {', '.join(TARGET_NAMES)}")


@lru_cache(maxsize=8)
def _reserved(version: Version) -> frozenset[str]:
    words = set(keyword_table(version))
    words |= builtin_function_names(version, include_extensions=False)
    return frozenset(words)


class Glsl330Core(Target):
    VERSION = Version(330, "core")


class Glsl410Core(Target):
    VERSION = Version(410, "core")


class Glsl450Core(Target):
    VERSION = Version(450, "core")
    HAS_LINE_CONTINUATION = True
    HAS_ARRAYS_OF_ARRAYS = True
    INVARIANT_INPUTS = False


class Essl300(Target):
    VERSION = Version(300, "es")
    NEEDS_DEFAULT_PRECISION = True
    FRAGMENT_OUTPUT_PRECISION = "mediump"
    HAS_CLIP_DISTANCE = False
    HAS_TEXTURE_1D = False
    HAS_TEXTURE_RECT = False
    HAS_TEXTURE_1D_ARRAY = False
    HAS_TEXTURE_BUFFER = False
    HAS_NOPERSPECTIVE = False
    HAS_FRAGMENT_PRIMITIVE_ID = False
    HAS_DYNAMIC_OUTPUT_INDEXING = False
    BINDS_FRAG_DATA_LOCATION = False
    EXTERNAL_IMAGE_EXTENSION = "GL_OES_EGL_image_external_essl3"
    HAS_GEOMETRY_STAGE = False
    HAS_LINE_CONTINUATION = True
    IMPLICIT_CONVERSIONS = False
    WRITES_PRECISION = True
    UNIFORM_INITIALIZERS = False
    NONCONSTANT_GLOBAL_INITIALIZERS = False
    IMPLICIT_ARRAY_SIZES = False
    DEFINES_GL_ES = True
    VERSION_ON_FIRST_LINE = True
    ONE_SHADER_PER_STAGE = True
    CORE_COLUMN = 1
    INVARIANT_INPUTS = False
    # GLSL ES 3.00 §3.8 "reserved for future use" (beyond the desktop 3.30 list)
    EXTRA_RESERVED = (
        "coherent volatile restrict readonly writeonly resource atomic_uint noperspective patch sample "
        "subroutine common partition active filter superp image1D image2D image3D imageCube iimage1D "
        "iimage2D iimage3D iimageCube uimage1D uimage2D uimage3D uimageCube image1DArray image2DArray "
        "iimage1DArray iimage2DArray uimage1DArray uimage2DArray imageBuffer iimageBuffer uimageBuffer "
        "sampler1D sampler1DShadow sampler1DArray sampler1DArrayShadow isampler1D isampler1DArray "
        "usampler1D usampler1DArray sampler2DRect sampler2DRectShadow isampler2DRect usampler2DRect "
        "samplerBuffer isamplerBuffer usamplerBuffer sampler2DMS isampler2DMS usampler2DMS "
        "sampler2DMSArray isampler2DMSArray usampler2DMSArray")


class SourceLanguage:
    """The legacy language of a shader being translated, as flags (the
    reading side of a dialect): what of it the rewrites must act on."""

    __slots__ = ("version", "DEFINES_GL_ES", "MODERN", "MODERN_ES", "IMPLICIT_CONVERSIONS", "IMPLICIT_ARRAY_SIZES")

    def __init__(self, version: Version):
        self.version = version
        #: GLSL ES 1.00 §3.4: ``GL_ES`` is defined in every ES shader.
        self.DEFINES_GL_ES = version.is_es
        #: GLSL 1.30+ / ES 3.00+: already modern (its precision, outputs and
        #: initializers are its own; nothing in it is legacy).
        self.MODERN = version.number >= (300 if version.is_es else 130)
        #: GLSL ES 3.00+: already an ES target language.
        self.MODERN_ES = self.MODERN and version.is_es
        #: GLSL 1.20 §4.1.10 converts int -> float implicitly; GLSL 1.10 and
        #: ES 1.00 §4.1.10 ("There are no implicit conversions") do not.
        self.IMPLICIT_CONVERSIONS = not version.is_es and version.number >= 120
        #: desktop GLSL sizes an unsized array implicitly; ES 1.00 does not.
        self.IMPLICIT_ARRAY_SIZES = not version.is_es

    @staticmethod
    def of(version: Version | None) -> "SourceLanguage":
        return _source_language(version or Version(110))


@lru_cache(maxsize=16)
def _source_language(version: Version) -> SourceLanguage:
    return SourceLanguage(version)


TARGETS = (Glsl330Core, Glsl410Core, Glsl450Core, Essl300)
TARGET_NAMES = tuple(str(c.VERSION) for c in TARGETS)


def canonical_target_name(text: str) -> str | None:
    """A target's name as ``#version`` writes it, from the spellings users
    type: ``330``, ``330core`` and ``330 core`` are 330 core, ``300es``,
    ``300 ES`` and ``300 es`` are ES 3.00 (None: no target of glslx)."""
    match = re.fullmatch(r"\s*([0-9]+)\s*(core|es)?\s*", text.lower())
    if match is None:
        return None
    number, profile = match.groups()
    name = f"{number} {profile or 'core'}"
    return name if name in TARGET_NAMES else None
