"""The ``glslx`` command's entry point, with glslx's byte code in one file.

A cold ``glslx check`` imports about 120 of glslx's modules, and Python
finds, checks and reads each one's byte code on its own (a directory lookup,
a ``stat``, an ``open`` and a read per module): about a tenth of the
command's start-up.  :func:`main` (the console script and ``python -m
glslx``) serves those modules from one *bundle* instead: the byte code
Python compiled for each of them (its ``__pycache__`` file), kept in
``glslx/__pycache__/startup.<cache tag>.bundle`` with the size and
modification time of its source.  Like Python's own byte-code cache:

* a module is served from the bundle only while its source has the size and
  modification time recorded there (otherwise Python imports it as usual);
  a module that is not in the bundle is imported as usual too;
* the bundle is written (atomically: a temporary file renamed over it) at
  the end of a command that imported a glslx module it could not serve,
  from ``__pycache__`` files that match their sources, and only where byte
  code may be written (not under ``PYTHONDONTWRITEBYTECODE`` or ``-B``, nor
  with ``PYTHONPYCACHEPREFIX`` set); a directory that cannot be written
  just means the usual imports;
* a bundle of another Python (its magic number), or one that cannot be
  read, is ignored and rewritten.

Modules keep their usual attributes (``__file__``, ``__cached__``, a
:class:`~importlib.machinery.SourceFileLoader` as ``__loader__``), so
tracebacks, :mod:`importlib.resources` and reloading behave as they do
without the bundle.  Nothing else imports through it: the library
(``import glslx``) and the tests use Python's import system alone, and so
does an install with the optional compiled modules (:mod:`glslx.native`).
"""

from __future__ import annotations

import marshal
import mmap
import os
import sys

# What importlib.util re-exports, from where it takes them (importlib.util
# would import contextlib, which the check path otherwise never needs).
from importlib._bootstrap_external import MAGIC_NUMBER, cache_from_source, spec_from_file_location
from importlib.machinery import SourceFileLoader
from stat import S_ISREG

_PACKAGE = os.path.dirname(os.path.abspath(__file__))
#: Bumped when the layout of the file changes: the length of the index
#: (8 bytes, little-endian), the index (marshalled: the magic number, this
#: format, name -> (source, is package, source mtime_ns, source size,
#: offset, length) and, for the generated methods' entries of
#: :mod:`glslx.codecache`, path -> (offset, length)), then the modules' byte
#: code and those entries, one after another.
_FORMAT = 3


def bundle_path() -> str | None:
    """Where this Python's bundle lies (None: byte code is not cached here)."""
    tag = sys.implementation.cache_tag
    if tag is None or sys.pycache_prefix is not None:
        return None
    optimized = f".opt-{sys.flags.optimize}" if sys.flags.optimize else ""
    return os.path.join(_PACKAGE, "__pycache__", f"startup.{tag}{optimized}.bundle")


class _Loader(SourceFileLoader):
    """Python's loader of a source module, whose byte code comes from the
    bundle while the source is the one it was compiled from."""

    def __init__(self, fullname: str, path: str, entry: tuple, finder: BundleFinder, fresh: bool):
        super().__init__(fullname, path)
        self._entry = entry
        self._finder = finder
        #: whether the source has the size and modification time the entry was compiled from
        self._fresh = fresh

    def get_code(self, fullname):
        if self._fresh:
            try:
                code = marshal.loads(self._entry[4])
            except (EOFError, ValueError, TypeError):
                code = None
            if code is not None:
                self._finder.served.add(fullname)
                return code
        return super().get_code(fullname)


class BundleFinder:
    """A :data:`sys.meta_path` finder for the modules of one bundle."""

    def __init__(self, entries: dict, generated: dict | None = None):
        self.entries = entries
        #: the entries of :mod:`glslx.codecache` (path -> bytes) the bundle holds
        self.generated = generated or {}
        #: the modules whose byte code came from the bundle
        self.served: set[str] = set()
        #: the modules imported before the finder was installed (this one's package)
        self.preloaded = frozenset(sys.modules)

    def find_spec(self, fullname, path=None, target=None):
        entry = self.entries.get(fullname)
        if entry is None:
            return None
        origin, package, mtime_ns, size = entry[:4]
        try:  # one stat a module: whether the source is there, and whether it changed
            stat = os.stat(origin)
        except OSError:
            return None
        if not S_ISREG(stat.st_mode):
            return None
        fresh = (stat.st_mtime_ns, stat.st_size) == (mtime_ns, size)
        return spec_from_file_location(fullname, origin, loader=_Loader(fullname, origin, entry, self, fresh),
                                       submodule_search_locations=[os.path.dirname(origin)] if package else None)


def read_bundle(path: str | None) -> tuple[dict, dict]:
    """The module entries and the generated methods' entries of the bundle
    at ``path`` (empty: none, unreadable, or another Python's)."""
    if path is None:
        return {}, {}
    try:
        with open(path, "rb") as handle:
            # Mapped, not read: only the pages of the modules imported are
            # touched (the bundle is replaced by renaming, never rewritten in place).
            content = memoryview(mmap.mmap(handle.fileno(), 0, access=mmap.ACCESS_READ))
        length = int.from_bytes(content[:8], "little")
        header = marshal.loads(content[8:8 + length])
        if not (isinstance(header, tuple) and len(header) == 4 and header[0] == MAGIC_NUMBER
                and header[1] == _FORMAT and isinstance(header[2], dict) and isinstance(header[3], dict)):
            return {}, {}
        blob = content[8 + length:]

        def part(offset: int, count: int):
            if offset < 0 or count < 0 or offset + count > len(blob):
                raise ValueError("an entry past the end of the bundle")
            return blob[offset:offset + count]  # a slice of the file's bytes, unmarshalled when used

        entries = {name: (origin, package, mtime_ns, size, part(offset, count))
                   for name, (origin, package, mtime_ns, size, offset, count) in header[2].items()}
        generated = {path: part(offset, count) for path, (offset, count) in header[3].items()}
        return entries, generated
    except (OSError, EOFError, ValueError, TypeError):
        return {}, {}


def install() -> BundleFinder | None:
    """Put the finder of this Python's bundle first on :data:`sys.meta_path`
    (None where the optional compiled modules are installed: those must be
    imported, not the sources' byte code)."""
    if os.path.exists(os.path.join(_PACKAGE, "_native_build.json")):
        return None
    finder = BundleFinder(*read_bundle(bundle_path()))
    sys.meta_path.insert(0, finder)
    from . import codecache

    codecache.PRELOADED = finder.generated
    return finder


def _glslx_sources() -> list[tuple[str, str, bool]]:
    """``(name, source path, is package)`` of the glslx modules imported
    from source (Python's loader or the bundle's)."""
    found = []
    for name, module in list(sys.modules.items()):
        if name != "glslx" and not name.startswith("glslx."):
            continue
        spec = getattr(module, "__spec__", None)
        origin = getattr(spec, "origin", None)
        if isinstance(getattr(spec, "loader", None), SourceFileLoader) and origin and origin.endswith(".py"):
            found.append((name, origin, spec.submodule_search_locations is not None))
    return found


def _entry_from_pycache(origin: str, package: bool) -> tuple | None:
    """A bundle entry from the module's ``__pycache__`` file, when that is
    this Python's, checked by timestamp and compiled from the source as it
    is now."""
    try:
        stat = os.stat(origin)
        with open(cache_from_source(origin), "rb") as handle:
            data = handle.read()
    except (OSError, ValueError, NotImplementedError):
        return None
    if (len(data) < 16 or data[:4] != MAGIC_NUMBER or int.from_bytes(data[4:8], "little") != 0
            or int.from_bytes(data[8:12], "little") != int(stat.st_mtime) & 0xFFFFFFFF
            or int.from_bytes(data[12:16], "little") != stat.st_size & 0xFFFFFFFF):
        return None
    return (origin, package, stat.st_mtime_ns, stat.st_size, data[16:])


def _still_fresh(entry: tuple) -> bool:
    try:
        stat = os.stat(entry[0])
    except OSError:
        return False
    return (stat.st_mtime_ns, stat.st_size) == (entry[2], entry[3])


def save(finder: BundleFinder | None) -> bool:
    """Rewrite the bundle when this run imported a glslx module it did not
    serve: the modules it served, the ones imported as usual, and the other
    entries whose sources did not change.  Whether it was written."""
    if finder is None or sys.dont_write_bytecode:
        return False
    from . import codecache

    path = bundle_path()
    modules = [module for module in _glslx_sources() if module[0] not in finder.preloaded]
    if path is None or (all(name in finder.served for name, _, _ in modules)
                        and codecache.SEEN.keys() <= finder.generated.keys()):
        return False
    entries = {name: entry for name, entry in finder.entries.items() if _still_fresh(entry)}
    for name, origin, package in modules:
        if name not in finder.served:
            entry = _entry_from_pycache(origin, package)
            if entry is None:
                entries.pop(name, None)
            else:
                entries[name] = entry
    # The generated methods' entries used now, and those of other runs that
    # are still on disk (each is checked against its text when used).
    generated = {entry_path: data for entry_path, data in finder.generated.items() if os.path.exists(entry_path)}
    generated.update(codecache.SEEN)
    index, generated_index, parts, offset = {}, {}, [], 0
    for name, (origin, package, mtime_ns, size, data) in entries.items():
        index[name] = (origin, package, mtime_ns, size, offset, len(data))
        parts.append(data)
        offset += len(data)
    for entry_path, data in generated.items():
        generated_index[entry_path] = (offset, len(data))
        parts.append(data)
        offset += len(data)
    header = marshal.dumps((MAGIC_NUMBER, _FORMAT, index, generated_index))
    from .cache import write_bytes_atomically

    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        write_bytes_atomically(path, b"".join([len(header).to_bytes(8, "little"), header, *parts]))
    except OSError:
        return False
    return True


def main() -> int:
    """``glslx`` as a command: :func:`glslx.cli.main` with the bundle."""
    finder = install()
    try:
        from .cli import main as cli_main

        return cli_main()
    finally:
        if finder is not None and finder in sys.meta_path:
            sys.meta_path.remove(finder)
            save(finder)
