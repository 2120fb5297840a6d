"""1D textures as 2D textures of height 1 (textures_1d_as_2d; always for ES)."""

from __future__ import annotations

import pytest

from glslx.translate import translate
from glslx.translate.validate import validate

FRAG_HEAD = "uniform sampler1D t;\nuniform sampler1DShadow s;\nvarying vec4 p;\n"


@pytest.mark.parametrize("call, helper", [
    ("texture1D(t, p.x)", "return texture(p0, vec2(p1, 0.5));"),
    ("texture1D(t, p.x, 1.0)", "return texture(p0, vec2(p1, 0.5), p2);"),
    ("texture1DProj(t, p.xy)", "return textureProj(p0, vec3(p1.x, 0.5 * p1.y, p1.y));"),
    ("texture1DProj(t, p, 1.0)", "return textureProj(p0, vec3(p1.x, 0.5 * p1.w, p1.w), p2);"),
    ("shadow1D(s, p.xyz)", "return vec4(vec3(texture(p0, vec3(p1.x, 0.5, p1.z))), 1.0);"),
    ("shadow1D(s, p.xyz, 1.0)", "return vec4(vec3(texture(p0, vec3(p1.x, 0.5, p1.z), p2)), 1.0);"),
    ("shadow1DProj(s, p)", "return vec4(vec3(textureProj(p0, vec4(p1.x, 0.5 * p1.w, p1.z, p1.w))), 1.0);"),
    ("shadow1DProj(s, p, 1.0)",
     "return vec4(vec3(textureProj(p0, vec4(p1.x, 0.5 * p1.w, p1.z, p1.w), p2)), 1.0);"),
])
@pytest.mark.parametrize("target", ["300 es", "330 core"])
def test_fragment_lookups_sample_the_middle_of_the_one_row(call, helper, target):
    source = FRAG_HEAD + f"void main() {{ gl_FragColor = {call}; }}\n"
    result = translate({"a.frag": source}, target, textures_1d_as_2d=True)
    assert result.ok, [d.message for d in result.diagnostics]
    text = result.sources["a.frag"]
    assert helper in text
    assert "uniform sampler2D t;" in text and "uniform sampler2DShadow s;" in text
    assert "sampler1D" not in text
    assert validate([("fragment", text), ("vertex", result.sources["a.vert"])]).ok


@pytest.mark.parametrize("call, helper", [
    ("texture1DLod(t, p.x, 0.0)", "return textureLod(p0, vec2(p1, 0.5), p2);"),
    ("texture1DProjLod(t, p.xy, 0.0)", "return textureProjLod(p0, vec3(p1.x, 0.5 * p1.y, p1.y), p2);"),
    ("texture1DProjLod(t, p, 0.0)", "return textureProjLod(p0, vec3(p1.x, 0.5 * p1.w, p1.w), p2);"),
    ("shadow1DLod(s, p.xyz, 0.0)", "return vec4(vec3(textureLod(p0, vec3(p1.x, 0.5, p1.z), p2)), 1.0);"),
    ("shadow1DProjLod(s, p, 0.0)",
     "return vec4(vec3(textureProjLod(p0, vec4(p1.x, 0.5 * p1.w, p1.z, p1.w), p2)), 1.0);"),
])
@pytest.mark.parametrize("target", ["300 es", "330 core"])
def test_explicit_lod_lookups_in_the_vertex_stage(call, helper, target):
    source = ("uniform sampler1D t;\nuniform sampler1DShadow s;\nattribute vec4 p;\n"
              f"void main() {{ gl_Position = {call}; }}\n")
    result = translate({"a.vert": source}, target, textures_1d_as_2d=True)
    assert result.ok, [d.message for d in result.diagnostics]
    text = result.sources["a.vert"]
    assert helper in text
    assert validate([("vertex", text), ("fragment", result.sources["a.frag"])]).ok


def test_es_always_rewrites_1d_textures():
    result = translate({"a.frag": FRAG_HEAD + "void main() { gl_FragColor = texture1D(t, p.x); }"}, "300 es")
    assert result.ok and "glx_texture1D(t, p.x)" in result.sources["a.frag"]
    assert "precision highp sampler2DShadow;" in result.sources["a.frag"]


def test_core_keeps_1d_textures_unless_asked():
    result = translate({"a.frag": FRAG_HEAD + "void main() { gl_FragColor = texture1D(t, p.x); }"}, "330 core")
    assert "uniform sampler1D t;" in result.sources["a.frag"] and "texture(t, p.x)" in result.sources["a.frag"]


def test_manifest_marks_samplers_that_need_a_2d_texture_of_height_1():
    source = ("struct P { sampler1D colours; float scale; };\nuniform P palette;\nuniform sampler1D ramps[2];\n"
              "void main() { gl_FragColor = texture1D(palette.colours, 0.5) * texture1D(ramps[1], 0.5); }\n")
    result = translate({"a.frag": source}, "300 es")
    uniforms = result.manifest["stages"]["fragment"]["uniforms"]
    assert {"name": "palette.colours", "kind": "uniform", "type": "sampler2D", "declared": "sampler1D",
            "texture": "2D, height 1"} in uniforms
    assert {"name": "ramps", "kind": "uniform", "type": "sampler2D[2]", "declared": "sampler1D[2]",
            "texture": "2D, height 1"} in uniforms
    assert any("height 1" in note for note in result.manifest["notes"])


def test_user_functions_taking_a_1d_sampler_take_a_2d_one():
    source = ("uniform sampler1D t;\nvec4 f(sampler1D s) { return texture1D(s, 0.25); }\n"
              "void main() { gl_FragColor = f(t); }\n")
    text = translate({"a.frag": source}, "300 es").sources["a.frag"]
    assert "vec4 f(sampler2D s) { return glx_texture1D(s, 0.25); }" in text


def test_1d_lookup_in_a_macro_is_respelled_at_its_definition():
    source = "#define LOOK(s, x) texture1D(s, x)\nuniform sampler1D t;\nvoid main() { gl_FragColor = LOOK(t, 0.5); }\n"
    text = translate({"a.frag": source}, "300 es").sources["a.frag"]
    assert "#define LOOK(s, x) glx_texture1D(s, x)" in text


def test_1d_lookup_in_an_inactive_branch_is_translated():
    source = ("uniform sampler1D t;\nvoid main() {\n#ifdef NEVER\n    gl_FragColor = texture1DProj(t, vec2(0.5));\n"
              "#endif\n    gl_FragColor = vec4(1.0);\n}\n")
    result = translate({"a.frag": source}, "300 es")
    assert result.ok, [d.message for d in result.diagnostics]
    text = result.sources["a.frag"]
    assert "gl_FragColor" not in text.replace("glx_FragColor", "")
    assert "    glx_FragColor = glx_texture1DProj(t, vec2(0.5));" in text
    assert "vec4 glx_texture1DProj(sampler2D p0, vec2 p1)" in text
