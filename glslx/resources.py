"""Files shipped inside the package (the grammar)."""

from __future__ import annotations

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def grammar_path(name: str = "glsl.lark") -> Path:
    """Path of a grammar file: ``glslx/grammar`` in a wheel, ``grammar/`` in a checkout."""
    for candidate in (_PACKAGE / "grammar" / name, _PACKAGE.parent / "grammar" / name):
        if candidate.is_file():
            return candidate
    raise FileNotFoundError(f"grammar file {name} not found next to the glslx package")
