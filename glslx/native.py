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
from importlib.machinery import EXTENSION_SUFFIXES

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
