"""Translating every configuration of a program and merging the edits
(glslx.translate.configurations): each configuration's translation must
compile in glslangValidator (strict, the target version) after the merge."""

from __future__ import annotations

import shutil

import pytest

from glslx.conventions import LIBRETRO
from glslx.diagnostics import Severity
from glslx.source_options import SourceOptions, for_driver
from glslx.translate import translate
from glslx.translate.validate import validate

needs_glslang = pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="glslangValidator missing")

VERT = """#version 120
attribute vec3 a_position;
#ifdef USE_MAP
attribute vec2 a_uv;
varying vec2 v_uv;
#endif
attribute vec4 a_color;
varying vec4 v_color;
void main() {
#ifdef USE_MAP
    v_uv = a_uv;
#endif
    v_color = a_color;
    gl_Position = gl_ModelViewProjectionMatrix * vec4(a_position, 1.0);
}
"""

FRAG = """#version 120
uniform sampler2D u_map;
#ifdef USE_MAP
varying vec2 v_uv;
#endif
varying vec4 v_color;
void main() {
    vec4 color = v_color;
#ifdef USE_MAP
    color *= texture2D(u_map, v_uv);
#endif
#ifdef USE_FOG
    color.rgb = mix(color.rgb, gl_Fog.color.rgb, 0.5);
#endif
    gl_FragColor = color;
}
"""


def _each_configuration_compiles(sources: dict[str, str], configurations: list[dict], target="330 core") -> None:
    for macros in configurations:
        options = SourceOptions(defines=tuple(macros.items()))
        stages = [("vertex" if name.endswith(".vert") else "fragment", for_driver(text, name, options))
                  for name, text in sources.items()]
        verdict = validate(stages)
        assert verdict.ok, f"{macros}: {verdict.detail}"


EVERY = [{}, {"USE_MAP": "1"}, {"USE_FOG": "1"}, {"USE_MAP": "1", "USE_FOG": "1"}]


def test_one_configuration_leaves_the_inactive_branches_as_M002():
    result = translate({"s.vert": VERT, "s.frag": FRAG}, "330 core")
    assert {d.code for d in result.diagnostics if d.is_error} == {"M002"}


@needs_glslang
def test_every_configuration_is_translated_and_each_compiles_after_the_merge():
    result = translate({"s.vert": VERT, "s.frag": FRAG}, "330 core", configurations="all")
    assert result.ok, [d.message for d in result.diagnostics]
    assert "attribute" not in result.sources["s.vert"] and "varying" not in result.sources["s.frag"]
    _each_configuration_compiles(result.sources, EVERY)
    assert [c["name"] for c in result.manifest["configurations"]] == ["default", "USE_MAP", "USE_FOG",
                                                                       "USE_MAP+USE_FOG"]


def test_identical_edits_of_several_configurations_are_made_once():
    result = translate({"s.vert": VERT, "s.frag": FRAG}, "330 core", configurations="all")
    assert result.sources["s.vert"].count("in vec3 a_position;") == 1
    assert result.sources["s.frag"].count("glx_FragColor = color;") == 1


def test_a_declaration_only_some_configurations_need_goes_under_their_guard():
    result = translate({"s.vert": VERT, "s.frag": FRAG}, "330 core", configurations="all")
    frag = result.sources["s.frag"]
    guard = frag.index("#if defined(USE_FOG)\n")
    assert "uniform" in frag[guard:frag.index("#endif", guard)]  # the fog state, for the fog configurations only


def test_a_vertex_input_has_one_location_in_every_configuration():
    result = translate({"s.vert": VERT, "s.frag": FRAG}, "330 core", configurations="all")
    vert = result.sources["s.vert"]
    # translated one configuration at a time, a_color is location 1 without the map and 2 with it
    assert vert.count("in vec4 a_color;") == 1 and "#if" not in vert.split("void main")[0].replace("#ifdef", "")
    seen = {}
    for configuration in result.manifest["configurations"]:
        for entry in configuration["interface"]["stages"]["vertex"]["inputs"]:
            assert seen.setdefault(entry["name"], entry["location"]) == entry["location"]
    assert seen["a_color"] != seen["a_uv"] and len(set(seen.values())) == len(seen)


COLORED_VERT = """#version 110
varying vec3 n;
void main() {{{comment}
#ifdef USE_COLOR
    gl_FrontColor = gl_Color;
#endif
    n = gl_NormalMatrix * gl_Normal;
    gl_Position = ftransform();
}}
"""
COLORED_FRAG = """#version 110
varying vec3 n;
void main() {
    vec4 c = vec4(normalize(n), 1.0);
#ifdef USE_COLOR
    c *= gl_Color;
#endif
    gl_FragColor = c;
}
"""


@needs_glslang
def test_edits_only_some_configurations_make_are_written_under_their_guard():
    result = translate({"c.vert": COLORED_VERT.format(comment=""), "c.frag": COLORED_FRAG}, "330 core",
                       configurations="all")
    vert = result.sources["c.vert"]
    # only the configuration with colour clamps gl_FrontColor after main, so only it renames main
    assert "#if defined(USE_COLOR)\nvoid glx_main() {\n#else\nvoid main() {\n#endif\n" in vert
    assert "#if defined(USE_COLOR)\n\nvoid main()\n{\n    glx_main();\n" in vert
    _each_configuration_compiles(result.sources, [{}, {"USE_COLOR": "1"}])


def test_differing_edits_on_lines_a_comment_runs_past_are_M050_naming_both_spans():
    vert = COLORED_VERT.format(comment=" /* the body:\n   colour, normal, position */")
    result = translate({"c.vert": vert, "c.frag": COLORED_FRAG}, "330 core", configurations="all")
    conflicts = [d for d in result.diagnostics if d.code == "M050"]
    assert conflicts and not result.ok and result.sources == {}
    assert conflicts[0].labels and conflicts[0].source.path == "c.vert"
    assert vert[conflicts[0].span.start:conflicts[0].span.end] == "main"


def test_a_configuration_that_does_not_compile_is_a_note_and_its_branch_is_left_as_is():
    frag = FRAG.replace("#ifdef USE_FOG\n", "#ifdef BROKEN\n    color.rgb = undeclared;\n#endif\n#ifdef USE_FOG\n")
    result = translate({"s.vert": VERT, "s.frag": frag}, "330 core", configurations="all")
    notes = [d for d in result.diagnostics if d.code == "M051"]
    assert result.ok and notes and all(d.severity == Severity.NOTE for d in notes)
    assert "color.rgb = undeclared;" in result.sources["s.frag"]
    assert notes[0].message.startswith("configurations BROKEN, USE_MAP+BROKEN, BROKEN+USE_FOG, USE_MAP+BROKEN+USE_FOG do not compile")


def test_legacy_code_no_configuration_makes_active_is_still_M002():
    frag = FRAG.replace("    gl_FragColor = color;", "#if 0\n    gl_FragColor = gl_SecondaryColor;\n#endif\n"
                        "    gl_FragColor = color;")
    result = translate({"s.vert": VERT, "s.frag": frag}, "330 core", configurations="all")
    assert [d.code for d in result.diagnostics if d.is_error] == ["M002"]


ONE_FILE = """#version 120
#pragma parameter STRENGTH "Strength" 0.5 0.0 1.0 0.1
varying vec2 uv;
#if defined(VERTEX)
void main() {
    uv = gl_MultiTexCoord0.xy;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
#elif defined(FRAGMENT)
uniform sampler2D Texture;
#ifdef PARAMETER_UNIFORM
uniform float STRENGTH;
#else
#define STRENGTH 0.5
#endif
void main() {
    gl_FragColor = texture2D(Texture, uv) * STRENGTH;
}
#endif
"""


@needs_glslang
def test_a_one_file_program_translates_to_one_file_that_works_with_either_stage_macro():
    result = translate([("crt.glsl", ONE_FILE, None)], "330 core", configurations="auto")
    assert result.ok, [d.message for d in result.diagnostics]
    (name, text), = result.sources.items()
    assert name == "crt.glsl"
    # the shared varying is `out` for the vertex build and `in` for the fragment build
    assert "#if defined(VERTEX)\nout vec2 uv;\n#else\nin vec2 uv;\n#endif\n" in text
    stages = []
    for build in LIBRETRO.builds:
        stages.append((build.stage, for_driver(text, name, SourceOptions(defines=build.defines))))
    verdict = validate(stages)
    assert verdict.ok, verdict.detail


def test_given_variants_are_the_configurations_translated():
    from glslx.variants import Variant

    result = translate({"s.vert": VERT, "s.frag": FRAG}, "330 core",
                       configurations=[Variant("plain", ()), Variant("mapped", (("USE_MAP", "1"),))])
    # USE_FOG is in neither: its branch stays inactive everywhere, and its legacy code is M002
    assert [d.code for d in result.diagnostics if d.is_error] == ["M002"]


def test_legacy_code_only_a_configuration_that_does_not_compile_makes_active_is_left_without_M002():
    frag = FRAG.replace("#ifdef USE_FOG\n", "#ifdef BROKEN\n    color.rgb = undeclared * gl_SecondaryColor.rgb;\n#endif\n"
                        "#ifdef USE_FOG\n")
    result = translate({"s.vert": VERT, "s.frag": frag}, "330 core", configurations="all")
    assert result.ok, [d.message for d in result.diagnostics if d.is_error]
    assert "undeclared * gl_SecondaryColor.rgb" in result.sources["s.frag"]
    assert any(d.code == "M051" for d in result.diagnostics)


def test_shaders_of_a_stage_that_merge_differently_per_configuration_are_M050():
    first = "#version 100\nprecision mediump float;\nuniform vec4 c;\nvec4 tint();\nvoid main() { gl_FragColor = tint(); }\n"
    second = ("#version 100\nprecision mediump float;\n#ifdef USE_C\nuniform vec4 c;\n#endif\n"
              "vec4 tint() {\n#ifdef USE_C\n    return c;\n#else\n    return vec4(1.0);\n#endif\n}\n")
    result = translate([("a.frag", first, "fragment"), ("b.frag", second, "fragment")], "300 es",
                       configurations="all")
    assert not result.ok
    assert any(d.code == "M050" and "merge into a different text" in d.message for d in result.diagnostics)


@needs_glslang
def test_a_generated_stage_that_differs_per_configuration_is_written_under_guards():
    frag = ("#version 120\nuniform sampler2D map;\nvoid main() {\n    vec4 c = gl_Color;\n#ifdef USE_MAP\n"
            "    c *= texture2D(map, gl_TexCoord[0].st);\n#endif\n    gl_FragColor = c;\n}\n")
    result = translate({"m.frag": frag}, "330 core", configurations="all")
    assert result.ok, [d.message for d in result.diagnostics]
    assert result.generated == ["m.vert"] and "#if !defined(USE_MAP)\n" in result.sources["m.vert"]
    _each_configuration_compiles(result.sources, [{}, {"USE_MAP": "1"}])


def test_when_no_configuration_compiles_each_error_is_reported_once():
    frag = "#version 120\nvoid main() {\n#ifdef USE_X\n#endif\n    gl_FragColor = undeclared;\n}\n"
    result = translate({"m.frag": frag}, "330 core", configurations="all")
    errors = [d for d in result.diagnostics if d.code == "E001"]
    assert len(errors) == 1 and not result.ok


def test_a_declaration_only_a_configuration_that_does_not_compile_makes_active_is_left_whole():
    vert = VERT.replace("void main() {", "#ifdef USE_FOG\nvarying float v_fog;\n#endif\nvoid main() {")
    frag = FRAG.replace("gl_Fog.color.rgb, 0.5)", "gl_Fog.color.rgb, fogAmount)")  # fog: a misspelt name
    result = translate({"s.vert": vert, "s.frag": frag}, "330 core", configurations="all")
    assert result.ok, [d.message for d in result.diagnostics if d.is_error]  # no M014 `#endif without #if`
    assert "#ifdef USE_FOG\nvarying float v_fog;\n#endif\n" in result.sources["s.vert"]
    notes = [d for d in result.diagnostics if d.code == "M051"]
    assert len(notes) == 1 and notes[0].message.startswith("configurations USE_FOG, USE_MAP+USE_FOG do not")


def test_format_of_several_configurations_is_a_note_and_keeps_the_layout():
    result = translate({"s.vert": VERT, "s.frag": FRAG}, "330 core", configurations="all", format=True)
    assert result.ok and any(d.code == "M052" for d in result.diagnostics)
    assert "#ifdef USE_MAP" in result.sources["s.frag"]
