"""Linking a vertex + geometry + fragment program (GL_EXT_geometry_shader4).

Quotes are from EXT_geometry_shader4 (its ARB promotion says the same);
glslx/link/geometry.py and glslx/link/varyings.py hold the rules.
"""

from __future__ import annotations

from glslx.geometry_layout import layout_from
from glslx.program import Program

VERT = "#version 120\nvarying vec3 normal;\nvoid main() { normal = gl_Normal; gl_FrontColor = gl_Color;\n" \
       "  gl_Position = ftransform(); }\n"
GEOM = ("#version 120\n#extension GL_EXT_geometry_shader4 : enable\n"
        "varying in vec3 normal[];\nvarying out vec3 n;\n"
        "void main() {\n  for (int i = 0; i < gl_VerticesIn; i++) {\n"
        "    gl_Position = gl_PositionIn[i]; gl_FrontColor = gl_FrontColorIn[i]; n = normal[i];\n"
        "    EmitVertex();\n  }\n  EndPrimitive();\n}\n")
FRAG = "#version 120\nvarying vec3 n;\nvoid main() { gl_FragColor = gl_Color + vec4(n, 0.0); }\n"


def link(vert=VERT, geom=GEOM, frag=FRAG, layout=None):
    sources = {}
    if vert is not None:
        sources["p.vert"] = vert
    sources["p.geom"] = geom
    if frag is not None:
        sources["p.frag"] = frag
    program = Program.from_sources(sources)
    program.geometry_layout = layout
    assert not [d for s in program.shaders for d in s.diagnostics if d.is_error], program.diagnostics
    return program.link_diagnostics


def codes(**kw) -> list[str]:
    return [d.code for d in link(**kw)]


def test_a_matching_three_stage_program_links_clean():
    assert link() == []


def test_a_geometry_shader_without_a_vertex_shader_reading_a_user_input_fails():
    # §2.15.2: "Linking will also fail if the program object contains objects
    # to form a geometry shader ..., but no objects to form a vertex shader".
    found = link(vert=None)
    assert [d.code for d in found] == ["L060"] and found[0].is_error


def test_a_geometry_shader_without_a_vertex_shader_reading_built_ins_only_is_a_warning():
    # EXT_separate_shader_objects: no error "as long as the geometry shader
    # uses only built-in varying input variables".
    geom = GEOM.replace("varying in vec3 normal[];\n", "").replace(" n = normal[i];", " n = vec3(0.0);")
    found = link(vert=None, geom=geom)
    assert [d.code for d in found] == ["L060"] and not found[0].is_error


def test_a_geometry_input_the_vertex_shader_lacks_is_an_error_naming_both_shaders():
    # The varying in arrays "get the per-vertex values written out by vertex
    # shader varying variables of the same names".
    found = link(vert=VERT.replace("varying vec3 normal;\n", "").replace("normal = gl_Normal; ", ""))
    l061 = [d for d in found if d.code == "L061"]
    assert l061 and l061[0].is_error
    assert {label.source.path for label in l061[0].labels} == {"p.geom", "p.vert"}


def test_a_geometry_input_of_another_element_type_is_an_error_with_both_spans():
    found = link(geom=GEOM.replace("varying in vec3 normal[]", "varying in vec4 normal[]")
                 .replace("n = normal[i];", "n = normal[i].xyz;"))
    l062 = [d for d in found if d.code == "L062"]
    assert l062 and l062[0].source.path == "p.geom" and l062[0].labels[0].source.path == "p.vert"


def test_an_input_that_is_an_array_per_vertex_matches_a_vertex_array():
    # piglit arb_geometry_shader4 2darray-basic: `varying in float x[][2]`
    # reads the vertex shader's `varying float x[2]`.
    vert = VERT.replace("varying vec3 normal;", "varying vec3 normal;\nvarying float w[2];") \
        .replace("normal = gl_Normal;", "normal = gl_Normal; w[0] = 1.0; w[1] = 2.0;")
    geom = GEOM.replace("varying out vec3 n;", "varying out vec3 n;\nvarying in float w[][2];") \
        .replace("n = normal[i];", "n = normal[i] * w[i][1];")
    assert link(vert=vert, geom=geom) == []
    assert "L062" in codes(vert=vert.replace("float w[2]", "float w[3]"), geom=geom)


def test_a_geometry_input_the_vertex_shader_never_writes_is_a_warning():
    found = link(vert=VERT.replace("normal = gl_Normal; ", ""))
    assert [(d.code, d.is_error) for d in found] == [("L063", False)]


def test_a_built_in_input_the_vertex_shader_never_writes_is_a_warning():
    # GLSL 1.10 §7.6: a built-in varying "should be written to if any
    # functionality in a corresponding [later stage] uses it ... Otherwise,
    # behavior is undefined."
    found = link(vert=VERT.replace(" gl_FrontColor = gl_Color;", ""))
    assert [d.code for d in found] == ["L063"]
    assert "gl_FrontColorIn" in found[0].message


def test_the_fragment_inputs_come_from_the_geometry_outputs():
    # A fragment varying the geometry shader does not declare as `varying out`
    # is missing even though the vertex shader has a varying of its name.
    frag = FRAG.replace("varying vec3 n;", "varying vec3 n;\nvarying vec3 normal;") \
        .replace("vec4(n, 0.0)", "vec4(n + normal, 0.0)")
    found = link(frag=frag)
    l001 = [d for d in found if d.code == "L001"]
    assert l001 and "geometry shader" in l001[0].message


def test_a_geometry_output_of_another_type_than_the_fragment_input_is_an_error():
    found = link(frag=FRAG.replace("varying vec3 n;", "varying vec2 n;").replace("vec4(n, 0.0)", "vec4(n, 0.0, 0.0)"))
    l002 = [d for d in found if d.code == "L002"]
    assert l002 and "geometry shader" in l002[0].message and l002[0].labels[0].source.path == "p.geom"


def test_a_fragment_read_of_gl_color_needs_the_geometry_shader_to_write_gl_front_color():
    geom = GEOM.replace(" gl_FrontColor = gl_FrontColorIn[i];", "")
    found = link(geom=geom)
    assert "L007" in [d.code for d in found]


def test_a_constant_vertex_index_past_the_input_primitive_is_a_link_error():
    # piglit input-overrun-*: gl_VerticesIn is the vertex count of the input
    # primitive type the application sets.
    geom = GEOM.replace("gl_PositionIn[i];", "gl_PositionIn[i] + gl_PositionIn[2];")
    assert "L064" in codes(geom=geom, layout=layout_from("lines"))
    assert "L064" not in codes(geom=geom, layout=layout_from("triangles"))
    assert "L064" not in codes(geom=geom)  # unknown primitive: 2 fits some


def test_an_index_no_primitive_has_is_a_link_error_without_a_layout():
    geom = GEOM.replace("gl_PositionIn[i];", "gl_PositionIn[6];")
    assert "L064" in codes(geom=geom)


def test_an_input_sized_for_another_primitive_is_a_link_error():
    geom = GEOM.replace("varying in vec3 normal[];", "varying in vec3 normal[3];")
    assert "L064" in codes(geom=geom, layout=layout_from("points"))
    assert codes(geom=geom, layout=layout_from("triangles")) == []


def test_a_geometry_shader_checked_on_its_own_is_not_a_program_without_a_vertex_shader():
    assert link(vert=None, frag=None) == []


def test_check_links_a_vert_geom_frag_stem_from_its_files(tmp_path, capsys):
    # .geom / .gs / .gsh name the geometry stage as .vert / .frag name theirs.
    from glslx.cli import main

    for suffix in (".geom", ".gs", ".gsh"):
        directory = tmp_path / suffix.strip(".")
        directory.mkdir()
        (directory / "p.vert").write_text(VERT)
        (directory / f"p{suffix}").write_text(GEOM.replace("varying in vec3 normal[]", "varying in vec4 normal[]")
                                              .replace("n = normal[i];", "n = normal[i].xyz;"))
        (directory / "p.frag").write_text(FRAG)
        code = main(["check", "--no-summary", "--isolated", "--output-format", "concise", str(directory)])
        out = capsys.readouterr().out
        assert code == 1 and "L062" in out, out
