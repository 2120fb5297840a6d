"""Uniform paths, which every renderer and the ``uniform`` command share.

A uniform is set by its path in the program's declarations: ``a[2].b``
is the field ``b`` of element 2 of the array ``a`` (GLSL 1.10 §4.3.5:
"Uniforms ... can be ... arrays and structures"; GL 2.0 §2.15.3 names an
active uniform's parts "using the "." and "[]" operators").  Consecutive
numbers fill consecutive array elements from the one named, as
``glUniform*v`` with a count does (:func:`glslx.interp.uniforms.set_path`
writes such a part into the interpreter's value of a uniform).
"""

from __future__ import annotations

import re

import numpy as np

_PATH_PART = re.compile(r"\.?([A-Za-z_]\w*)|\[(\d+)\]")


def uniform_path(name: str) -> list:
    """``a[2].b`` -> ["a", 2, "b"]."""
    return [m.group(1) if m.group(1) else int(m.group(2)) for m in _PATH_PART.finditer(name)]



def same_uniforms(a: dict | None, b: dict | None) -> bool:
    """Whether two sets of uniform values (path -> numbers) are the same
    (a renderer sets them again only when they are not)."""
    if a is None or b is None or a.keys() != b.keys():
        return False
    try:
        return all(np.array_equal(np.asarray(a[k], dtype=float), np.asarray(b[k], dtype=float)) for k in a)
    except (TypeError, ValueError):  # values of another shape: not the same
        return False
