"""Inline pairs: one rewrite each, legacy in, modern out."""

from __future__ import annotations

import pytest

from glslx.diagnostics import Edit
from glslx.source import Span
from glslx.translate import translate
from glslx.translate.edits import OverlappingEdits, apply_edits

from .helpers import assert_translates

VERT = "void main() { gl_Position = gl_Vertex; }"


def test_frag_color_and_texture():
    assert_translates("uniform sampler2D t; varying vec2 uv; void main() { gl_FragColor = texture2D(t, uv); }",
                      {"330": "glx_FragColor = texture(t, uv);\nlayout(location = 0) out vec4 glx_FragColor;\nin vec2 uv;",
                       "300es": "layout(location = 0) out highp vec4 glx_FragColor;\nprecision highp float;"})


def test_texture_variants_keep_bias():
    src = ("uniform sampler2D t; uniform samplerCube c; varying vec4 p;\n"
           "void main() { gl_FragColor = texture2DProj(t, p, 1.0) + textureCube(c, p.xyz) + texture2D(t, p.xy, -1.0); }")
    assert_translates(src, {"330": "textureProj(t, p, 1.0) + texture(c, p.xyz) + texture(t, p.xy, -1.0)"})


def test_lod_in_vertex():
    assert_translates("uniform sampler2D t; void main() { gl_Position = texture2DLod(t, vec2(0.5), 0.0); }",
                      {"330": "gl_Position = textureLod(t, vec2(0.5), 0.0);"}, stage="vertex")


def test_shadow_keeps_vec4():
    assert_translates("uniform sampler2DShadow s; void main() { gl_FragColor = shadow2D(s, vec3(0.5)); }",
                      {"330": "glx_FragColor = glx_shadow2D(s, vec3(0.5));\nreturn vec4(vec3(texture(p0, p1)), 1.0);"})


def test_attribute_locations_and_builtins():
    assert_translates("attribute vec3 a; void main() { gl_Position = vec4(a, 1.0) + gl_Vertex + gl_MultiTexCoord1; }",
                      {"330": "layout(location = 1) in vec3 a;\nlayout(location = 0) in vec4 glx_Vertex;\n"
                              "layout(location = 9) in vec4 glx_MultiTexCoord1;"}, stage="vertex")


def test_ftransform_parenthesised_when_needed():
    assert_translates("void main() { gl_Position = ftransform() * 2.0; }",
                      {"330": "gl_Position = (glx_ModelViewProjectionMatrix * glx_Vertex) * 2.0;"}, stage="vertex")


def test_light_constant_index_flattened():
    assert_translates("void main() { gl_FragColor = gl_LightSource[0].diffuse * gl_FrontMaterial.diffuse; }",
                      {"330": "uniform vec4 glx_LightSource0_diffuse;\nuniform vec4 glx_FrontMaterial_diffuse;\n"
                              "glx_FragColor = glx_LightSource0_diffuse * glx_FrontMaterial_diffuse;"})


def test_light_manifest_names_state():
    result = translate({"a.frag": "void main() { gl_FragColor = gl_LightSource[0].diffuse; }"})
    uniforms = result.manifest["stages"]["fragment"]["uniforms"]
    assert uniforms == [{"name": "glx_LightSource0_diffuse", "kind": "uniform", "type": "vec4",
                         "builtin": "gl_LightSource[0].diffuse", "legacy": "light 0 GL_DIFFUSE"}]


def test_dynamic_light_struct_array():
    assert_translates("uniform int i; void main() { gl_FragColor = gl_LightSource[i].specular; }",
                      {"330": "uniform glx_LightSourceParameters glx_LightSource[8];\nvec4 specular;\n"
                              "glx_FragColor = glx_LightSource[i].specular;"})


def test_two_sided_colour_selects_by_facing():
    vert = ("a.vert", "void main() { gl_FrontColor = vec4(1.0); gl_BackColor = vec4(0.0); gl_Position = gl_Vertex; }",
            "vertex")
    assert_translates("void main() { gl_FragColor = gl_Color; }",
                      {"330": "glx_FragColor = (gl_FrontFacing ? glx_FrontColor : glx_BackColor);"}, extra=[vert])


def test_texcoord_sized_by_indices():
    vert = ("a.vert", "void main() { gl_TexCoord[2] = gl_MultiTexCoord0; gl_Position = gl_Vertex; }", "vertex")
    result = translate([("a.frag", "void main() { gl_FragColor = gl_TexCoord[2]; }", "fragment"), vert])
    assert "in vec4 glx_TexCoord[3];" in result.sources["a.frag"]
    assert "out vec4 glx_TexCoord[3];" in result.sources["a.vert"]


def test_frag_data_outputs():
    assert_translates("void main() { gl_FragData[0] = vec4(1.0); gl_FragData[3] = vec4(0.0); }",
                      {"330": "layout(location = 3) out vec4 glx_FragData3;\nglx_FragData0 = vec4(1.0);"})


def test_frag_data_dynamic_index_is_an_array():
    assert_translates("uniform int k; void main() { gl_FragData[k] = vec4(1.0); }",
                      {"330": "layout(location = 0) out vec4 glx_FragData[8];\nglx_FragData[k] = vec4(1.0);"})


def test_reserved_names_renamed_in_every_stage():
    vert = ("a.vert", "varying vec2 sample; void main() { sample = vec2(0.0); gl_Position = gl_Vertex; }", "vertex")
    result = translate([("a.frag", "varying vec2 sample; void main() { gl_FragColor = vec4(sample, 0.0, 1.0); }",
                         "fragment"), vert], "450 core")
    assert "in vec2 glx_sample;" in result.sources["a.frag"]
    assert "out vec2 glx_sample;" in result.sources["a.vert"]
    assert result.manifest["renamed"] == [{"from": "sample", "to": "glx_sample", "kind": "varying",
                                           "stages": ["fragment", "vertex"]}]


def test_generated_name_avoids_user_name():
    result = translate({"a.frag": "uniform vec4 glx_FragColor; void main() { gl_FragColor = glx_FragColor; }"})
    assert "glx_FragColor_1 = glx_FragColor;" in result.sources["a.frag"]


def test_macro_rewritten_at_define():
    src = "#define COLOR gl_FragColor\n#define T(s, c) texture2D(s, c)\nuniform sampler2D m;\nvoid main() { COLOR = T(m, vec2(0.0)); }\n"
    assert_translates(src, {"330": "#define COLOR glx_FragColor\n#define T(s, c) texture(s, c)"})


def test_macro_argument_rewritten():
    assert_translates("#define F(x) (x)\nvoid main() { gl_Position = F(gl_Vertex); }\n",
                      {"330": "gl_Position = F(glx_Vertex);"}, stage="vertex")


def test_inactive_branch_reported():
    src = "void main() {\n#ifdef NEVER\n  gl_FragColor = gl_SecondaryColor;\n#endif\n}\n"
    result = translate({"a.frag": src})
    assert [d.code for d in result.diagnostics] == ["M002"]
    assert "not translated: inactive #if branch" in result.diagnostics[0].message
    assert "gl_SecondaryColor" in result.diagnostics[0].message


def test_inactive_branch_with_known_names_translated():
    src = "uniform sampler2D t;\nvoid main() {\n#ifdef NEVER\n  gl_FragColor = texture2D(t, vec2(0.0));\n#endif\n  gl_FragColor = vec4(1.0);\n}\n"
    result = translate({"a.frag": src})
    assert result.ok
    assert "  glx_FragColor = texture(t, vec2(0.0));" in result.sources["a.frag"]


def test_clip_vertex_es_without_a_fragment_stage_not_translatable():
    result = translate({"a.vert": "void main() { gl_ClipVertex = gl_Vertex; gl_Position = gl_Vertex; }"}, "300 es",
                       synthesize=False)
    assert not result.ok and result.diagnostics[0].code == "M005"


def test_extension_core_in_target_dropped():
    src = "#extension GL_ARB_texture_rectangle : enable // rectangles\nuniform sampler2DRect r;\nvoid main() { gl_FragColor = texture2DRect(r, vec2(1.0)); }\n"
    result = translate({"a.frag": src})
    text = result.sources["a.frag"]
    assert "#extension" not in text and "// rectangles" in text and "texture(r, vec2(1.0))" in text


def test_version_inserted_after_leading_comments():
    result = translate({"a.frag": "// header\n/* more */\nvoid main() { gl_FragColor = vec4(1.0); }\n"})
    assert result.sources["a.frag"].startswith("// header\n/* more */\n#version 330 core\n")


def test_removed_constant():
    assert_translates("void main() { gl_FragColor = vec4(float(gl_MaxLights)); }",
                      {"330": "const int glx_MaxLights = 8;\nvec4(float(glx_MaxLights))"})


def test_max_varying_floats_becomes_a_constant_from_420_core():
    """GLSL 4.20 §7.3.1 lists gl_MaxVaryingFloats among the compatibility
    profile's constants only; 330 and 410 core still declare it."""
    source = "void main() { gl_FragColor = vec4(float(gl_MaxVaryingFloats)); }"
    assert_translates(source, {"450": "const int glx_MaxVaryingFloats = 32;\nvec4(float(glx_MaxVaryingFloats))",
                               "330": "vec4(float(gl_MaxVaryingFloats))"})


def test_vertex_only_gets_fragment_stage():
    result = translate({"a.vert": "void main() { gl_FrontColor = vec4(1.0); gl_Position = gl_Vertex; }"})
    assert result.generated == ["a.frag"]
    assert "glx_FragColor = glx_FrontColor;" in result.sources["a.frag"]
    assert result.manifest["stages"]["fragment"]["generated"] is True


def test_format_option_normalises():
    result = translate({"a.frag": "void main(){gl_FragColor=vec4(1.0);}"}, format=True)
    assert "glx_FragColor = vec4(1.0);" in result.sources["a.frag"]


def test_overlapping_edits_are_a_bug():
    with pytest.raises(OverlappingEdits):
        apply_edits("abcdef", [Edit(Span(0, 3), "x"), Edit(Span(2, 4), "y")])
    assert apply_edits("abc", [Edit(Span(1, 1), "1"), Edit(Span(1, 1), "2"), Edit(Span(1, 2), "B")]) == "a12Bc"


def test_does_not_compile():
    result = translate({"a.frag": "void main() { gl_FragColor = 1; }"})
    assert not result.ok and any(d.code == "M001" for d in result.diagnostics)
