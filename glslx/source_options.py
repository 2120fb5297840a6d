"""How a shader's text is read: dialect, macros, include directories, preludes.

Real shader sources are configured before they compile: an engine picks the
dialect of files without ``#version``, defines macros, resolves ``#include``
and puts its own declarations first.  :class:`SourceOptions` carries those
choices to the front end (:func:`glslx.frontend.run_front_end`), the same for
``glslx check``, ``translate``, ``verify``, ``shader-test`` and the API.

The dialect of a file without ``#version``:

* ``default_version`` when it is set (``--default-version``, the
  configuration's ``default-version``, per glob in ``per-file-options``);
* otherwise GLSL 1.10 (GLSL 1.10 §3.3: "Shaders that do not include a
  #version directive will be treated as targeting version 1.10") — unless
  the active text uses a ``precision`` statement or a precision qualifier,
  which 1.10 does not have, or an active ``#extension`` line enables an
  extension glslx knows only for GLSL ES (``GL_OES_standard_derivatives``
  after the WebGL header ``#ifdef GL_ES / precision mediump float; /
  #endif``, whose precision line a desktop reading skips): then the file is
  GLSL ES 1.00 (GLSL ES 1.00 §3.4: "Shaders that do not include a #version
  directive will be treated as targeting version 1.00"; WebGL 1 shaders
  normally have none), with note P080, naming what it went by, so the
  choice can be made explicit.

>>> SourceOptions.build(defines=["USE_MAP", "LIGHTS=3"], undefines=["USE_MAP"]).defines
(('LIGHTS', '3'),)
>>> str(parse_version("100"))
'100 es'
"""

from __future__ import annotations

import re

from .codes import declare
from .records import record
from .version import DESKTOP_VERSIONS, ES_VERSIONS, Version

CODES: dict[str, tuple[str, str]] = declare(__name__, {
    "P080": ("es-dialect-detected", "a file without #version uses precision qualifiers or a GLSL ES extension: read as GLSL ES 1.00"),
})

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


class OptionError(ValueError):
    """A malformed option value (the command line exits 2)."""


@record(frozen=True)
class SourceOptions:
    """``default_version`` None: 1.10, or ES 1.00 by detection (see the module)."""

    default_version: Version | None = None
    defines: tuple[tuple[str, str], ...] = ()
    include_dirs: tuple[str, ...] = ()
    #: (name, text) of each prelude, in order
    preludes: tuple[tuple[str, str], ...] = ()

    @classmethod
    def build(cls, *, default_version: str | Version | None = None, defines=(), undefines=(),
              include_dirs=(), preludes=()) -> "SourceOptions":
        """From option values: ``defines`` as ``NAME[=VALUE]`` strings or
        ``(name, value)`` pairs (a later one wins; ``undefines`` remove
        names); raises :class:`OptionError` on a malformed value."""
        version = parse_version(default_version) if isinstance(default_version, str) else default_version
        table: dict[str, str] = {}
        for item in defines:
            name, value = parse_define(item) if isinstance(item, str) else item
            table[name] = value
        for name in undefines:
            _check_name(name, "-U")
            table.pop(name, None)
        return cls(version, tuple(table.items()), tuple(include_dirs), tuple(preludes))

    def merged(self, later: "SourceOptions") -> "SourceOptions":
        """These options with ``later`` on top (its version and defines win;
        include directories and preludes are appended)."""
        table = dict(self.defines)
        table.update(later.defines)
        return SourceOptions(later.default_version or self.default_version, tuple(table.items()),
                             self.include_dirs + later.include_dirs, self.preludes + later.preludes)

    def __reduce__(self):
        # Sent to worker processes (shader-test -j): rebuilt from plain values.
        version = None if self.default_version is None else str(self.default_version)
        return (_rebuild, (version, self.defines, self.include_dirs, self.preludes))

    def with_preludes(self, texts: dict) -> "SourceOptions":
        """These options with the text of each prelude named in ``texts``
        replaced (a translation's preludes, :mod:`glslx.translate.preludes`)."""
        if not texts or not self.preludes:
            return self
        return SourceOptions(self.default_version, self.defines, self.include_dirs,
                             tuple((name, texts.get(name, text)) for name, text in self.preludes))

    def without(self, names) -> "SourceOptions":
        """These options with the macros ``names`` undefined."""
        gone = set(names)
        return SourceOptions(self.default_version, tuple((n, v) for n, v in self.defines if n not in gone),
                             self.include_dirs, self.preludes)


DEFAULT_OPTIONS = SourceOptions()


def _rebuild(version, defines, include_dirs, preludes) -> SourceOptions:
    return SourceOptions(None if version is None else parse_version(version), defines, include_dirs, preludes)


def for_driver(text: str, path: str, options: "SourceOptions | None") -> str:
    """A (translated) source as an engine hands it to a GL driver under
    ``options``: the ``-D`` macros as ``#define`` lines after ``#version``,
    then the preludes (as glslx reads them: after ``#version``), and the
    ``#include`` lines expanded (drivers have no ``#include``).  The
    preludes of ``options`` are put in as they are: for a translation, pass
    the translated ones (:meth:`SourceOptions.with_preludes` with
    ``Translation.preludes``).  Once the lines are expanded, the include
    extensions' own ``#extension`` lines go (Mesa, for one, refuses
    ``GL_GOOGLE_include_directive``, glslang's extension).  A ``GL_`` macro
    of ``options`` (an engine's ``GL_LIGHTING``), which a driver does not let
    the text ``#define``, is renamed (``GLXD_GL_LIGHTING``) in the text and
    defined under that name."""
    if options is None:
        return text
    from .syntax.pp_include import expand_includes

    text = expand_includes(text, path, options.include_dirs)
    # the lines are expanded: the include extensions' directives go too (a
    # driver without GL_GOOGLE_include_directive refuses `require`)
    text = _INCLUDE_EXTENSION.sub("", text)
    if not options.defines and not options.preludes:
        return text
    defines = []
    for name, value in options.defines:
        if name.startswith("GL_"):
            # drivers refuse `#define GL_...` in the text (GLSL 1.10 §3.3 reserves the
            # prefix; Mesa: "Macro names starting with "GL_" are reserved"), so an
            # engine's GL_LIGHTING is renamed where the text names it
            renamed = _DRIVER_PREFIX + name
            text = re.sub(rf"\b{name}\b", renamed, text)
            name = renamed
        defines.append((name, value))
    lines = "".join(f"#define {name} {value}\n" for name, value in defines)
    lines += "".join(body if body.endswith("\n") else body + "\n" for _, body in options.preludes)
    match = re.search(r"^[ \t]*#[ \t]*version[^\n]*\n", text, re.M)  # comments may come first
    at = match.end() if match else 0
    return text[:at] + lines + text[at:]


#: the prefix :func:`for_driver` gives a ``GL_`` macro the application defines
_DRIVER_PREFIX = "GLXD_"

_INCLUDE_EXTENSION = re.compile(
    r"^[ \t]*#[ \t]*extension[ \t]+(?:GL_GOOGLE_include_directive|GL_ARB_shading_language_include)\b[^\n]*\n", re.M)


def parse_version(text: str) -> Version:
    """``110``, ``120``, ``1.20``, ``100`` (ES 1.00), ``300 es``, ``330 core`` ..."""
    try:
        version = Version.parse(str(text))
    except ValueError as error:
        raise OptionError(f"{text!r} is not a GLSL version ({error}); use 100, 110, 120, 300 es, 330 core ...") from None
    if version.number not in DESKTOP_VERSIONS and version.number not in ES_VERSIONS:
        raise OptionError(f"unsupported GLSL version {text!r}; use 100, 110, 120, ... 460, 300 es, 310 es, 320 es")
    if version.number in ES_VERSIONS and version.number != 100 and not version.is_es:
        version = Version(version.number, "es")
    return version


def parse_define(text: str, what: str = "-D") -> tuple[str, str]:
    """``NAME`` (defined as 1, as C compilers do) or ``NAME=VALUE``;
    ``what`` names the option in the message of a bad name."""
    name, sep, value = text.partition("=")
    _check_name(name, what)
    return name, value if sep else "1"


def _check_name(name: str, what: str) -> None:
    """A macro the application defines before the shader is compiled.

    GLSL 1.10 §3.3: "All macro names prefixed with "GL_" ... are also
    reserved" — for ``#define`` in the shader's text.  Engines define some
    themselves (OpenSceneGraph's ``GL_LIGHTING``, tested with ``#ifdef``),
    and glslangValidator's ``-DGL_LIGHTING`` defines one; only the
    predefined macros (``__VERSION__``, ``GL_ES`` ..., the extension macros)
    are refused, as glslangValidator refuses ``-DGL_ES`` ("Macro redefined")."""
    from .syntax.pp_extensions import KNOWN_EXTENSIONS

    if not _NAME.match(name):
        raise OptionError(f"{what} {name!r}: a macro name is a letter or `_` followed by letters, digits and `_`")
    if name in _PREDEFINED:
        raise OptionError(f"{what} {name!r}: {name} is predefined by the compiler and cannot be given")
    if name in KNOWN_EXTENSIONS:
        raise OptionError(f"{what} {name!r}: {name} is an extension's macro, which the compiler defines where "
                          "the extension is supported; it cannot be given")


_PREDEFINED = frozenset(("__LINE__", "__FILE__", "__VERSION__", "GL_ES", "GL_FRAGMENT_PRECISION_HIGH"))


__all__ = ["CODES", "DEFAULT_OPTIONS", "for_driver", "OptionError", "SourceOptions", "parse_define", "parse_version"]
