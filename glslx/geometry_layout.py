"""The primitive types and vertex count of a GL_EXT_geometry_shader4 program.

EXT_geometry_shader4 takes them from the API, not from the shader text:
``glProgramParameteriEXT(program, GEOMETRY_INPUT_TYPE_EXT, ...)`` (POINTS,
LINES, LINES_ADJACENCY_EXT, TRIANGLES, TRIANGLES_ADJACENCY_EXT),
``GEOMETRY_OUTPUT_TYPE_EXT`` (POINTS, LINE_STRIP, TRIANGLE_STRIP) and
``GEOMETRY_VERTICES_OUT_EXT`` (the most vertices one invocation emits).
GLSL 1.50 writes the same facts in the shader: ``layout(triangles) in;``
and ``layout(triangle_strip, max_vertices = 3) out;``.

glslx reads them from ``--geometry-input``, ``--geometry-output`` and
``--geometry-vertices-out`` (or a piglit test's ``[geometry layout]``
section); what is not given is assumed (:data:`DEFAULT`: triangles in,
triangle strip out, 3 vertices), and the translation's manifest says so.
"""

from __future__ import annotations

from .records import record

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

#: gl_VerticesIn of each input primitive type (EXT_geometry_shader4 table
#: "Geometry shader input primitive types").
INPUT_VERTICES = {"points": 1, "lines": 2, "lines_adjacency": 4, "triangles": 3, "triangles_adjacency": 6}
OUTPUTS = ("points", "line_strip", "triangle_strip")
MAX_VERTICES_IN = max(INPUT_VERTICES.values())

_ALIASES = {"line_strip_adjacency": "lines_adjacency", "triangle_strip_adjacency": "triangles_adjacency",
            "line_strip": "line_strip", "triangle_strip": "triangle_strip"}


def primitive_name(text: str) -> str:
    """``GL_TRIANGLES_ADJACENCY_EXT`` / ``triangles-adjacency`` -> ``triangles_adjacency``."""
    word = text.strip().lower().replace("-", "_")
    if word.startswith("gl_"):
        word = word[3:]
    for suffix in ("_ext", "_arb"):
        if word.endswith(suffix):
            word = word[: -len(suffix)]
    return _ALIASES.get(word, word)


@record(frozen=True, slots=True)
class GeometryLayout:
    """``input`` / ``output`` primitive names (GLSL 1.50 layout spelling) and
    ``vertices_out``; ``assumed`` names the parts glslx assumed."""

    input: str = "triangles"
    output: str = "triangle_strip"
    vertices_out: int = 3
    assumed: tuple[str, ...] = ()

    @property
    def vertices_in(self) -> int:
        return INPUT_VERTICES[self.input]


DEFAULT = GeometryLayout(assumed=("input", "output", "vertices_out"))


class GeometryLayoutError(ValueError):
    """A primitive name or vertex count glslx cannot use (a usage error)."""


def layout_from(input: Optional[str] = None, output: Optional[str] = None,
                vertices_out: Optional[int | str] = None) -> GeometryLayout:
    """The layout of the given parts, the others assumed from :data:`DEFAULT`."""
    assumed = []
    if input is None:
        assumed.append("input")
        input = DEFAULT.input
    input = primitive_name(input)
    if input not in INPUT_VERTICES:
        raise GeometryLayoutError(f"unknown geometry input primitive {input!r}: use one of "
                                  + ", ".join(INPUT_VERTICES))
    if output is None:
        assumed.append("output")
        output = DEFAULT.output
    output = primitive_name(output)
    if output not in OUTPUTS:
        raise GeometryLayoutError(f"unknown geometry output primitive {output!r}: use one of " + ", ".join(OUTPUTS))
    if vertices_out is None:
        assumed.append("vertices_out")
        vertices_out = DEFAULT.vertices_out
    try:
        count = int(vertices_out)
    except (TypeError, ValueError):
        raise GeometryLayoutError(f"the geometry vertices-out count must be a number, not {vertices_out!r}") from None
    if count < 1:
        raise GeometryLayoutError(f"the geometry vertices-out count must be at least 1, not {count}")
    return GeometryLayout(input, output, count, tuple(assumed))


def from_piglit_section(lines) -> GeometryLayout:
    """The layout of a piglit ``[geometry layout]`` section (``input type
    GL_TRIANGLES`` / ``output type GL_TRIANGLE_STRIP`` / ``vertices out 3``)."""
    parts: dict[str, str] = {}
    for raw in lines:
        words = raw.split()
        if len(words) >= 3 and words[:2] == ["input", "type"]:
            parts["input"] = words[2]
        elif len(words) >= 3 and words[:2] == ["output", "type"]:
            parts["output"] = words[2]
        elif len(words) >= 3 and words[:2] == ["vertices", "out"]:
            parts["vertices_out"] = words[2]
    return layout_from(**parts)
