"""glslx: check, link, translate and verify legacy GLSL programs.

>>> import glslx
>>> glslx.parse("void main() { gl_Position = ftransform(); }", stage="vertex").has_errors
False
"""

from .about import __version__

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
