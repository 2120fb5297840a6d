"""Translating a GL_EXT_geometry_shader4 program to GLSL 1.50+ geometry shaders.

GLSL 1.50 §4.3.4-4.3.6 and §7.1 spell EXT_geometry_shader4's geometry
stage in core: ``in``/``out`` arrays, ``gl_in[i].gl_Position``, and the
primitive types the extension took from ``glProgramParameteriEXT`` as
``layout(...)`` lines.  Every translation here is compiled and linked by
glslangValidator in the target version.
"""

from __future__ import annotations

import shutil

import pytest

from glslx.geometry_layout import layout_from
from glslx.translate import translate
from glslx.translate.validate import validate

VERT = ("#version 120\nvarying vec3 normal;\n"
        "void main() { normal = gl_Normal; gl_FrontColor = gl_Color; gl_TexCoord[0] = gl_MultiTexCoord0;\n"
        "  gl_PointSize = 2.0; gl_Position = ftransform(); }\n")
GEOM = ("#version 120\n#extension GL_EXT_geometry_shader4 : enable\n"
        "varying in vec3 normal[gl_VerticesIn];\n"
        "varying out vec3 n;\n"
        "uniform float offset;\n"
        "void main() {\n"
        "  for (int i = 0; i < gl_VerticesIn; i++) {\n"
        "    gl_Position = gl_ModelViewProjectionMatrix * gl_PositionIn[i] + vec4(offset);\n"
        "    gl_PointSize = gl_PointSizeIn[i];\n"
        "    gl_FrontColor = gl_FrontColorIn[i] * 2.0;\n"
        "    gl_TexCoord[0] = gl_TexCoord[0];\n"
        "    n = normal[i];\n"
        "    gl_PrimitiveID = gl_PrimitiveIDIn;\n"
        "    EmitVertex();\n"
        "  }\n"
        "  EndPrimitive();\n"
        "}\n")
FRAG = "#version 120\nvarying vec3 n;\nvoid main() { gl_FragColor = gl_Color * gl_TexCoord[0] + vec4(n, 0.0); }\n"
SOURCES = [("p.vert", VERT), ("p.geom", GEOM), ("p.frag", FRAG)]

needs_glslang = pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="glslangValidator missing")


def _ok(result):
    assert result.ok, [f"{d.code} {d.message}" for d in result.diagnostics]
    return result


def _glslang(result, sources=SOURCES):
    stages = {"p.vert": "vertex", "p.geom": "geometry", "p.frag": "fragment"}
    verdict = validate([(stages[name], result.sources[name]) for name, _ in sources])
    assert verdict.ok, verdict


@needs_glslang
@pytest.mark.parametrize("target", ["330 core", "410 core", "450 core"])
def test_a_three_stage_program_translates_and_links_in_glslang(target):
    result = _ok(translate(SOURCES, target))
    geom = result.sources["p.geom"]
    # gl_PositionIn[i] -> gl_in[i].gl_Position; gl_VerticesIn -> 3 (triangles)
    assert "gl_in[i].gl_Position" in geom and "gl_in[i].gl_PointSize" in geom
    assert "gl_VerticesIn" not in geom and "i < 3" in geom
    assert "varying" not in geom and "in vec3 normal[3];" in geom and "out vec3 n;" in geom
    assert "layout(triangles) in;" in geom and "layout(triangle_strip, max_vertices = 3) out;" in geom
    assert "#extension" not in geom
    _glslang(result)


def test_the_fixed_function_inputs_read_what_the_vertex_stage_writes():
    result = _ok(translate(SOURCES, "330 core"))
    vert, geom, frag = (result.sources[n] for n in ("p.vert", "p.geom", "p.frag"))
    assert "out vec4 glx_FrontColor;" in vert
    assert "in vec4 glx_FrontColor[3];" in geom and "glx_FrontColor[i]" in geom
    assert "out vec4 glx_GeometryFrontColor;" in geom and "in vec4 glx_GeometryFrontColor;" in frag
    assert "gl_FrontColorIn" not in geom


def test_colours_are_clamped_after_the_geometry_stage_not_before():
    # EXT_geometry_shader4: "Geometry shaders are run after vertices are
    # transformed, but prior to color clamping".
    result = _ok(translate(SOURCES, "330 core"))
    vert, geom = result.sources["p.vert"], result.sources["p.geom"]
    assert "clamp(" not in vert
    assert "glx_GeometryFrontColor = clamp(glx_GeometryFrontColor, 0.0, 1.0);" in geom
    assert "glx_EmitVertex();" in geom
    assert "clamp(" not in _ok(translate(SOURCES, "330 core", clamp_colors=False)).sources["p.geom"]


def test_the_manifest_says_which_primitive_types_were_assumed():
    result = _ok(translate(SOURCES, "330 core"))
    entry = result.manifest["geometry"]
    assert (entry["input"], entry["output"], entry["vertices_out"]) == ("triangles", "triangle_strip", 3)
    # max_vertices is what the shader emits (one vertex per input vertex), not assumed
    assert entry["assumed"] == ["input", "output"]
    given = _ok(translate(SOURCES, "330 core", geometry_layout=layout_from("points", "points", 1)))
    assert given.manifest["geometry"]["assumed"] == []
    assert "layout(points) in;" in given.sources["p.geom"]
    assert "in vec3 normal[1];" in given.sources["p.geom"]


@needs_glslang
def test_the_given_layout_is_written_and_links():
    layout = layout_from("lines_adjacency", "line_strip", 8)
    result = _ok(translate(SOURCES, "330 core", geometry_layout=layout))
    assert "layout(lines_adjacency) in;" in result.sources["p.geom"]
    assert "layout(line_strip, max_vertices = 8) out;" in result.sources["p.geom"]
    _glslang(result)


def test_es_300_has_no_geometry_stage():
    # GLSL ES 3.00 has vertex and fragment shaders only.
    result = translate(SOURCES, "300 es")
    assert not result.ok and "M065" in [d.code for d in result.diagnostics]


PER_VERTEX_ARRAY = [
    ("p.vert", "#version 120\nvarying float w[2];\nvoid main() { w[0] = 1.0; w[1] = 0.5; gl_Position = ftransform(); }\n"),
    ("p.geom", "#version 120\n#extension GL_EXT_geometry_shader4 : enable\nvarying in float w[][2];\n"
               "varying out float v;\nvoid main() { for (int i = 0; i < gl_VerticesIn; i++) {\n"
               "  v = w[i][1]; gl_Position = gl_PositionIn[i]; EmitVertex(); } }\n"),
    ("p.frag", "#version 120\nvarying float v;\nvoid main() { gl_FragColor = vec4(v); }\n"),
]


def test_an_input_array_per_vertex_needs_arrays_of_arrays_below_450():
    result = translate(PER_VERTEX_ARRAY, "330 core")
    assert not result.ok and "M066" in [d.code for d in result.diagnostics]


@needs_glslang
def test_an_input_array_per_vertex_translates_to_450():
    result = _ok(translate(PER_VERTEX_ARRAY, "450 core"))
    assert "in float w[3][2];" in result.sources["p.geom"]
    _glslang(result, PER_VERTEX_ARRAY)


def test_gl_clip_vertex_in_has_no_equivalent():
    geom = GEOM.replace("gl_PointSize = gl_PointSizeIn[i];", "gl_Position += gl_ClipVertexIn[i];")
    result = translate([("p.vert", VERT), ("p.geom", geom), ("p.frag", FRAG)], "330 core")
    assert "M004" in [d.code for d in result.diagnostics]


def test_the_arb_extension_translates_the_same_way():
    geom = GEOM.replace("GL_EXT_geometry_shader4", "GL_ARB_geometry_shader4")
    result = _ok(translate([("p.vert", VERT), ("p.geom", geom), ("p.frag", FRAG)], "330 core"))
    assert "gl_in[i].gl_Position" in result.sources["p.geom"] and "#extension" not in result.sources["p.geom"]


def _write(tmp_path):
    for name, text in SOURCES:
        (tmp_path / name).write_text(text)
    return [str(tmp_path / name) for name, _ in SOURCES]


def test_the_cli_takes_the_primitive_types_and_writes_them(tmp_path, capsys):
    from glslx.cli import main

    files = _write(tmp_path)
    out = tmp_path / "out"
    code = main(["translate", "--program", *files, "-o", str(out), "--geometry-input", "GL_POINTS",
                 "--geometry-output", "points", "--geometry-vertices-out", "1"])
    assert code == 0, capsys.readouterr().err
    geom = (out / "p.geom").read_text()
    assert "layout(points) in;" in geom and "layout(points, max_vertices = 1) out;" in geom
    import json
    assert json.loads((out / "interface.json").read_text())["geometry"]["assumed"] == []


def test_the_cli_refuses_an_unknown_primitive_as_a_usage_error(tmp_path, capsys):
    from glslx.cli import main

    code = main(["translate", "--program", *_write(tmp_path), "--diff", "--geometry-input", "hexagons"])
    assert code == 2
    assert "hexagons" in capsys.readouterr().err


def test_an_input_sized_for_another_primitive_than_translated_for_is_m068():
    geom = GEOM.replace("varying in vec3 normal[gl_VerticesIn];", "varying in vec3 normal[2];")
    sources = [("p.vert", VERT), ("p.geom", geom), ("p.frag", FRAG)]
    result = translate(sources, "330 core")
    assert "M068" in [d.code for d in result.diagnostics]
    assert _ok(translate(sources, "330 core", geometry_layout=layout_from("lines")))


def test_the_manifest_gives_the_inputs_their_translated_size():
    result = _ok(translate(SOURCES, "330 core"))
    inputs = result.manifest["stages"]["geometry"]["inputs"]
    assert {"name": "normal", "kind": "input", "type": "vec3[3]"} in inputs
    assert any(e["name"] == "glx_FrontColor" and e["builtin"] == "gl_FrontColorIn" for e in inputs)


def _geometry(body: str, functions: str = "") -> list[tuple[str, str]]:
    geom = ("#version 120\n#extension GL_EXT_geometry_shader4 : enable\n"
            "varying in vec3 normal[];\nvarying out vec3 n;\nuniform int copies;\n"
            + functions + "void main() {\n" + body + "}\n")
    return [("p.vert", VERT), ("p.geom", geom), ("p.frag", FRAG)]


TWO_STRIPS = ("  for (int i = 0; i < gl_VerticesIn; ++i) { n = normal[i]; gl_Position = gl_PositionIn[i]; EmitVertex(); }\n"
              "  EndPrimitive();\n"
              "  for (int i = 0; i < gl_VerticesIn; ++i) { n = -normal[i]; gl_Position = -gl_PositionIn[i];"
              " EmitVertex(); }\n  EndPrimitive();\n")


@needs_glslang
def test_max_vertices_is_what_the_shader_emits_when_not_given():
    """GLSL 1.50 §4.3.8.2: vertices past max_vertices "will be discarded":
    a shader that emits two triangles per triangle needs 6, not the 3 a
    triangle strip of one triangle takes."""
    sources = _geometry(TWO_STRIPS)
    result = _ok(translate(sources, "330 core"))
    assert "layout(triangle_strip, max_vertices = 6) out;" in result.sources["p.geom"]
    assert result.manifest["geometry"]["vertices_out"] == 6
    assert "vertices_out" not in result.manifest["geometry"]["assumed"]
    assert not [d for d in result.diagnostics if d.code == "M069"]
    _glslang(result, sources)


def test_the_bound_takes_the_larger_branch_and_follows_user_functions():
    functions = ("void emit(vec4 p) { gl_Position = p; EmitVertex(); }\n"
                 "void quad(vec4 p) { emit(p); emit(p + vec4(1.0)); emit(p - vec4(1.0)); emit(p * 2.0); }\n")
    body = ("  if (copies > 1) { for (int k = 0; k < 2; k++) quad(gl_PositionIn[0]); }\n"
            "  else emit(gl_PositionIn[0]);\n  EndPrimitive();\n")
    result = _ok(translate(_geometry(body, functions), "330 core"))
    assert "max_vertices = 8) out;" in result.sources["p.geom"]


def test_an_emit_loop_without_a_constant_trip_count_warns_m069():
    body = "  for (int i = 0; i < copies; ++i) { gl_Position = gl_PositionIn[0]; EmitVertex(); }\n"
    result = _ok(translate(_geometry(body), "330 core"))
    warnings = [d for d in result.diagnostics if d.code == "M069"]
    assert len(warnings) == 1 and "cannot bound" in warnings[0].message
    assert "max_vertices = 3) out;" in result.sources["p.geom"]
    assert "vertices_out" in result.manifest["geometry"]["assumed"]


def test_a_given_vertex_count_below_what_the_shader_emits_warns_m069():
    result = _ok(translate(_geometry(TWO_STRIPS), "330 core",
                           geometry_layout=layout_from(vertices_out=4)))
    warnings = [d for d in result.diagnostics if d.code == "M069"]
    assert len(warnings) == 1 and "emits up to 6 vertices" in warnings[0].message
    assert "max_vertices = 4) out;" in result.sources["p.geom"]
