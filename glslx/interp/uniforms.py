"""Uniform values in the interpreter: a part of a uniform named by its path
(:func:`glslx.render.uniforms.uniform_path`) set from numbers, as
``glUniform*v`` does (GLSL 1.10 §4.3.5; GL 2.0 §2.15.3)."""

from __future__ import annotations

import numpy as np

from ..render.uniforms import uniform_path
from ..types import ArrayType, StructType
from . import values as V


def set_path(value, t, path, numbers):
    """``value`` (1 invocation) with the part named by ``path`` set from ``numbers``."""
    if not path:
        if isinstance(t, ArrayType):
            # Consecutive elements from one command.
            size = t.element.components or 1
            for i in range(min(t.size or 0, max(len(numbers) // size, 1))):
                value = set_path(value, t, [i], numbers[i * size:(i + 1) * size])
            return value
        if isinstance(t, StructType):
            return value
        dtype = value.dtype
        if t.is_sampler:
            return np.array([int(numbers[0])], np.int32)
        n = t.components
        data = np.asarray(numbers[:n] + [0.0] * (n - len(numbers[:n])), float)
        if dtype == np.bool_:
            new = data != 0
        elif dtype.kind in "iu":
            new = data.astype(np.int64).astype(dtype)
        else:
            new = data.astype(dtype)
        return new.reshape((1,) + V.element_shape(t))
    head = path[0]
    if isinstance(head, str) and isinstance(t, StructType):
        new = dict(value)
        new[head] = set_path(value[head], t.field_type(head), path[1:], numbers)
        return new
    if isinstance(head, int) and isinstance(t, ArrayType):
        if head >= (t.size or 0):
            return value
        if isinstance(value, list):
            new = list(value)
            new[head] = set_path(value[head], t.element, path[1:], numbers)
            return new
        new = np.array(value, copy=True)
        elem = set_path(new[:, head], t.element, path[1:], numbers)
        new[:, head] = elem
        if not path[1:]:
            size = t.element.components or 1
            rest = numbers[size:]
            i = head + 1
            while rest and i < (t.size or 0):
                new[:, i] = set_path(new[:, i], t.element, [], rest[:size])
                rest, i = rest[size:], i + 1
        return new
    if isinstance(head, int):  # a matrix column or vector component
        new = np.array(value, copy=True)
        new[:, head] = np.asarray(numbers[:new[:, head].size], new.dtype).reshape(new[:, head].shape)
        return new
    return value


def set_uniforms(program, uniforms: dict) -> None:
    """Set ``uniforms`` (path -> numbers) on an interpreter program
    (:class:`glslx.interp.pipeline.LinkedProgram`); names it does not
    declare are left alone."""
    for name, values in uniforms.items():
        path = uniform_path(name)
        if path[0] in program.uniforms:
            t = program.uniform_types[path[0]]
            program.uniforms[path[0]] = set_path(program.uniforms[path[0]], t, path[1:], list(values))
