"""Parsing the pieces of piglit ``.shader_test`` files: requirements,
``[vertex data]`` tables, uniform values and probe arguments.

Formats follow piglit's ``shader_runner``: a requirement is ``GLSL >= 1.10``,
``GL >= 2.0``, ``GL_ARB_foo`` (an extension), ``GL_MAX_... >= n`` or
``SIZE w h``; a vertex data header names columns ``name/type/count``
(``piglit_vertex/float/2``); a probe's numbers may be written with
parentheses and commas (``probe rect rgb (0, 0, 10, 10) (1, 0, 0)``).
"""

from __future__ import annotations

import re

import numpy as np

from ..records import field, record
from ..render.uniforms import uniform_path  # noqa: F401 (re-exported: the `uniform` command names)

# hexadecimal first: else "0x12" reads as the numbers 0 and 12
_NUMBER = re.compile(r"[-+]?0[xX][0-9a-fA-F]+|[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?(?:inf|nan)\b")

#: Limits this implementation reports for ``GL_MAX_*`` requirements.
LIMITS = {
    "GL_MAX_VARYING_COMPONENTS": 64,
    "GL_MAX_VARYING_FLOATS": 64,
    "GL_MAX_FRAGMENT_UNIFORM_COMPONENTS": 16384,
    "GL_MAX_VERTEX_UNIFORM_COMPONENTS": 16384,
    "GL_MAX_TEXTURE_COORDS": 8,
    "GL_MAX_DRAW_BUFFERS": 1,
}


def numbers(text: str) -> list[float]:
    """Every number in ``text`` (parentheses and commas are separators)."""
    out = []
    for match in _NUMBER.findall(text):
        out.append(float(int(match, 16)) if "x" in match.lower() else float(match))
    return out


#: Extensions whose programs both back ends run: the interpreter executes
#: their lookups, the GL back end their translation onto core features.
RUNS_EXTENSIONS = frozenset({"GL_ARB_texture_rectangle", "GL_ARB_shader_texture_lod", "GL_EXT_texture_array",
                             "GL_EXT_gpu_shader4"})

#: ``Requirements.glsl_version`` of a GLSL ES 1.00 test (``#version 100``).
ES_100 = 100


@record
class Requirements:
    skip_reason: str | None = None
    glsl_version: int = 110
    #: whether a ``GLSL >= x.yz`` line was given (shader_runner fails a
    #: shader compiled without one: "GLSL version requirement missing")
    glsl_required: bool = False
    width: int = 250
    height: int = 250


def _version_number(text: str, glsl: bool) -> int:
    major, _, minor = text.partition(".")
    return int(major) * (100 if glsl else 10) + int(minor or 0)


def parse_requirements(lines: list[str]) -> Requirements:
    """What a ``[require]`` section asks; ``skip_reason`` says why this
    back end (GL 2.1, GLSL 1.20, no extensions) cannot run it."""
    req = Requirements()
    for raw in lines:
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        words = line.split()
        if words[0] == "SIZE" and len(words) >= 3:
            req.width, req.height = int(words[1]), int(words[2])
        elif words[0] == "GLSL":
            req.glsl_required = True
            if "ES" in words:
                # GLSL ES 1.00 runs as itself (``glsl_version`` 100: the
                # interpreter takes ES 1.00, the GL back end its translation);
                # ES 3.00 and later programs are outside what glslx claims.
                if _version_number(words[-1], glsl=True) > 100:
                    req.skip_reason = f"requires GLSL ES {words[-1]} (glslx runs GLSL ES 1.00 programs)"
                else:
                    req.glsl_version = ES_100
                continue
            version = _version_number(words[-1], glsl=True)
            req.glsl_version = max(req.glsl_version, version)
            if version > 120:
                req.skip_reason = f"requires GLSL {words[-1]} (glslx runs GLSL 1.10 and 1.20 programs)"
        elif words[0] == "GL" and len(words) >= 3:
            if "ES" in words:
                if _version_number(words[-1], glsl=False) > 20:
                    req.skip_reason = f"requires GL ES {words[-1]} (an ES 2.0 program is what glslx runs)"
            elif _version_number(words[-1], glsl=False) > 21:
                req.skip_reason = f"requires GL {words[-1]} (the interpreter is GL 2.1)"
        elif words[0] in LIMITS and len(words) >= 3:
            needed = int(float(words[-1]))
            op = words[1]
            have = LIMITS[words[0]]
            ok = {">=": have >= needed, ">": have > needed, "<=": have <= needed,
                  "<": have < needed, "==": have == needed}.get(op, True)
            if not ok:
                req.skip_reason = f"requires {words[0]} {op} {needed} (have {have})"
        elif words[0].startswith("GL_") or words[0].startswith("!GL_"):
            if not words[0].startswith("!") and words[0] not in RUNS_EXTENSIONS:
                req.skip_reason = f"requires extension {words[0]}"
        elif words[0] == "rlimit":
            continue
    return req


@record
class VertexData:
    """A ``[vertex data]`` table: attribute name -> (rows, components) array."""

    columns: dict = field(default_factory=dict)
    rows: int = 0


_GLSL_COUNTS = {"float": 1, "int": 1, "uint": 1, "vec2": 2, "vec3": 3, "vec4": 4,
                "ivec2": 2, "ivec3": 3, "ivec4": 4, "mat2": 4, "mat3": 9, "mat4": 16}


def parse_vertex_data(lines: list[str]) -> VertexData:
    rows = [ln.split("#", 1)[0].strip() for ln in lines]
    rows = [r for r in rows if r]
    data = VertexData()
    if not rows:
        return data
    header = []
    for column in rows[0].split():
        parts = column.split("/")
        name = parts[0]
        count = 1
        if len(parts) >= 3:
            count = int(parts[2]) if parts[2].isdigit() else _GLSL_COUNTS.get(parts[2], 1)
        elif len(parts) == 2 and parts[1] in _GLSL_COUNTS:
            count = _GLSL_COUNTS[parts[1]]
        header.append((name, count))
    values = np.array([numbers(r) for r in rows[1:]], float)
    data.rows = values.shape[0]
    offset = 0
    for name, count in header:
        data.columns[name] = values[:, offset:offset + count]
        offset += count
    return data


def parse_uniform_values(type_name: str, words: list[str]) -> list[float]:
    """The numbers of a ``uniform`` command; for float types a hexadecimal
    word is a bit pattern (piglit: "0x7f000000" is 1.7e38)."""
    is_float = not (type_name.startswith(("int", "ivec", "uint", "uvec", "bool", "bvec")))
    out = []
    for w in words:
        lw = w.lower().strip(",()")
        if is_float and lw.startswith(("0x", "-0x")):
            bits = int(lw, 16) & 0xFFFFFFFF
            out.append(float(np.array([bits], np.uint32).view(np.float32)[0]))
        elif lw == "true":
            out.append(1.0)
        elif lw == "false":
            out.append(0.0)
        else:
            out.extend(numbers(w))
    return out


def rect_attributes(words: list[str], line: str, width: int, height: int) -> dict[str, np.ndarray]:
    """The vertex attributes of ``draw rect [ortho] [tex] x y w h [tx ty tw th]``:
    a triangle strip of four corners in normalised device coordinates
    (``ortho``: the rectangle is given in window pixels), with texture
    coordinates on ``piglit_texcoord`` / ``gl_MultiTexCoord0``."""
    values = numbers(line)
    x, y, w, h = values[:4]
    if "ortho" in words:
        x, y = 2 * x / width - 1, 2 * y / height - 1
        w, h = 2 * w / width, 2 * h / height
    tx, ty, tw, th = values[4:8] if "tex" in words else (0.0, 0.0, 1.0, 1.0)
    verts = np.array([[x, y, 0, 1], [x + w, y, 0, 1], [x, y + h, 0, 1], [x + w, y + h, 0, 1]])
    tex = np.array([[tx, ty, 0, 1], [tx + tw, ty, 0, 1], [tx, ty + th, 0, 1], [tx + tw, ty + th, 0, 1]])
    return {"piglit_vertex": verts, "gl_Vertex": verts, "piglit_texcoord": tex, "gl_MultiTexCoord0": tex}
