"""GL_EXT_geometry_shader4 in the checker: the geometry stage of GLSL 1.10/1.20.

Each test quotes the extension specification (its "Additions to the OpenGL
Shading Language" sections); glslx/semantic/geometry.py holds the rules.
"""

from __future__ import annotations

from glslx.frontend import run_front_end
from glslx.source import SourceFile

HEAD = "#version 120\n#extension GL_EXT_geometry_shader4 : enable\n"
PASS_THROUGH = (
    "varying in vec3 normal[];\n"
    "varying out vec3 n;\n"
    "void main() {\n"
    "  for (int i = 0; i < gl_VerticesIn; i++) {\n"
    "    gl_Position = gl_PositionIn[i];\n"
    "    gl_FrontColor = gl_FrontColorIn[i];\n"
    "    gl_TexCoord[0] = gl_TexCoordIn[i][0];\n"
    "    n = normal[i];\n"
    "    EmitVertex();\n"
    "  }\n"
    "  EndPrimitive();\n"
    "}\n"
)


def diagnostics(text: str, stage: str = "geometry"):
    front = run_front_end(SourceFile("t.geom", text), stage)
    return front.diagnostics


def errors(text: str, stage: str = "geometry") -> list[str]:
    return [d.code for d in diagnostics(text, stage) if d.is_error]


def warnings(text: str, stage: str = "geometry") -> list[str]:
    return [d.code for d in diagnostics(text, stage) if not d.is_error]


def test_a_pass_through_geometry_shader_with_the_extension_is_clean():
    # "varying in vec4 gl_PositionIn[gl_VerticesIn]; ... void EmitVertex();
    # void EndPrimitive();" and user "varying in" arrays indexed per vertex.
    assert diagnostics(HEAD + PASS_THROUGH) == []


def test_the_extension_macro_is_defined():
    # "A new preprocessor #define is added ... #define GL_EXT_geometry_shader4 1"
    text = HEAD + "#if GL_EXT_geometry_shader4 != 1\n#error no macro\n#endif\n" + PASS_THROUGH
    assert errors(text) == []


def test_a_plain_120_geometry_shader_with_extension_features_needs_the_directive():
    # GLSL 1.10 §3.3: "The initial state of the compiler is as if the directive
    # #extension all : disable was issued".
    codes = errors("#version 120\n" + PASS_THROUGH)
    assert "E430" in codes
    assert "E040" not in codes


def test_the_extension_disabled_again_rejects_its_features():
    codes = errors(HEAD + "#extension GL_EXT_geometry_shader4 : disable\n" + PASS_THROUGH)
    assert "E430" in codes


def test_the_extension_under_warn_warns_at_each_use():
    # GLSL 1.10 §3.3: "warn: Behave as specified by the extension ... except
    # issue warnings on any detectable use of that extension".
    text = HEAD.replace(": enable", ": warn") + PASS_THROUGH
    assert errors(text) == []
    assert warnings(text).count("E400") >= 5


def test_require_behaves_as_enable():
    assert errors(HEAD.replace(": enable", ": require") + PASS_THROUGH) == []


def test_varying_in_must_be_an_array():
    # "Since a geometry shader operates on a set of vertices, each input
    # varying variable needs to be declared as an array."
    text = HEAD + "varying in vec3 normal;\nvoid main() { EmitVertex(); }\n"
    assert errors(text) == ["E431"]


def test_varying_in_sized_by_gl_vertices_in_is_accepted():
    text = HEAD + ("varying in vec3 normal[gl_VerticesIn];\nvarying out vec3 n;\n"
                   "void main() { for (int i = 0; i < gl_VerticesIn; ++i) { n = normal[i]; EmitVertex(); } }\n")
    assert errors(text) == []


def test_varying_in_sized_with_a_vertex_count_is_accepted():
    text = HEAD + "varying in vec3 normal[3];\nvarying out vec3 n;\nvoid main() { n = normal[2]; EmitVertex(); }\n"
    assert errors(text) == []


def test_varying_in_size_that_no_primitive_has_is_an_error():
    # gl_VerticesIn is 1, 2, 3, 4 or 6 (the input primitive types).
    text = HEAD + "varying in vec3 normal[5];\nvoid main() { EmitVertex(); }\n"
    assert errors(text) == ["E432"]


def test_varying_in_arrays_of_two_sizes_are_an_error_with_both_spans():
    text = HEAD + "varying in vec3 a[3];\nvarying in vec3 b[2];\nvoid main() { EmitVertex(); }\n"
    found = [d for d in diagnostics(text) if d.code == "E432"]
    assert len(found) == 1 and found[0].labels, "the first size is labelled"


def test_varying_in_is_read_only():
    text = HEAD + "varying in vec3 normal[];\nvoid main() { normal[0] = vec3(1.0); EmitVertex(); }\n"
    assert "E105" in errors(text)


def test_builtin_inputs_are_read_only():
    text = HEAD + "void main() { gl_PositionIn[0] = vec4(1.0); EmitVertex(); }\n"
    assert "E105" in errors(text)


def test_gl_vertices_in_is_a_constant():
    # "const int gl_VerticesIn": it cannot be written.
    text = HEAD + "void main() { gl_VerticesIn = 3; EmitVertex(); }\n"
    assert "E105" in errors(text)


def test_varying_out_carries_arrays_and_outputs_may_be_written():
    text = HEAD + ("varying out vec2 uv[2];\nvoid main() { uv[0] = vec2(0.0); uv[1] = uv[0];\n"
                   "  gl_PointSize = gl_PointSizeIn[0]; gl_ClipVertex = gl_ClipVertexIn[0];\n"
                   "  gl_BackColor = gl_BackColorIn[0]; gl_FrontSecondaryColor = gl_FrontSecondaryColorIn[0];\n"
                   "  gl_BackSecondaryColor = gl_BackSecondaryColorIn[0]; gl_FogFragCoord = gl_FogFragCoordIn[0];\n"
                   "  gl_PrimitiveID = gl_PrimitiveIDIn; gl_Layer = 1; EmitVertex(); }\n")
    assert errors(text) == []


def test_the_fixed_function_uniforms_are_available_as_in_a_vertex_shader():
    text = HEAD + "void main() { gl_Position = gl_ModelViewProjectionMatrix * gl_PositionIn[0]; EmitVertex(); }\n"
    assert errors(text) == []


def test_a_plain_varying_in_a_geometry_shader_is_read_as_an_output_with_a_warning():
    text = HEAD + "varying vec3 n;\nvoid main() { n = vec3(0.0); EmitVertex(); }\n"
    assert errors(text) == []
    assert "E435" in warnings(text)


def test_varying_in_in_a_vertex_shader_is_an_error():
    text = HEAD + "varying in vec3 n[];\nvoid main() { gl_Position = vec4(0.0); }\n"
    assert "E433" in errors(text, "vertex")


def test_varying_out_in_a_fragment_shader_is_an_error_without_gpu_shader4():
    text = HEAD + "varying out vec4 c;\nvoid main() { c = vec4(1.0); }\n"
    assert "E433" in errors(text, "fragment")


def test_geometry_builtins_are_not_available_in_other_stages():
    vertex = HEAD + "void main() { gl_Position = gl_PositionIn[0]; }\n"
    assert "E009" in errors(vertex, "vertex")
    emit = HEAD + "void main() { gl_Position = vec4(0.0); EmitVertex(); }\n"
    assert "E075" in errors(emit, "vertex")


def test_emit_vertex_without_the_directive_names_the_extension():
    text = "#version 120\nvoid main() { EmitVertex(); }\n"
    found = [d for d in diagnostics(text) if d.code == "E076"]
    assert found and "GL_EXT_geometry_shader4" in found[0].message


def test_vertex_only_builtins_stay_vertex_only():
    # The geometry language has no vertex attributes and no ftransform().
    assert "E009" in errors(HEAD + "void main() { gl_Position = gl_Vertex; EmitVertex(); }\n")


def test_the_extension_is_not_known_in_glsl_es():
    text = "#version 100\n#extension GL_EXT_geometry_shader4 : enable\nvoid main() {}\n"
    assert any(d.code == "P045" for d in diagnostics(text, "vertex"))


def test_length_of_an_unsized_input_is_gl_vertices_in():
    # The inputs are "implicitly sized by gl_VerticesIn": .length() is that constant.
    text = HEAD + ("varying in vec3 normal[];\nvarying out vec3 n;\n"
                   "void main() { for (int i = 0; i < normal.length(); i++) { n = normal[i]; EmitVertex(); } }\n")
    assert errors(text) == []


def test_the_arb_extension_has_the_same_language():
    # ARB_geometry_shader4 is EXT_geometry_shader4 promoted (the same
    # varying in/out, built-ins and functions); piglit tests it under the ARB name.
    arb = HEAD.replace("GL_EXT_geometry_shader4", "GL_ARB_geometry_shader4")
    assert diagnostics(arb + PASS_THROUGH) == []
    assert warnings(arb.replace(": enable", ": warn") + PASS_THROUGH).count("E400") >= 5
    assert "E430" in errors(arb.replace(": enable", ": disable") + PASS_THROUGH)


def test_geometry_shaders_of_glsl_150_use_gl_in_and_layout_declarations():
    # GLSL 1.50 §4.3.8: "layout(triangles) in;" ... §7.1 "gl_in[]".
    text = ("#version 150\nlayout(triangles) in;\nlayout(triangle_strip, max_vertices = 3) out;\n"
            "in vec3 n[];\nout vec3 m;\nvoid main() { for (int i = 0; i < 3; i++) {\n"
            "  gl_Position = gl_in[i].gl_Position; m = n[i]; EmitVertex(); } EndPrimitive(); }\n")
    assert errors(text) == [], diagnostics(text)
