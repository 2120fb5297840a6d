"""Several shaders of one stage translated as one source (merge_stages)."""

from __future__ import annotations

from glslx.translate import translate
from glslx.translate.merge import declaration_key
from glslx.translate.validate import validate

VERT = ("a.vert", "varying vec3 n; void main() { n = gl_Normal; gl_Position = gl_Vertex; }", "vertex")
MAIN = ("a.frag", "uniform vec4 tint;\nvarying vec3 n;\nvec4 shade(vec3 v);\n"
        "void main() { gl_FragColor = shade(n) * tint; }\n", "fragment")
SHADE = ("b.frag", "uniform vec4 tint;\nvarying vec3 n;\nvec4 shade(vec3 v);\n"
         "vec4 shade(vec3 v) { return vec4(v, 1.0) * tint.a; }\n", "fragment")


def test_es_merges_the_shaders_of_a_stage_into_one_source():
    result = translate([VERT, MAIN, SHADE], "300 es")
    assert result.ok, [d.message for d in result.diagnostics]
    assert sorted(result.sources) == ["a.frag", "a.vert"]
    text = result.sources["a.frag"]
    assert text.count("#version") == 1
    assert "vec4 shade(vec3 v) { return vec4(v, 1.0) * tint.a; }" in text
    assert validate([("vertex", result.sources["a.vert"]), ("fragment", text)]).ok


def test_repeated_uniforms_varyings_and_prototypes_are_declared_once():
    text = translate([VERT, MAIN, SHADE], "300 es").sources["a.frag"]
    assert text.count("uniform vec4 tint;") == 1
    assert text.count("in vec3 n;") == 1
    assert text.count("vec4 shade(vec3 v);") == 1


def test_generated_declarations_appear_once():
    other = ("b.frag", "vec4 half_colour() { return gl_Color * 0.5; }", "fragment")
    main = ("a.frag", "vec4 half_colour();\nvoid main() { gl_FragColor = half_colour() + gl_Color; }", "fragment")
    result = translate([main, other], "330 core", merge_stages=True)
    text = result.sources["a.frag"]
    assert text.count("in vec4 glx_FrontColor;") == 1
    assert text.count("out vec4 glx_FragColor;") == 1
    assert validate([(n.endswith(".vert") and "vertex" or "fragment", t) for n, t in result.sources.items()]).ok


def test_a_declaration_of_several_names_keeps_the_names_not_declared_before():
    first = ("a.frag", "uniform float a;\nfloat f();\nvoid main() { gl_FragColor = vec4(a + f()); }", "fragment")
    second = ("b.frag", "uniform float a, b;\nfloat f() { return b; }", "fragment")
    text = translate([first, second], "300 es").sources["a.frag"]
    assert "uniform float b;" in text and text.count("uniform float a") == 1


def test_manifest_says_which_inputs_were_merged_into_which_output():
    result = translate([VERT, MAIN, SHADE], "300 es")
    assert result.manifest["merged"] == [{"stage": "fragment", "output": "a.frag", "inputs": ["a.frag", "b.frag"]}]
    assert result.manifest["stages"]["fragment"]["files"] == ["a.frag"]
    assert result.merged == {"a.frag": ["a.frag", "b.frag"]}


def test_core_keeps_the_shaders_apart_unless_asked():
    result = translate([VERT, MAIN, SHADE], "330 core")
    assert sorted(result.sources) == ["a.frag", "a.vert", "b.frag"]
    assert "merged" not in result.manifest
    merged = translate([VERT, MAIN, SHADE], "330 core", merge_stages=True)
    assert sorted(merged.sources) == ["a.frag", "a.vert"]


def test_es_without_merging_is_refused():
    result = translate([VERT, MAIN, SHADE], "300 es", merge_stages=False)
    assert [d.code for d in result.diagnostics] == ["M011"]


def test_a_builtin_override_keeps_the_builtin_in_the_other_shader():
    first = ("a.frag", "float myfunc(float);\nfloat abs(float f) { return f - 1.0; }\n"
             "void main() { gl_FragColor = vec4(abs(1.0), myfunc(1.0), 0.0, 1.0); }\n", "fragment")
    second = ("b.frag", "float myfunc(float f) { return abs(f); }\n", "fragment")
    result = translate([first, second], "300 es")
    text = result.sources["a.frag"]
    assert "float glx_abs(float f)" in text and "vec4(glx_abs(1.0)" in text
    assert "return abs(f);" in text
    assert {"from": "abs", "to": "glx_abs", "kind": "function", "stages": ["fragment"]} in result.manifest["renamed"]


def test_the_macros_of_one_shader_do_not_reach_the_next():
    first = ("a.frag", "#define K 2.0\nfloat f();\nvoid main() { gl_FragColor = vec4(K * f()); }\n", "fragment")
    second = ("b.frag", "#define K 3.0\nfloat f() { return K; }\n", "fragment")
    result = translate([first, second], "300 es")
    assert result.ok, [d.message for d in result.diagnostics]
    assert "#undef K\n" in result.sources["a.frag"]


def test_the_highest_version_is_used_and_extensions_move_under_it():
    first = ("a.frag", "// first\nfloat f();\nvoid main() { gl_FragColor = vec4(f()); }\n", "fragment")
    second = ("b.frag", "#version 120\n#extension GL_ARB_shader_texture_lod : enable\n"
                        "uniform sampler2D t;\nfloat f() { return texture2DLod(t, vec2(0.5), 0.0).r; }\n", "fragment")
    result = translate([first, second], "330 core", merge_stages=True)
    assert result.ok, [d.message for d in result.diagnostics]
    text = result.sources["a.frag"]
    assert text.startswith("// first\n#version 330 core\n")
    assert "#extension" not in text  # core in 3.30: dropped, from where it was moved to


def test_a_diagnostic_in_a_merged_shader_points_at_its_input():
    first = ("a.frag", "float f();\nvoid main() { gl_FragColor = vec4(f()); }\n", "fragment")
    second = ("b.frag", "float f()\n{\n#ifdef NEVER\n    return gl_SecondaryColor.r;\n#endif\n    return 1.0;\n}\n",
              "fragment")
    result = translate([first, second], "300 es")
    [diagnostic] = [d for d in result.diagnostics if d.code == "M002"]
    assert diagnostic.source.path == "b.frag"
    assert diagnostic.location().line == 4


def test_shaders_that_do_not_compile_are_reported_as_themselves():
    first = ("a.frag", "float f();\nvoid main() { gl_FragColor = vec4(f()); }\n", "fragment")
    second = ("b.frag", "float f() { return 1; }\n", "fragment")
    result = translate([first, second], "300 es")
    assert not result.ok
    [error] = [d for d in result.diagnostics if d.code == "E057"]
    assert error.source.path == "b.frag" and error.location().line == 1
    [refusal] = [d for d in result.diagnostics if d.code == "M001"]
    assert refusal.message == "a.frag, b.frag do not compile as one fragment shader; not translated"


def test_merged_output_translates_to_itself():
    first = translate([VERT, MAIN, SHADE], "300 es")
    second = translate(list(first.sources.items()), "300 es")
    assert second.ok and second.sources == first.sources


def test_declarations_compare_token_by_token():
    assert declaration_key("uniform  vec4 tint ; // a") == declaration_key("uniform vec4 tint;")
    assert declaration_key("uniform vec4 tint;") != declaration_key("uniform vec3 tint;")


def test_a_name_renamed_by_the_merge_is_renamed_alike_in_other_stages():
    vert = ("a.vert", "float abs(float x) { return x; }\nvoid main() { gl_Position = gl_Vertex * abs(1.0); }\n",
            "vertex")
    first = ("a.frag", "float abs(float x) { return x; }\nfloat f();\nvoid main() { gl_FragColor = vec4(f(), abs(1.0), "
             "0.0, 1.0); }\n", "fragment")
    second = ("b.frag", "float f() { return abs(-1.0); }\n", "fragment")
    result = translate([vert, first, second], "300 es")
    assert result.ok, [d.message for d in result.diagnostics]
    assert "float glx_abs(float x)" in result.sources["a.vert"]
    assert result.manifest["renamed"] == [{"from": "abs", "to": "glx_abs", "kind": "function",
                                           "stages": ["fragment", "vertex"]}]


def test_unmerged_vertex_shaders_of_one_program_get_distinct_attribute_locations():
    import re

    from glslx.translate import translate

    lib = "attribute vec4 weight;\nvec4 weighted() { return weight * gl_Vertex; }\n"
    main = "attribute vec3 offset;\nattribute vec4 weight;\nvec4 weighted();\n" \
           "void main() { gl_Position = weighted() + vec4(offset, 0.0); }\n"
    result = translate([("lib.vert", lib, "vertex"), ("main.vert", main, "vertex")], "330 core",
                       merge_stages=False)
    assert result.ok
    found: dict[str, set[int]] = {}
    for text in (result.sources["lib.vert"], result.sources["main.vert"]):
        for location, name in re.findall(r"layout\(location = (\d+)\) in \w+ (\w+);", text):
            found.setdefault(name, set()).add(int(location))
    assert all(len(slots) == 1 for slots in found.values()), found  # one name, one location
    slots = [next(iter(v)) for v in found.values()]
    assert len(slots) == len(set(slots)), found  # no two inputs share a slot
    assert {"weight", "offset", "glx_Vertex"} <= set(found)
