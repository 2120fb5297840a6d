"""Whole-stage rules: what an executable of a stage must (not) do.

* GLSL 1.10 §7.1: "The variable gl_Position is available only in the vertex
  language and is intended for writing the homogeneous vertex position. All
  executions of a well-formed vertex shader must write a value into this
  variable."  Checked statically over all shaders of the vertex stage (piglit
  ``gl_Position-not-written-check``: a link error).  GLSL 1.40 and ES leave
  the position undefined instead, so ES 1.00 gets a warning.
* GLSL 1.10 §7.2: "If a shader statically assigns a value to gl_FragColor,
  it may not assign a value to any element of gl_FragData."  Across the
  shaders of the fragment stage this is a link error (within one shader it
  is the semantic checker's E115).
* Shaders of one program must use versions that link: an ES shader links
  only with ES shaders of the same version, never with desktop GLSL (Mesa:
  "all shaders must use same shading language version"); desktop 1.10 and
  1.20 shaders may be mixed.
"""

from __future__ import annotations

from ..diagnostics import Diagnostic, Severity
from ..source import Span
from .report import diagnostic, error, label, start_of

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:  # the program model imports the link checks
    from ..program import Program


def check_position_written(program: Program) -> list[Diagnostic]:
    vertex = program.shaders_of("vertex")
    if not vertex or any("gl_Position" in s.analysis.builtins_written for s in vertex):
        return []
    version = program.version
    if version is not None and not version.is_es and version.number >= 140:
        return []
    severity = Severity.WARNING if program.is_es else Severity.ERROR
    shader = next((s for s in vertex if s.analysis.main is not None), vertex[0])
    return [diagnostic(
        "L040", severity, shader, start_of(shader),
        "the vertex stage never writes gl_Position",
        help="assign the clip-space position in `main`, e.g. `gl_Position = ftransform();` or "
             "`gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;` (GLSL 1.10 §7.1)",
    )]


def _first_write(shader, name):
    for symbol in shader.analysis.builtin_symbols:
        if symbol.name == name:
            for use in symbol.uses:
                if use.is_write:
                    return use
    return None


def check_fragment_outputs(program: Program) -> list[Diagnostic]:
    fragment = program.shaders_of("fragment")
    if len(fragment) < 2:
        return []
    color = [(s, _first_write(s, "gl_FragColor")) for s in fragment]
    data = [(s, _first_write(s, "gl_FragData")) for s in fragment]
    color = [(s, u) for s, u in color if u is not None]
    data = [(s, u) for s, u in data if u is not None]
    if not color or not data:
        return []
    if {id(s) for s, _ in color} & {id(s) for s, _ in data}:
        return []  # one shader writes both: the semantic checker's E115 says so
    (data_shader, data_use), (color_shader, color_use) = data[0], color[0]
    return [error(
        "L041", data_shader, data_use.span,
        "the fragment stage writes both gl_FragData and gl_FragColor",
        labels=[label(color_shader, color_use.span, "gl_FragColor written here")],
        help="write either gl_FragColor (one colour) or gl_FragData[n] (several draw buffers), not both "
             "(GLSL 1.10 §7.2)",
    )]


def check_versions(program: Program) -> list[Diagnostic]:
    shaders = [s for s in program.shaders if s.version is not None]
    if not shaders:
        return []
    first = shaders[0]
    for other in shaders[1:]:
        a, b = first.version, other.version
        if a.is_es == b.is_es and (not a.is_es or a.number == b.number):
            continue
        return [error(
            "L042", other, Span(0, 0),
            f"this shader is GLSL {_spell(b)} but another shader of the program is GLSL {_spell(a)}",
            labels=[label(first, Span(0, 0), f"GLSL {_spell(a)}")],
            help="use one `#version` for every shader of the program (ES and desktop shaders never link together)",
        )]
    return []


def _spell(version) -> str:
    return f"ES {version.number}" if version.is_es else str(version.number)
