"""Translation targets: the modern language a legacy program is moved to.

A target is a class with flags (naga's back-end options, sqlglot dialects):

>>> Target.named("330 core").VERSION
Version(number=330, profile='core')
>>> Target.named("300 es").NEEDS_DEFAULT_PRECISION
True
"""

from __future__ import annotations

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

    def reserved_words(self) -> frozenset[str]:
        """Keywords, reserved words and built-in function names of the
        target: a user identifier spelled like one must be renamed."""
        return _reserved(self.VERSION) | frozenset(self.EXTRA_RESERVED.split())

    @staticmethod
    def named(name: str) -> "Target":
        version = Version.parse(name)
        if version.is_desktop and not version.profile:
            version = Version(version.number, "core")
        for cls in TARGETS:
            if cls.VERSION == version:
                return cls()
        raise ValueError(f"unknown target {name!r}; use one of {', '.join(c.VERSION.__str__() for c in TARGETS)}")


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


class Essl300(Target):
    VERSION = Version(300, "es")
    NEEDS_DEFAULT_PRECISION = True
    FRAGMENT_OUTPUT_PRECISION = "mediump"
    HAS_CLIP_DISTANCE = False
    HAS_TEXTURE_1D = False
    HAS_TEXTURE_RECT = False
    HAS_TEXTURE_1D_ARRAY = False
    EXTERNAL_IMAGE_EXTENSION = "GL_OES_EGL_image_external_essl3"
    HAS_LINE_CONTINUATION = True
    IMPLICIT_CONVERSIONS = False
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


TARGETS = (Glsl330Core, Glsl410Core, Glsl450Core, Essl300)
TARGET_NAMES = tuple(str(c.VERSION) for c in TARGETS)
