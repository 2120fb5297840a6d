"""``#include "file"`` and preludes: text read into a shader from other files.

GL_GOOGLE_include_directive: "``#include "path"`` ... ``#include <path>`` ...
The directive is replaced by the content of the file", with quoted paths
looked up relative to the including file first, then in the include
directories, and angle-bracket paths in the include directories only; the
directive is available once ``#extension GL_GOOGLE_include_directive`` (or
``GL_ARB_shading_language_include``, whose ``#include`` takes the same
forms) is enabled.  glslangValidator's ``-I DIR`` adds include directories.

A prelude is text an engine puts before the source (three.js's
ShaderMaterial declarations, a default precision line): it is processed
before the first line of the source, or right after its ``#version``.

Each included file and prelude becomes a :class:`~glslx.source.Region` of
the including :class:`~glslx.source.SourceFile`: its offsets lie past the
end of the including text, so tokens and diagnostics keep one span space
and :func:`glslx.diagnostics.relocate` later names the file, its line, and
the ``#include`` lines it was reached through.

Bounds: includes nest at most :data:`MAX_INCLUDE_DEPTH` deep and read at
most :data:`MAX_INCLUDED_BYTES` in all (P084); a file that includes itself,
directly or not, is refused (P082).
"""

from __future__ import annotations

import os
import re

from ..codes import declare
from ..source import Region, SourceFile, Span
from .pp_lexer import Splicer

CODES: dict[str, tuple[str, str]] = declare(__name__, {
    "P081": ("include-not-found", "an `#include`d file is not found in the including file's directory or the include directories"),
    "P082": ("include-cycle", "a file includes itself, directly or through other files"),
    "P083": ("include-extension-not-enabled", "`#include` without `#extension GL_GOOGLE_include_directive` (or GL_ARB_shading_language_include)"),
    "P084": ("include-too-deep", "includes nest deeper, or read more text, than the limit"),
    "P085": ("invalid-include-directive", "a malformed `#include` directive"),
    "P086": ("include-not-text", "an `#include`d file or prelude is not GLSL text (binary, or too large)"),
})

INCLUDE_EXTENSIONS = ("GL_GOOGLE_include_directive", "GL_ARB_shading_language_include")
MAX_INCLUDE_DEPTH = 64
MAX_INCLUDED_BYTES = 16 * 1024 * 1024
MAX_FILE_BYTES = 4 * 1024 * 1024

_INCLUDE = re.compile(r'#[ \t]*include[ \t]*(?:"([^"\n]*)"|<([^>\n]*)>)[ \t\r]*(?://.*|/\*.*?\*/[ \t\r]*)*$')
# The source starts with #version (after comments and white space): preludes go after it.
_VERSION_FIRST = re.compile(r"(?:\s|//[^\n]*|/\*.*?\*/)*#[ \t]*version\b", re.S)


#: Called as ``observer(path, data)`` for every file :func:`read_file` looks
#: up (``data`` None: not there): the check cache (:mod:`glslx.cache`)
#: records what a result depends on.
READ_OBSERVERS: list = []


def read_file(path: str) -> bytes | None:
    """The bytes of ``path``, or None when it is not a readable file."""
    try:
        with open(path, "rb") as handle:
            data = handle.read(MAX_FILE_BYTES + 1)
    except OSError:
        data = None
    for observe in READ_OBSERVERS:
        observe(path, data)
    return data


class Includes:
    """The ``#include`` and prelude state of one preprocessor run."""

    def __init__(self, pp, dirs: tuple[str, ...], preludes: tuple[tuple[str, str], ...], read=None):
        self.pp = pp
        self.dirs = dirs
        self.pending = list(preludes)
        self.read = read or read_file
        self.stack: list[tuple[str, str]] = [(pp.source.path, _key(pp.source.path))]
        self.total = 0
        self.next_base = len(pp.source.text) + 1

    # -- preludes -------------------------------------------------------------

    def preludes_before_source(self) -> None:
        if self.pending and not _VERSION_FIRST.match(self.pp.text):
            self._preludes()

    def preludes_after_version(self) -> None:
        if self.pending:
            self._preludes()

    def _preludes(self) -> None:
        pending, self.pending = self.pending, []
        for name, text in pending:
            self.process(name, text, None, "prelude", _key(name))

    # -- #include --------------------------------------------------------------

    def enabled(self) -> bool:
        state = False
        for directive in self.pp.extensions:
            if directive.name in INCLUDE_EXTENSIONS or directive.name == "all":
                state = directive.behavior != "disable" if directive.name != "all" else state and directive.behavior != "disable"
        return state

    def not_enabled(self, span: Span) -> None:
        """P083.  With include directories given (``-I``, ``include-dirs``)
        the behaviour is the same, as glslangValidator's with ``-I``: the
        directories say where to look, the extension makes ``#include`` a
        directive; the message then says so and shows the line to add."""
        pp = self.pp
        line = "#extension GL_GOOGLE_include_directive : require"
        if not self.dirs:
            pp.error("P083", span, "#include needs `#extension GL_GOOGLE_include_directive : require`",
                     help="enable GL_GOOGLE_include_directive (or GL_ARB_shading_language_include) before the first "
                          "#include; drivers reject #include without it")
            return
        where = "after `#version`" if pp.version_span is not None else "at the top of the file"
        pp.error("P083", span,
                 f"#include needs `{line}`, also with include directories given (-I, include-dirs)",
                 help=f"add the line `{line}` {where}, before the first #include: include directories only say "
                      "where to look, and the directive is required, as glslangValidator requires it with -I; "
                      "for an engine that resolves #include itself, check the text it expands")

    def directive(self, hash_pos: int, line_end: int, span: Span) -> None:
        pp = self.pp
        match = _INCLUDE.match(pp.text, hash_pos, line_end)
        if match is None or match.end() != line_end:
            pp.error("P085", span, "malformed #include directive",
                     help='write `#include "file"` (next to this file, then -I directories) or `#include <file>`')
            return
        if not self.enabled():
            self.not_enabled(span)
            return
        name = match.group(1) if match.group(1) is not None else match.group(2)
        angle = match.group(1) is None
        if not name:
            pp.error("P085", span, "#include names no file", help='write `#include "file"`')
            return
        if len(self.stack) > MAX_INCLUDE_DEPTH:
            pp.error("P084", span, f"includes nest deeper than {MAX_INCLUDE_DEPTH}",
                     help="an include guard (`#ifndef NAME` / `#define NAME` ... `#endif`) stops repeated inclusion")
            return
        including = self.stack[-1][0]
        here = [] if angle else [os.path.dirname(including)]
        searched = here + list(self.dirs)
        found = None
        for directory in searched:
            path = os.path.normpath(os.path.join(directory, name)) if not os.path.isabs(name) else name
            data = self.read(path)
            if data is not None:
                found = (path, data)
                break
        if found is None:
            where = ", ".join(d or "." for d in searched) if searched else "no include directory (pass -I DIR)"
            pp.error("P081", span, f"cannot find included file `{name}`",
                     help=f"searched {where}; add its directory with -I DIR or `include-dirs` in the configuration")
            return
        path, data = found
        key = _key(path)
        chain = [shown for shown, k in self.stack]
        if any(k == key for _, k in self.stack):
            pp.error("P082", span, f"include cycle: {' -> '.join(chain + [path])}",
                     help="guard the file (`#ifndef NAME` / `#define NAME` ... `#endif`) or remove the #include")
            return
        if len(data) > MAX_FILE_BYTES or b"\0" in data:
            what = "larger than 4 MiB" if len(data) > MAX_FILE_BYTES else "binary data (it contains a NUL byte)"
            pp.error("P086", span, f"included file `{path}` is {what}", help="include GLSL source text only")
            return
        self.total += len(data)
        if self.total > MAX_INCLUDED_BYTES:
            pp.error("P084", span, f"includes read more than {MAX_INCLUDED_BYTES:,} bytes",
                     help="guard included files against repeated inclusion")
            return
        self.process(path, data.decode("utf-8", errors="surrogateescape"), span, "include", key)

    # -- reading a text in ---------------------------------------------------

    def process(self, path: str, text: str, directive: Span | None, kind: str, key: str) -> None:
        """Preprocess ``text`` in place of the current directive."""
        pp = self.pp
        inner = SourceFile(path, text, including=pp.source)
        base = self.next_base
        self.next_base += len(text) + 1
        pp.source.regions.append(Region(base, inner, directive, kind))
        saved = (pp.splicer, pp.text, pp.copy_from, pp.cut_index, pp.base, pp.ctx)
        pp.splicer = Splicer(text)
        pp.text = pp.splicer.text
        pp.copy_from = pp.cut_index = 0
        pp.base = base
        pp.ctx = (pp.splicer, base)
        groups = pp.conditionals.groups
        depth = len(groups)
        self.stack.append((path, key))
        pp.emit("\n")
        try:
            pp.scan()
            pp.flush(len(pp.text))
            if len(groups) > depth:
                # GL_GOOGLE_include_directive: an included file is a whole
                # group of lines; its conditionals end with it.
                for group in groups[depth:][:20]:
                    pp.error("P030", group.span, "unterminated conditional: #if without #endif in an included file",
                             help="add the missing #endif to the included file")
                pp.conditionals.active = groups[depth].parent_active
                del groups[depth:]
        finally:
            self.stack.pop()
            pp.splicer, pp.text, pp.copy_from, pp.cut_index, pp.base, pp.ctx = saved
        pp.emit("\n")


_INCLUDE_LINE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*(?:"([^"\n]*)"|<([^>\n]*)>)[^\n]*$', re.M)
_INCLUDE_EXTENSION_LINE = re.compile(
    r"^[ \t]*#[ \t]*extension[ \t]+(?:GL_GOOGLE_include_directive|GL_ARB_shading_language_include)\b[^\n]*$", re.M)


def expand_includes(text: str, path: str, dirs: tuple[str, ...] = (), read=None) -> str:
    """``text`` with every ``#include`` line replaced by the file's text,
    recursively, and the include extension lines removed: what an engine
    hands a driver that has no ``#include`` (the GL back end does this with
    a translation).  Lookup as in :class:`Includes`; an unresolved line is
    kept (the driver reports it); nesting stops at
    :data:`MAX_INCLUDE_DEPTH`.  Conditionals (include guards) are left to the
    driver's preprocessor."""
    read = read or read_file

    def expand(body: str, including: str, depth: int) -> str:
        def replace(match) -> str:
            name = match.group(1) if match.group(1) is not None else match.group(2)
            searched = ([] if match.group(1) is None else [os.path.dirname(including)]) + list(dirs)
            for directory in searched:
                candidate = os.path.normpath(os.path.join(directory, name))
                data = read(candidate)
                if data is not None and depth < MAX_INCLUDE_DEPTH:
                    inner = data.decode("utf-8", errors="surrogateescape")
                    return expand(_INCLUDE_EXTENSION_LINE.sub("", inner), candidate, depth + 1).rstrip("\n")
            return match.group(0)

        return _INCLUDE_LINE.sub(replace, body)

    if not _INCLUDE_LINE.search(text):
        return text
    return expand(_INCLUDE_EXTENSION_LINE.sub("", text), path, 0)


def _key(path: str) -> str:
    """What makes two paths the same file (for cycles)."""
    try:
        return os.path.realpath(path)
    except (OSError, ValueError):
        return path


__all__ = ["CODES", "INCLUDE_EXTENSIONS", "Includes", "expand_includes", "read_file"]
