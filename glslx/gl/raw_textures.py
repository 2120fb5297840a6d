"""Texture targets moderngl has no object for, made with the GL API itself.

moderngl creates 2D, 3D, cube and 2D-array colour textures only; the
extension suites need rectangle textures (ARB_texture_rectangle, core in
OpenGL 3.1: ``TEXTURE_RECTANGLE``), 1D and 2D array textures
(EXT_texture_array, core in OpenGL 3.0: ``TEXTURE_1D_ARRAY``,
``TEXTURE_2D_ARRAY``) and depth textures of those kinds for the shadow
lookups.  This module makes them through the driver's own entry points
(``libOpenGL``, the dispatch library that forwards to the context current
on this thread, which moderngl's EGL context is) and returns objects with
the two methods the renderer uses, ``use(location)`` and ``release()``.
"""

from __future__ import annotations

import ctypes
import ctypes.util
from functools import lru_cache

import numpy as np

TEXTURE_2D_ARRAY, TEXTURE_1D_ARRAY, TEXTURE_RECTANGLE = 0x8C1A, 0x8C18, 0x84F5
TARGETS = {"2DRect": TEXTURE_RECTANGLE, "1DArray": TEXTURE_1D_ARRAY, "2DArray": TEXTURE_2D_ARRAY}
_TEXTURE0 = 0x84C0
_MIN_FILTER, _MAG_FILTER = 0x2801, 0x2800
_WRAP = (0x2802, 0x2803, 0x8072)  # S, T, R
_COMPARE_MODE, _COMPARE_FUNC, _COMPARE_REF_TO_TEXTURE = 0x884C, 0x884D, 0x884E
_RGBA, _RGBA8, _FLOAT, _UNSIGNED_BYTE = 0x1908, 0x8058, 0x1406, 0x1401
_DEPTH_COMPONENT, _DEPTH_COMPONENT32F = 0x1902, 0x8CAC
_WRAPS = {"repeat": 0x2901, "clamp_to_edge": 0x812F, "clamp_to_border": 0x812D, "clamp": 0x812F,
          "mirrored_repeat": 0x8370}
_FILTERS = {"nearest": 0x2600, "linear": 0x2601, "nearest_mipmap_nearest": 0x2700,
            "linear_mipmap_nearest": 0x2701, "nearest_mipmap_linear": 0x2702, "linear_mipmap_linear": 0x2703}
_FUNCS = {"never": 0x0200, "less": 0x0201, "equal": 0x0202, "lequal": 0x0203, "greater": 0x0204,
          "notequal": 0x0205, "gequal": 0x0206, "always": 0x0207}


@lru_cache(maxsize=1)
def _gl():
    name = ctypes.util.find_library("OpenGL") or "libOpenGL.so.0"
    lib = ctypes.CDLL(name)
    u, i, p = ctypes.c_uint, ctypes.c_int, ctypes.c_void_p
    for fn, args in {
        "glGenTextures": (i, ctypes.POINTER(u)), "glDeleteTextures": (i, ctypes.POINTER(u)),
        "glBindTexture": (u, u), "glActiveTexture": (u,), "glTexParameteri": (u, u, i),
        "glTexImage2D": (u, i, i, i, i, i, u, u, p), "glTexImage3D": (u, i, i, i, i, i, i, u, u, p),
        "glPixelStorei": (u, i),
    }.items():
        getattr(lib, fn).argtypes = args
        getattr(lib, fn).restype = None
    return lib


class RawTexture:
    """A GL texture object of ``target`` (see :data:`TARGETS`)."""

    def __init__(self, target: int, name: int):
        self.target, self.name = target, name

    def use(self, location: int = 0) -> None:
        gl = _gl()
        gl.glActiveTexture(_TEXTURE0 + location)
        gl.glBindTexture(self.target, self.name)

    def release(self) -> None:
        if self.name:
            _gl().glDeleteTextures(1, ctypes.byref(ctypes.c_uint(self.name)))
            self.name = 0


def upload(tex) -> RawTexture:
    """A GL texture for an interpreter texture of target 2DRect, 1DArray or
    2DArray (levels of shape (layers, height, width, 4)); a ``compare``
    texture is 32-bit float depth with COMPARE_REF_TO_TEXTURE."""
    gl = _gl()
    target = TARGETS[tex.target]
    name = ctypes.c_uint(0)
    gl.glGenTextures(1, ctypes.byref(name))
    gl.glActiveTexture(_TEXTURE0 + 31)
    gl.glBindTexture(target, name.value)
    gl.glPixelStorei(0x0CF5, 1)  # UNPACK_ALIGNMENT
    for level, image in enumerate(tex.levels):
        image = np.asarray(image, np.float64)
        layers, h, w = image.shape[:3]
        if tex.compare:
            data = np.ascontiguousarray(image[..., 0], np.float32)
            internal, fmt, kind = _DEPTH_COMPONENT32F, _DEPTH_COMPONENT, _FLOAT
        else:
            data = np.ascontiguousarray(np.round(np.clip(image, 0, 1) * 255), np.uint8)
            internal, fmt, kind = _RGBA8, _RGBA, _UNSIGNED_BYTE
        pointer = data.ctypes.data_as(ctypes.c_void_p)
        if target == TEXTURE_2D_ARRAY:
            gl.glTexImage3D(target, level, internal, w, h, layers, 0, fmt, kind, pointer)
        elif target == TEXTURE_1D_ARRAY:  # width x layers
            gl.glTexImage2D(target, level, internal, w, layers, 0, fmt, kind, pointer)
        else:
            gl.glTexImage2D(target, level, internal, w, h, 0, fmt, kind, pointer)
    gl.glTexParameteri(target, _MIN_FILTER, _FILTERS.get(tex.min_filter, 0x2601))
    gl.glTexParameteri(target, _MAG_FILTER, _FILTERS.get(tex.mag_filter, 0x2601))
    for axis, wrap in zip(_WRAP, tex.wrap):
        gl.glTexParameteri(target, axis, _WRAPS.get(wrap, 0x812F))
    if tex.compare:
        gl.glTexParameteri(target, _COMPARE_MODE, _COMPARE_REF_TO_TEXTURE)
        gl.glTexParameteri(target, _COMPARE_FUNC, _FUNCS.get(tex.compare_func, 0x0203))
    gl.glBindTexture(target, 0)
    return RawTexture(target, name.value)
