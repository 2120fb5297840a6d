"""Translate legacy GLSL programs (1.10, 1.20, ES 1.00) to modern GLSL.

``glslx.translate(sources, target="330 core")`` (the package is callable)
and ``glslx.translate.translate`` are :func:`glslx.translate.api.translate`.
The API lives in :mod:`glslx.translate.api`; it is loaded on first use so
that ``glslx check`` (which only needs the command-line parser's target
names) does not pay for the translator at start-up.
"""

import sys
import types

__all__ = ["translate", "Translation", "Target", "TARGET_NAMES"]


class _CallableModule(types.ModuleType):
    """``glslx.translate(sources, target=...)`` calls
    :func:`glslx.translate.api.translate`; the package stays a package."""

    def __call__(self, *args, **kwargs):
        from .api import translate

        return translate(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule


def __getattr__(name):
    if name in __all__:
        from . import api

        return getattr(api, name)
    raise AttributeError(f"module 'glslx.translate' has no attribute {name!r}")
