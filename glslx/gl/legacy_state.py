"""The values of the legacy built-in uniforms a translation replaced.

The translation's interface manifest (schema ``glslx-interface/1``) lists,
per stage, every uniform standing for legacy state with its new ``name``
and the ``builtin`` it replaces: ``gl_ModelViewMatrix``,
``gl_LightSource[0].diffuse`` (a struct read field by field),
``gl_LightSource[i].diffuse`` (a struct array kept as an array: one entry
per field, ``i`` for every element) or ``gl_TextureMatrix`` (an array, its
``type`` saying how many elements the program reads).

Values come from the interpreter's
:class:`~glslx.render.state.FixedFunctionState`, so both back ends read one
state and one set of derivations (GLSL 1.10 §7.5): "gl_NormalMatrix ... the
transpose of the inverse of the upper leftmost 3x3 of gl_ModelViewMatrix",
the ``Inverse``/``Transpose``/``InverseTranspose`` variants of the
model-view, projection, model-view-projection and texture matrices, the
light and light-model products, fog scale, spot cosine and half vectors.

Matrices are given column-major, as ``glUniformMatrix*fv`` with
``transpose = GL_FALSE`` expects (OpenGL 3.3 §2.11.4).
"""

from __future__ import annotations

import re

import numpy as np

from ..render.state import MAX_LIGHTS, FixedFunctionState

_PART = re.compile(r"\.?([A-Za-z_]\w*)|\[(\d+|i)\]")
_ARRAY_TYPE = re.compile(r"\[(\d+)\]$")


def _path(text: str) -> list:
    return [m.group(1) if m.group(1) else (m.group(2) if m.group(2) == "i" else int(m.group(2)))
            for m in _PART.finditer(text)]


def builtin_value(builtin: str, state: FixedFunctionState) -> np.ndarray | None:
    """The flat float values of legacy uniform ``builtin`` (a name with
    optional ``[n]`` and ``.field``), or None when the state has no such
    built-in."""
    path = _path(builtin)
    value = state.uniform(path[0])
    if value is None:
        return None
    for part in path[1:]:
        if isinstance(part, str):
            value = value[part]
        elif isinstance(value, list):
            value = value[part]
        else:
            value = np.asarray(value)[:, part]
    return np.asarray(value, dtype=np.float64).reshape(-1)


def _elements(entry: dict) -> int:
    match = _ARRAY_TYPE.search(entry.get("type", ""))
    return int(match.group(1)) if match else 0


def manifest_uniforms(manifest: dict, state: FixedFunctionState) -> dict[str, np.ndarray]:
    """New uniform name -> flat values, for every legacy uniform of every
    stage of ``manifest``.  A ``[i]`` entry expands to one name per element
    (``glx_LightSource[0].diffuse`` ... up to gl_MaxLights)."""
    out: dict[str, np.ndarray] = {}
    for stage in manifest.get("stages", {}).values():
        for entry in stage.get("uniforms", []):
            builtin, name = entry.get("builtin"), entry.get("name")
            if not builtin or not name:
                continue
            if "[i]" in builtin:
                for index in range(MAX_LIGHTS):
                    value = builtin_value(builtin.replace("[i]", f"[{index}]"), state)
                    if value is not None:
                        out[name.replace("[i]", f"[{index}]")] = value
                continue
            value = builtin_value(builtin, state)
            if value is None:
                continue
            count = _elements(entry)
            if count:
                per = value.size // _legacy_length(builtin, state)
                value = value[:count * per]
            out[name] = value
    return out


def _legacy_length(builtin: str, state: FixedFunctionState) -> int:
    value = state.uniform(_path(builtin)[0])
    return len(value) if isinstance(value, list) else np.asarray(value).shape[1]


def write_uniform(program, name: str, values) -> bool:
    """Write flat ``values`` to uniform ``name`` of a moderngl program, in
    the uniform's own format (``glUniform{1,2,3,4}{i,f}v``,
    ``glUniformMatrix*fv``); False when the program has no such active
    uniform (GL: "location -1 ... the data passed in will be silently
    ignored", OpenGL 3.3 §2.11.4)."""
    try:
        uniform = program[name]
    except KeyError:
        return False
    if not hasattr(uniform, "fmt") or uniform.fmt is None:
        return False
    kind = uniform.fmt[-1]
    needed = uniform.dimension * uniform.array_length
    data = np.zeros(needed, dtype=np.float64)
    values = np.asarray(values, dtype=np.float64).reshape(-1)[:needed]
    data[:values.size] = values
    if values.size < needed and uniform.array_length > 1:
        current = np.asarray(_current(uniform), dtype=np.float64).reshape(-1)
        if current.size == needed:
            data[values.size:] = current[values.size:]
    # moderngl spells GL_UNSIGNED_INT "I"
    dtype = {"f": np.float32, "i": np.int32, "u": np.uint32, "I": np.uint32, "d": np.float64}.get(kind, np.float32)
    if dtype in (np.int32, np.uint32):
        # 32-bit wrap, as piglit's shader_runner stores 0xffffffff in an int
        data = np.trunc(data).astype(np.int64)
    uniform.write(data.astype(dtype).tobytes())
    return True


def _current(uniform):
    try:
        return uniform.value
    except Exception:  # some drivers cannot read back every type
        return []


def apply_legacy_state(program, manifest: dict, state: FixedFunctionState) -> list[str]:
    """Set every legacy uniform of ``manifest`` on ``program``; returns the
    names written."""
    written = []
    for name, value in manifest_uniforms(manifest, state).items():
        if write_uniform(program, name, value):
            written.append(name)
    return written
