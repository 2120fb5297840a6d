"""The results cache of ``glslx check``, kept as ruff keeps its own.

A warm re-run over unchanged files reads its reports from the cache instead
of running the front end, the rules and the linker again.  What is cached is
the report of one *unit* (:mod:`glslx.jobs`: the given files of one
directory, or of the configured programs that join directories), under a key
made of everything the reports depend on:

* glslx's version and the files of the installed package (size and
  modification time: an edited checkout never reads stale results), the
  Python version, the current directory;
* the options of the run that change what is reported (``--select``,
  ``--ignore``, ``--per-file-ignores``, ``--no-link``, ``--program``,
  ``--config``, ``--isolated``);
* for every given file: its path as given, its stage, a digest of its
  content, its configuration (the whole parsed ``glslx.toml`` /
  ``[tool.glslx]``) and its source options (``-D``, ``-U``, ``-I``,
  ``--prelude`` with the prelude's text, ``--default-version``);
* the partner files the linker may read from disk: every shader file of the
  unit's directories with the stem of a given file, and every file of a
  configured program (digest, or missing);
* the files ``#include`` looked up while the unit was checked (digest, or
  missing), recorded in the entry and compared on every read, so an include
  that changes, appears earlier on the search path or goes away is a miss.

Layout (as ruff's ``.ruff_cache``): ``.glslx_cache/<version>/<key>``, with a
``.gitignore`` of ``*`` and a ``CACHEDIR.TAG`` in ``.glslx_cache`` so neither
git nor backup tools take it.  ``.glslx_cache`` lies in the directory of the
current directory's configuration file (else the current directory);
``cache-dir`` in the configuration, ``--cache-dir`` or ``GLSLX_CACHE_DIR``
move it, ``--no-cache`` or ``GLSLX_NO_CACHE=1`` turn it off, ``glslx clean``
removes it.

Safe against concurrent runs and corruption: an entry is written to a
temporary file beside it and renamed over it (atomic on POSIX and Windows),
and an entry that cannot be read back (truncated, foreign, from another
format) is a miss that the run rewrites.  Entries are read with a pickle
loader that builds only glslx's own report classes, so a planted entry cannot
run code.
"""

from __future__ import annotations

import os
import sys

from .about import __version__

try:  # the BLAKE2 module alone: hashlib would load OpenSSL, a cost at every start
    from _blake2 import blake2b as _blake2b
except ImportError:  # pragma: no cover - a Python built without it
    from hashlib import blake2b as _blake2b

CACHE_DIR_NAME = ".glslx_cache"
#: Changes when the entry layout changes.
FORMAT = 1
_MAGIC = b"glslx-cache\n"
_TAG = ("Signature: 8a477f597d28d172789f06886806bc55\n"
        "# This file is a cache directory tag created by glslx.\n"
        "# For information about cache directory tags see https://bford.info/cachedir/\n")


def digest(data: bytes | None) -> str | None:
    return None if data is None else _blake2b(data, digest_size=16).hexdigest()


def read_bytes(path: str) -> bytes | None:
    try:
        with open(path, "rb") as handle:
            return handle.read()
    except OSError:
        return None


_CODE_FINGERPRINT: str | None = None


def code_fingerprint() -> str:
    """glslx's version and the size and modification time of every file of
    the package (an editable install edited since the last run misses)."""
    global _CODE_FINGERPRINT
    if _CODE_FINGERPRINT is None:
        root = os.path.dirname(os.path.abspath(__file__))
        items = []
        stack = [root]
        while stack:
            directory = stack.pop()
            try:
                entries = list(os.scandir(directory))
            except OSError:
                continue
            for entry in entries:
                if entry.is_dir(follow_symlinks=False):
                    if entry.name != "__pycache__":
                        stack.append(entry.path)
                elif not entry.name.endswith((".pyc", ".pyo")):
                    stat = entry.stat()
                    items.append(f"{entry.path[len(root):]}:{stat.st_size}:{stat.st_mtime_ns}")
        items.sort()
        text = "\n".join([__version__, sys.version, *items])
        _CODE_FINGERPRINT = _blake2b(text.encode("utf-8", "surrogateescape"), digest_size=16).hexdigest()
    return _CODE_FINGERPRINT


def disabled_by_environment() -> bool:
    return os.environ.get("GLSLX_NO_CACHE", "") not in ("", "0", "false", "False")


def cache_directory(cli_value: str | None, global_config) -> str:
    """Where the cache lies: ``--cache-dir``, ``GLSLX_CACHE_DIR``, the
    configuration's ``cache-dir`` (relative to its file), else
    ``.glslx_cache`` beside the configuration file or in the current directory."""
    if cli_value:
        return cli_value
    env = os.environ.get("GLSLX_CACHE_DIR")
    if env:
        return env
    base = global_config.directory if global_config is not None and global_config.path else os.curdir
    configured = getattr(global_config, "cache_dir", None)
    if configured:
        return os.path.normpath(os.path.join(base, configured))
    return os.path.normpath(os.path.join(base, CACHE_DIR_NAME))


_ALLOWED_BUILTINS = frozenset({"list", "tuple", "dict", "set", "frozenset", "object"})


def _load(data: bytes):
    """Unpickle ``data`` building glslx's classes and plain containers only."""
    import io
    import pickle

    class Loader(pickle.Unpickler):
        def find_class(self, module, name):
            if module == "glslx" or module.startswith("glslx."):
                return super().find_class(module, name)
            if module == "builtins" and name in _ALLOWED_BUILTINS:
                return super().find_class(module, name)
            raise pickle.UnpicklingError(f"{module}.{name} is not allowed in a cache entry")

    return Loader(io.BytesIO(data)).load()


class Cache:
    """One cache directory's entries of this glslx."""

    def __init__(self, root: str):
        self.root = root
        self.directory = os.path.join(root, f"{__version__}-{FORMAT}")
        self._ready = False

    def _prepare(self) -> bool:
        if self._ready:
            return True
        try:
            os.makedirs(self.directory, exist_ok=True)
            for name, text in ((".gitignore", "# Created by glslx: the cache is not source.\n*\n"),
                               ("CACHEDIR.TAG", _TAG)):
                path = os.path.join(self.root, name)
                if not os.path.exists(path):
                    write_bytes_atomically(path, text.encode())
        except OSError:
            return False
        self._ready = True
        return True

    def _path(self, key: str) -> str:
        return os.path.join(self.directory, key)

    def get(self, key: str):
        """The value stored under ``key`` whose recorded dependencies are
        unchanged, or None (absent, broken, or stale)."""
        data = read_bytes(self._path(key))
        if data is None or not data.startswith(_MAGIC):
            return None
        try:
            entry = _load(data[len(_MAGIC):])
            if not isinstance(entry, dict) or entry.get("key") != key:
                return None
            for path, expected in entry["depends"]:
                if digest(read_bytes(path)) != expected:
                    return None
            return entry["value"]
        except Exception:  # a broken entry is a miss; the run rewrites it
            return None

    def put(self, key: str, value, depends) -> None:
        """Store ``value``, valid while each ``(path, digest)`` of ``depends`` holds."""
        import pickle

        if not self._prepare():
            return
        try:
            data = _MAGIC + pickle.dumps({"key": key, "value": value, "depends": sorted(set(depends), key=str)},
                                         protocol=pickle.HIGHEST_PROTOCOL)
            write_bytes_atomically(self._path(key), data)
        except (OSError, pickle.PicklingError, RecursionError, TypeError):
            pass  # a cache that cannot be written costs time, never results


def write_bytes_atomically(path: str, data: bytes) -> None:
    """Write ``data`` to a new file beside ``path`` and rename it over
    ``path``: a reader sees the old content or the new one, never a part
    (the results cache, the generated methods' byte code and the start-up
    bundle are written so).  Raises :class:`OSError` when it cannot."""
    temporary = f"{path}.tmp-{os.getpid()}-{os.urandom(4).hex()}"
    descriptor = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)  # the umask applies
    try:
        with os.fdopen(descriptor, "wb") as out:
            out.write(data)
        os.replace(temporary, path)
    except BaseException:
        try:
            os.unlink(temporary)
        except OSError:
            pass
        raise


def key_of(parts) -> str:
    """A digest of ``parts`` (strings, numbers, None, nested tuples and lists)."""
    return _blake2b(repr(parts).encode("utf-8", "surrogateescape"), digest_size=20).hexdigest()


def clean(paths: list[str]) -> list[str]:
    """Remove the cache directories ``paths`` (those that are glslx caches:
    they hold the ``CACHEDIR.TAG`` glslx writes); the ones removed."""
    import shutil

    removed = []
    for path in paths:
        tag = read_bytes(os.path.join(path, "CACHEDIR.TAG"))
        if tag is None or b"glslx" not in tag:
            continue
        shutil.rmtree(path, ignore_errors=True)
        removed.append(path)
    return removed
