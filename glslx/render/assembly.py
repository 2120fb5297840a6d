"""Primitive assembly, which both back ends share (OpenGL 2.1 §2.6.1).

``TRIANGLES`` takes vertices 3i..3i+2; ``TRIANGLE_STRIP`` "vertices i,
i+1, i+2 (in that order) for even i, i+1, i, i+2 for odd i";
``TRIANGLE_FAN`` 0, i+1, i+2; ``QUADS`` split in two.  The provoking vertex
of each triangle is the one §2.14.7 flat shading takes the colour of (the
last; for ``POLYGON`` the first).  The interpreter rasterises these
triangles; the GL back end draws the modes core GL removed (quads,
polygons) as these triangles.
"""

from __future__ import annotations

import numpy as np


def assemble(mode: str, count: int) -> list[tuple[tuple[int, int, int], int]]:
    """(triangle vertex indices, provoking vertex) of a draw of ``count`` vertices."""
    tris = []
    if mode == "GL_TRIANGLES":
        for i in range(0, count - 2, 3):
            tris.append(((i, i + 1, i + 2), i + 2))
    elif mode == "GL_TRIANGLE_STRIP":
        for i in range(count - 2):
            tri = (i, i + 1, i + 2) if i % 2 == 0 else (i + 1, i, i + 2)
            tris.append((tri, i + 2))
    elif mode in ("GL_TRIANGLE_FAN", "GL_POLYGON"):
        for i in range(1, count - 1):
            tris.append(((0, i, i + 1), i + 1 if mode == "GL_TRIANGLE_FAN" else 0))
    elif mode == "GL_QUADS":
        for i in range(0, count - 3, 4):
            tris.append(((i, i + 1, i + 2), i + 3))
            tris.append(((i, i + 2, i + 3), i + 3))
    else:
        raise NotImplementedError(f"primitive mode {mode}")
    return tris


def assemble_arrays(mode: str, count: int) -> tuple[np.ndarray, np.ndarray]:
    """:func:`assemble` as arrays: (T, 3) corner indices and (T,) provoking vertices."""
    if mode == "GL_TRIANGLES":
        t = max((count - 2 + 2) // 3, 0) if count >= 3 else 0
        base = np.arange(t) * 3
        return base[:, None] + np.arange(3)[None, :], base + 2
    tris = assemble(mode, count)
    if not tris:
        return np.zeros((0, 3), np.int64), np.zeros(0, np.int64)
    return np.array([c for c, _ in tris], np.int64), np.array([v for _, v in tris], np.int64)
