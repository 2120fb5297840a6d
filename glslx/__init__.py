"""glslx: check, link, translate and verify legacy GLSL programs.

>>> import glslx
>>> glslx.parse("void main() { gl_Position = ftransform(); }", stage="vertex").has_errors
False
"""

import os as _os

from .about import __version__

if _os.path.exists(_os.path.join(_os.path.dirname(__file__), "_native_build.json")):
    # The optional mypyc build is present: never run it older than its sources.
    from .native import BUILD_RECORD as _RECORD
    from .native import guard_stale_build as _guard

    _guard(__import__("pathlib").Path(__file__).with_name(_RECORD))

__all__ = ["parse", "check", "translate", "__version__"]


def __getattr__(name):
    # Imported on first use so `import glslx` stays cheap for the hook.
    if name in ("parse", "check"):
        from . import api

        return getattr(api, name)
    if name == "translate":
        # The callable package: glslx.translate(sources, target="330 core").
        import importlib

        return importlib.import_module(".translate", __name__)
    raise AttributeError(f"module 'glslx' has no attribute {name!r}")
