"""Files shipped inside the package (the grammar).

``os.path`` rather than ``pathlib``: importing pathlib costs the hook a
noticeable part of its start-up.
"""

from __future__ import annotations

import os

_PACKAGE = os.path.dirname(os.path.abspath(__file__))


def grammar_path(name: str = "glsl.lark") -> str:
    """Path of a grammar file: ``glslx/grammar`` in a wheel, ``grammar/`` in a checkout."""
    for candidate in (
        os.path.join(_PACKAGE, "grammar", name),
        os.path.join(os.path.dirname(_PACKAGE), "grammar", name),
    ):
        if os.path.isfile(candidate):
            return candidate
    raise FileNotFoundError(f"grammar file {name} not found next to the glslx package")


def grammar_bytes(name: str = "glsl.lark") -> bytes:
    """The bytes of a grammar file."""
    with open(grammar_path(name), "rb") as handle:
        return handle.read()
