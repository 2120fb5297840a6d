"""The optional mypyc build: which modules it compiles, and which are compiled now.

``scripts/build-mypyc`` compiles :data:`MODULES` with mypyc into extension
modules beside their sources (Python imports an extension module before
the ``.py`` file of the same name); ``scripts/build-mypyc --clean`` removes
them again.  The pure-Python modules stay the reference: the build changes
speed only, and ``tests/test_native_build.py`` compares the results of the
two on a sample when the compiled modules are present.

An extension module does not see later edits of its source, so a build
older than a checkout's sources would run old code: the build records the
digests of the sources it compiled (``glslx/_native_build.json``), and
:func:`guard_stale_build` (run when ``glslx`` is imported and that record
exists) loads every module of :data:`MODULES` from its source, with a
warning, when one of them changed since.
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
import json
import sys
from importlib.machinery import EXTENSION_SUFFIXES
from pathlib import Path

#: The modules the build compiles: the front end's per-token and per-node work.
MODULES: tuple[str, ...] = (
    "glslx.syntax.lalr_runtime",
    "glslx.syntax.to_ast",
    "glslx.syntax.preprocessed",
    "glslx.ast.visit",
)


def is_compiled(module_name: str) -> bool:
    """True when ``module_name`` was imported from an extension module."""
    module = importlib.import_module(module_name)
    return (getattr(module, "__file__", None) or "").endswith(tuple(EXTENSION_SUFFIXES))


def compiled_modules() -> list[str]:
    """The modules of :data:`MODULES` that run compiled in this process."""
    return [name for name in MODULES if is_compiled(name)]


class _Sources:
    """A meta path finder that loads :data:`MODULES` from their ``.py`` files."""

    @staticmethod
    def find_spec(name: str, path: object = None, target: object = None):
        if name not in MODULES:
            return None
        return importlib.util.spec_from_file_location(name, _source(name))


def use_sources() -> None:
    """From now on, import :data:`MODULES` from their sources even where the
    compiled build is present (the reference side of the comparisons; call
    it before any of them is imported)."""
    loaded = [name for name in MODULES if name in sys.modules]
    if loaded:
        raise RuntimeError(f"use_sources() after {loaded[0]} was imported")
    if _Sources not in sys.meta_path:
        sys.meta_path.insert(0, _Sources)


#: The record of the build, beside this module (written by ``scripts/build-mypyc``).
BUILD_RECORD = "_native_build.json"


def _source(name: str) -> Path:
    return Path(__file__).resolve().parent.parent.joinpath(*name.split(".")).with_suffix(".py")


def source_digests() -> dict[str, str]:
    """The SHA-256 of the source of each module of :data:`MODULES`."""
    return {name: hashlib.sha256(_source(name).read_bytes()).hexdigest() for name in MODULES}


def stale_modules(record: Path) -> list[str]:
    """The modules whose source differs from the one the build recorded (all
    of them when the record cannot be read)."""
    try:
        built = json.loads(record.read_text())
    except (OSError, ValueError):
        return list(MODULES)
    try:
        now = source_digests()
    except OSError:
        return list(MODULES)
    return [name for name in MODULES if not isinstance(built, dict) or built.get(name) != now[name]]


def guard_stale_build(record: Path) -> None:
    """Use the sources (and say so) when the build is older than one of them."""
    stale = stale_modules(record)
    if stale and not any(name in sys.modules for name in MODULES):
        use_sources()
        print(f"glslx: warning: the mypyc build is older than {_source(stale[0]).name} ({stale[0]}); the "
              "sources run instead: rebuild with scripts/build-mypyc, or remove it with --clean",
              file=sys.stderr)
