"""The optional mypyc build: which modules it compiles, and which are compiled now.

``scripts/build-mypyc`` compiles :data:`MODULES` with mypyc into extension
modules beside their sources (Python imports an extension module before
the ``.py`` file of the same name); ``scripts/build-mypyc --clean`` removes
them again.  The pure-Python modules stay the reference: the build changes
speed only, and ``tests/test_native_build.py`` compares the results of the
two on a sample when the compiled modules are present.
"""

from __future__ import annotations

import importlib
import importlib.util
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
        source = Path(__file__).resolve().parent.parent.joinpath(*name.split(".")).with_suffix(".py")
        return importlib.util.spec_from_file_location(name, source)


def use_sources() -> None:
    """From now on, import :data:`MODULES` from their sources even where the
    compiled build is present (the reference side of the comparisons; call
    it before any of them is imported)."""
    loaded = [name for name in MODULES if name in sys.modules]
    if loaded:
        raise RuntimeError(f"use_sources() after {loaded[0]} was imported")
    if _Sources not in sys.meta_path:
        sys.meta_path.insert(0, _Sources)
