"""Translate legacy GLSL programs (1.10, 1.20, ES 1.00) to modern GLSL.

The API lives in :mod:`glslx.translate.api`; it is loaded on first use so
that ``glslx check`` (which only needs the command-line parser's target
names) does not pay for the translator at start-up.
"""

__all__ = ["translate", "Translation", "Target", "TARGET_NAMES"]


def __getattr__(name):
    if name in __all__:
        from . import api

        return getattr(api, name)
    raise AttributeError(f"module 'glslx.translate' has no attribute {name!r}")
