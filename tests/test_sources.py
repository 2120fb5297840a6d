"""Real-world sources: dialect selection, -D/-U, #include, preludes (issue 18, items 1 and 2)."""

import os
import textwrap

import pytest

from glslx import api
from glslx.cli import main
from glslx.diagnostics import relocate, render_full
from glslx.source_options import OptionError, SourceOptions, parse_version

WEB_FRAG = """\
precision mediump float;
varying vec2 vUv;
uniform sampler2D map;
void main() {
    gl_FragColor = texture2D(map, vUv);
}
"""
WEB_VERT = """\
attribute vec3 position;
attribute vec2 uv;
varying vec2 vUv;
uniform mat4 mvp;
void main() {
    vUv = uv;
    gl_Position = mvp * vec4(position, 1.0);
}
"""
COMPAT_FRAG = """\
#ifdef GL_ES
precision mediump float;
#endif
varying vec2 vUv;
void main() { gl_FragColor = vec4(vUv, 0.0, 1.0); }
"""


def write(directory, name, text):
    path = os.path.join(str(directory), name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as handle:
        handle.write(textwrap.dedent(text))
    return path


def run(args, capsys):
    code = main(args)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def codes(diagnostics):
    return [d.code for d in diagnostics]


# -- dialect -----------------------------------------------------------------


def test_a_file_without_version_that_uses_precision_is_read_as_es_with_a_note():
    found = api.check(WEB_FRAG, "web.frag", "fragment")
    assert codes(found) == ["P080"]
    assert found[0].severity.name == "NOTE"
    assert api.parse(WEB_FRAG, "web.frag", "fragment").version == parse_version("100")


def test_a_gl_es_compatibility_block_stays_desktop_without_a_note():
    front = api.parse(COMPAT_FRAG, "c.frag", "fragment")
    assert not front.diagnostics
    assert str(front.version) == "110"


def test_default_version_110_reads_precision_as_desktop_and_fails():
    found = api.check(WEB_FRAG, "web.frag", "fragment", SourceOptions.build(default_version="110"))
    assert "S001" in codes(found) and "P080" not in codes(found)


def test_default_version_100_reads_es_without_a_note():
    options = SourceOptions.build(default_version="100")
    assert api.check(WEB_FRAG, "web.frag", "fragment", options) == []
    assert api.parse(COMPAT_FRAG, "c.frag", "fragment", options).version.is_es


def test_check_links_a_webgl_pair_as_es_when_only_the_fragment_shader_has_precision(tmp_path, capsys):
    vert, frag = write(tmp_path, "web.vert", WEB_VERT), write(tmp_path, "web.frag", WEB_FRAG)
    code, out, _ = run(["check", "--output-format", "concise", vert, frag], capsys)
    assert code == 0, out
    assert "L042" not in out
    assert out.count("P080") == 2
    assert "as " + frag + " of the same program is" in out


def test_default_version_on_the_command_line_wins_over_detection(tmp_path, capsys):
    vert, frag = write(tmp_path, "web.vert", WEB_VERT), write(tmp_path, "web.frag", WEB_FRAG)
    code, out, _ = run(["check", "--output-format", "concise", "--default-version", "100", vert, frag], capsys)
    assert code == 0 and "P080" not in out
    code, out, _ = run(["check", "--output-format", "concise", "--default-version", "110", vert, frag], capsys)
    assert code == 1 and "S001" in out


def test_default_version_from_the_configuration_and_per_glob(tmp_path, capsys):
    write(tmp_path, "glslx.toml", """\
        default-version = "110"
        [per-file-options]
        "webgl/*" = { default-version = "100" }
        """)
    desktop = write(tmp_path, "desk/web.frag", WEB_FRAG)
    webgl = write(tmp_path, "webgl/web.frag", WEB_FRAG)
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", desktop, webgl], capsys)
    assert code == 1
    assert "desk/web.frag:1:19: error: S001" in out
    assert "webgl/web.frag" not in out


def test_a_bad_default_version_is_a_usage_error(tmp_path, capsys):
    frag = write(tmp_path, "web.frag", WEB_FRAG)
    code, _, err = run(["check", "--default-version", "99", frag], capsys)
    assert code == 2 and "unsupported GLSL version" in err
    write(tmp_path, "glslx.toml", 'default-version = ["100"]\n')
    code, _, err = run(["check", frag], capsys)
    assert code == 2 and "default-version must be a version" in err


# -- macros ------------------------------------------------------------------

USE_MAP = """\
varying vec2 vUv;
#ifdef USE_MAP
uniform sampler2D map;
#endif
void main() {
#ifdef USE_MAP
    gl_FragColor = texture2D(map, vUv) * float(LIGHTS);
#else
    gl_FragColor = vec4(vUv, 0.0, 1.0) * float(LIGHTS);
#endif
}
"""


def test_defines_select_the_active_branch_and_undefines_remove_them():
    assert codes(api.check(USE_MAP, "m.frag", "fragment")) == ["E001"]  # LIGHTS undefined
    options = SourceOptions.build(defines=["USE_MAP", "LIGHTS=3"])
    front = api.parse(USE_MAP, "m.frag", "fragment", options)
    assert not front.diagnostics and "texture2D" in front.preprocessed.text
    front = api.parse(USE_MAP, "m.frag", "fragment", SourceOptions.build(defines=["USE_MAP", "LIGHTS=3"],
                                                                        undefines=["USE_MAP"]))
    assert not front.diagnostics and "texture2D" not in front.preprocessed.text


def test_define_and_undefine_on_the_command_line_and_in_the_configuration(tmp_path, capsys):
    frag = write(tmp_path, "m.frag", USE_MAP)
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", frag], capsys)
    assert code == 1 and "E001" in out
    code, out, _ = run(["check", "--no-link", "-D", "LIGHTS=2", "-DUSE_MAP", frag], capsys)
    assert code == 0, out
    write(tmp_path, "glslx.toml", "defines = { LIGHTS = 4 }\n")
    code, out, _ = run(["check", "--no-link", frag], capsys)
    assert code == 0, out
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", "-U", "LIGHTS", frag], capsys)
    assert code == 1 and "E001" in out


@pytest.mark.parametrize("bad", ["1X", "GL_ES", "__VERSION__", "A-B", ""])
def test_a_malformed_define_is_a_usage_error(tmp_path, capsys, bad):
    frag = write(tmp_path, "m.frag", USE_MAP)
    code, _, err = run(["check", "-D", bad, frag], capsys)
    assert code == 2 and ("macro name" in err or "predefined" in err)
    with pytest.raises(OptionError):
        SourceOptions.build(defines=[bad])


# -- #include ----------------------------------------------------------------

LIGHTING = """\
// shared lighting helpers
float lambert(vec3 n, vec3 l) {
    return max(0.0, dot(n, l));
}
"""
LIT = """\
#version 120
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"
varying vec3 vNormal;
void main() {
    gl_FragColor = vec4(vec3(lambert(normalize(vNormal), vec3(0.0, 0.0, 1.0))), 1.0);
}
"""


def test_include_reads_the_file_next_to_the_includer(tmp_path):
    write(tmp_path, "lighting.glsl", LIGHTING)
    frag = write(tmp_path, "lit.frag", LIT)
    assert api.check(LIT, frag, "fragment") == []


def test_an_error_in_an_included_file_names_that_file_with_an_included_from_label(tmp_path):
    write(tmp_path, "inc/lighting.glsl", LIGHTING + "vec3 broken() { return nowhere; }\n")
    frag = write(tmp_path, "lit.frag", LIT)
    found = api.check(LIT, frag, "fragment", SourceOptions.build(include_dirs=[str(tmp_path / "inc")]))
    assert codes(found) == ["E001"]
    diagnostic = found[0]
    assert diagnostic.source.path == str(tmp_path / "inc" / "lighting.glsl")
    assert diagnostic.source.location(diagnostic.span.start).line == 5
    assert diagnostic.source.slice(diagnostic.span) == "nowhere"
    [label] = diagnostic.labels
    assert label.message == f"included from {frag}" and label.source.path == frag
    assert label.source.location(label.span.start).line == 3
    assert relocate(diagnostic) is diagnostic
    assert "::: " + frag + ":3:1" in render_full(diagnostic)


def test_nested_includes_label_every_include_line(tmp_path):
    write(tmp_path, "a.glsl", '#include "b.glsl"\n')
    write(tmp_path, "b.glsl", "float f() { return missing; }\n")
    text = '#extension GL_GOOGLE_include_directive : enable\n#include "a.glsl"\nvoid main() {}\n'
    frag = write(tmp_path, "n.frag", text)
    [diagnostic] = api.check(text, frag, "fragment")
    assert diagnostic.source.path.endswith("b.glsl")
    assert [lab.message for lab in diagnostic.labels] == [f"included from {tmp_path / 'a.glsl'}",
                                                         f"included from {frag}"]


def test_macros_defined_in_an_included_file_are_used_in_the_includer(tmp_path):
    write(tmp_path, "defs.glsl", "#ifndef DEFS\n#define DEFS\n#define TINT vec4(1.0, 0.5, 0.0, 1.0)\n#endif\n")
    text = ('#extension GL_GOOGLE_include_directive : require\n#include "defs.glsl"\n#include "defs.glsl"\n'
            'void main() { gl_FragColor = TINT; }\n')
    frag = write(tmp_path, "t.frag", text)
    assert api.check(text, frag, "fragment") == []


def test_missing_include_cycle_and_missing_extension_are_diagnostics(tmp_path):
    text = '#extension GL_GOOGLE_include_directive : require\n#include "nothere.glsl"\nvoid main() {}\n'
    frag = write(tmp_path, "m.frag", text)
    [missing] = api.check(text, frag, "fragment")
    assert missing.code == "P081" and "-I DIR" in missing.help
    write(tmp_path, "self.glsl", '#include "other.glsl"\n')
    write(tmp_path, "other.glsl", '#include "self.glsl"\n')
    text = '#extension GL_GOOGLE_include_directive : require\n#include "self.glsl"\nvoid main() {}\n'
    frag = write(tmp_path, "c.frag", text)
    [cycle] = api.check(text, frag, "fragment")
    assert cycle.code == "P082" and "self.glsl -> " in cycle.message and cycle.source.path.endswith("other.glsl")
    write(tmp_path, "lighting.glsl", LIGHTING)
    text = LIT.replace("#extension GL_GOOGLE_include_directive : require\n", "")
    frag = write(tmp_path, "x.frag", text)
    assert codes(api.check(text, frag, "fragment")) == ["P083"]


def test_angle_includes_search_only_the_include_directories(tmp_path):
    write(tmp_path, "lighting.glsl", LIGHTING)
    text = LIT.replace('"lighting.glsl"', "<lighting.glsl>")
    frag = write(tmp_path, "lit.frag", text)
    assert "P081" in codes(api.check(text, frag, "fragment"))
    assert api.check(text, frag, "fragment", SourceOptions.build(include_dirs=[str(tmp_path)])) == []


def test_check_takes_include_dirs_from_the_command_line_and_the_configuration(tmp_path, capsys):
    write(tmp_path, "shaders/include/lighting.glsl", LIGHTING)
    frag = write(tmp_path, "shaders/lit.frag", LIT)
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", frag], capsys)
    assert code == 1 and "P081" in out
    code, out, _ = run(["check", "--no-link", "-I", str(tmp_path / "shaders" / "include"), frag], capsys)
    assert code == 0, out
    write(tmp_path, "glslx.toml", 'include-dirs = ["shaders/include"]\n')
    code, out, _ = run(["check", "--no-link", frag], capsys)
    assert code == 0, out


# -- preludes ----------------------------------------------------------------

PRELUDE = """\
precision highp float;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
attribute vec3 position;
"""


def test_a_prelude_declares_what_the_source_uses_and_errors_in_it_name_it(tmp_path, capsys):
    prelude = write(tmp_path, "prefix.vert.glsl", PRELUDE)
    vert = write(tmp_path, "m.vert", "void main() { gl_Position = projectionMatrix * modelViewMatrix * "
                                     "vec4(position, 1.0); }\n")
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", vert], capsys)
    assert code == 1 and "E001" in out
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", "--prelude", prelude, vert], capsys)
    assert code == 0, out
    assert f"{prelude}:1:1: note: P080" in out  # the prelude's precision line makes the program ES
    write(tmp_path, "bad.glsl", "uniform vec3 oops = 1;\n")
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", "--prelude",
                        str(tmp_path / "bad.glsl"), "--prelude", prelude, vert], capsys)
    assert code == 1 and str(tmp_path / "bad.glsl") + ":1:" in out


def test_a_prelude_comes_after_the_sources_version(tmp_path):
    text = "#version 120\nvoid main() { gl_Position = projectionMatrix * vec4(position, 1.0); }\n"
    options = SourceOptions.build(default_version=None,
                                  preludes=[("p.glsl", "uniform mat4 projectionMatrix;\nattribute vec3 position;\n")])
    front = api.parse(text, "v.vert", "vertex", options)
    assert not front.diagnostics and str(front.version) == "120"


def test_an_unreadable_prelude_is_a_usage_error(tmp_path, capsys):
    vert = write(tmp_path, "m.vert", "void main() { gl_Position = vec4(0.0); }\n")
    code, _, err = run(["check", "--prelude", str(tmp_path / "none.glsl"), vert], capsys)
    assert code == 2 and "cannot read prelude" in err


# -- translate ---------------------------------------------------------------


def test_translate_reads_sources_with_the_same_options(tmp_path, capsys):
    frag = write(tmp_path, "m.frag", USE_MAP)
    vert = write(tmp_path, "m.vert", "varying vec2 vUv;\nvoid main() { vUv = gl_MultiTexCoord0.xy; "
                                     "gl_Position = ftransform(); }\n")
    code, _, err = run(["translate", vert, frag], capsys)
    assert code == 1 and "E001" in err
    code, out, err = run(["translate", "-D", "LIGHTS=2", vert, frag], capsys)
    assert code == 0, err
    assert "fragColor" in out or "glx_FragColor" in out


def test_translate_of_a_webgl_pair_reads_both_as_es(tmp_path, capsys):
    vert, frag = write(tmp_path, "web.vert", WEB_VERT), write(tmp_path, "web.frag", WEB_FRAG)
    code, out, err = run(["translate", "--target", "300 es", vert, frag], capsys)
    assert code == 0, err
    assert out.count("#version 300 es") == 2


def test_translate_reports_a_legacy_construct_inside_an_included_file(tmp_path, capsys):
    write(tmp_path, "color.glsl", "void paint() { gl_FragColor = vec4(1.0); }\n")
    frag = write(tmp_path, "p.frag", '#version 120\n#extension GL_GOOGLE_include_directive : require\n'
                                     '#include "color.glsl"\nvoid main() { paint(); }\n')
    code, _, err = run(["translate", frag], capsys)
    assert code == 1
    assert "M019" in err and "color.glsl" in err


# -- shader-test and the GL back end's driver text ----------------------------

SHADER_TEST = """\
[require]
GLSL >= 1.10

[vertex shader passthrough]

[fragment shader]
void main() { gl_FragColor = COLOR; }

[test]
draw rect -1 -1 2 2
probe all rgba 0.0 1.0 0.0 1.0
"""


def test_shader_test_takes_defines(tmp_path, capsys):
    test = write(tmp_path, "d.shader_test", SHADER_TEST)
    code, out, _ = run(["shader-test", test], capsys)
    assert code == 1 and "`COLOR` is not declared" in out
    code, out, _ = run(["shader-test", "-D", "COLOR=vec4(0.0, 1.0, 0.0, 1.0)", test], capsys)
    assert code == 0 and "PASS" in out


def test_the_driver_text_has_the_defines_after_version_and_the_includes_expanded(tmp_path):
    from glslx.source_options import for_driver

    write(tmp_path, "inc/f.glsl", "#extension GL_GOOGLE_include_directive : enable\n#include \"g.glsl\"\nfloat f();\n")
    write(tmp_path, "inc/g.glsl", "float g();\n")
    text = "#version 330 core\n#extension GL_GOOGLE_include_directive : require\n#include <f.glsl>\nvoid main() {}\n"
    options = SourceOptions.build(defines=["A=2"], include_dirs=[str(tmp_path / "inc")])
    assert for_driver(text, str(tmp_path / "m.frag"), options) == (
        "#version 330 core\n#define A 2\n\n\nfloat g();\nfloat f();\nvoid main() {}\n")
    assert for_driver(text, "m.frag", None) == text
    commented = "// a comment\n/* and a block */\n#version 330 core\nvoid main() {}\n"
    assert for_driver(commented, "m.frag", options) == (
        "// a comment\n/* and a block */\n#version 330 core\n#define A 2\nvoid main() {}\n")


def test_the_driver_text_puts_the_given_preludes_after_version_and_the_defines():
    from glslx.source_options import for_driver

    options = SourceOptions.build(defines=["A"], preludes=[("p.glsl", "attribute vec3 position;\n")])
    translated = options.with_preludes({"p.glsl": "in vec3 position;"})
    text = "#version 330 core\nvoid main() { gl_Position = vec4(position, A); }\n"
    assert for_driver(text, "m.vert", translated) == (
        "#version 330 core\n#define A 1\nin vec3 position;\nvoid main() { gl_Position = vec4(position, A); }\n")
    assert options.with_preludes({"other.glsl": "x"}) == options


# -- single-file programs (glslx.conventions) ---------------------------------

ONE_FILE = """\
#pragma parameter GAIN "Gain" 1.0 0.0 2.0 0.1
#if defined(VERTEX)
attribute vec4 VertexCoord;
varying vec2 uv;
uniform mat4 MVPMatrix;
void main() { uv = VertexCoord.xy; gl_Position = MVPMatrix * VertexCoord; }
#elif defined(FRAGMENT)
varying vec2 uv;
#ifdef PARAMETER_UNIFORM
uniform float GAIN;
#else
#define GAIN 1.0
#endif
void main() { gl_FragColor = vec4(uv * GAIN, 0.0, 1.0); }
#endif
"""


def test_a_libretro_file_is_checked_and_linked_as_one_program(tmp_path, capsys):
    path = write(tmp_path, "pass.glsl", ONE_FILE)
    code, out, err = run(["check", path], capsys)
    assert code == 0, out + err
    broken = write(tmp_path, "broken.glsl", ONE_FILE.replace("varying vec2 uv;\n#ifdef", "varying vec3 uv;\n#ifdef")
                   .replace("vec4(uv * GAIN, 0.0, 1.0)", "vec4(uv * GAIN, 1.0)"))
    code, out, _ = run(["check", "--output-format", "concise", broken], capsys)
    assert code == 1 and "L002" in out  # the stages' varyings are linked


def test_a_finding_of_one_build_names_it_and_shared_findings_are_reported_once(tmp_path, capsys):
    text = ("#if defined(VERTEX)\nvoid main() { gl_Position = vec4(0.0); }\n#elif defined(FRAGMENT)\n"
            "void main() { gl_FragColor = vec4(helper()); }\n#endif\n")
    shared = "float helper() { return gl_FragCoord.x + missing; }\n"
    path = write(tmp_path, "s.glsl", shared + text.replace("#if defined(VERTEX)", "#if defined(VERTEX)"))
    code, out, _ = run(["check", "--output-format", "concise", path], capsys)
    assert code == 1
    assert out.count("E001") == 1  # `missing`: the same finding in both builds
    assert "E009 `gl_FragCoord` is not available in vertex shaders [VERTEX]" in out


def test_a_uniform_each_stage_declares_and_one_reads_is_used_in_a_single_file_program(tmp_path, capsys):
    """GL 2.0 §2.15.3: a uniform is active when the program accesses it in
    any stage; the libretro files declare the size uniforms in both
    sections, and only the one neither section reads is flagged."""
    text = ("#if defined(VERTEX)\nattribute vec4 VertexCoord;\nuniform vec2 TextureSize;\nuniform vec2 Unused;\n"
            "void main() { gl_Position = VertexCoord; }\n#elif defined(FRAGMENT)\nuniform vec2 TextureSize;\n"
            "uniform vec2 Unused;\nvoid main() { gl_FragColor = vec4(TextureSize, 0.0, 1.0); }\n#endif\n")
    path = write(tmp_path, "sizes.glsl", text)
    code, out, _ = run(["check", "--output-format", "concise", path], capsys)
    assert code == 1
    assert "TextureSize" not in out
    assert out.count("W006 uniform `Unused` is never read") == 2, out


def test_conventions_recognise_their_files_and_parameters():
    from glslx.conventions import convention_for, parameters

    assert convention_for("x.glsl", ONE_FILE).name == "libretro"
    assert convention_for("x.glsl", "#ifdef VERTEX_SHADER\n#endif\n#ifdef FRAGMENT_SHADER\n#endif\n").name == \
        "stage-macros"
    assert convention_for("x.glsl", "#ifdef VERTEX\n#endif\n") is None
    [gain] = parameters(ONE_FILE)
    assert (gain.name, gain.label, gain.initial, gain.maximum, gain.step) == ("GAIN", "Gain", 1.0, 2.0, 0.1)


def test_an_ordinary_glsl_file_still_needs_a_stage(tmp_path, capsys):
    path = write(tmp_path, "plain.glsl", "void main() {}\n")
    code, out, _ = run(["check", path], capsys)
    assert code == 1 and "X020" in out and "cannot tell the stage" in out


# -- variants and --all-configurations ------------------------------------------

UBER = """\
#version 120
varying vec2 uv;
#ifdef USE_MAP
uniform sampler2D map;
#endif
void main() {
    vec4 color = vec4(uv, 0.0, 1.0);
#ifdef USE_MAP
    color *= texture2D(map, uvv);
#endif
#if defined(USE_FOG) && !defined(USE_MAP)
    color.rgb *= 0.5;
#ifdef USE_MAP
    color = vec4(0.0);
#endif
#endif
    gl_FragColor = color * missing;
}
"""


def test_a_finding_of_some_variants_names_them_and_one_of_all_is_reported_once(tmp_path, capsys):
    frag = write(tmp_path, "u.frag", UBER)
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", "--variant", "plain=",
                        "--variant", "mapped=USE_MAP", frag], capsys)
    assert code == 1
    lines = out.splitlines()
    assert [line for line in lines if "`uvv`" in line] == [f"{frag}:9:29: error: E001 `uvv` is not declared [mapped]"]
    assert [line for line in lines if "`missing`" in line] == [f"{frag}:17:28: error: E001 `missing` is not declared"]


def test_all_configurations_are_derived_and_dead_lines_reported(tmp_path, capsys):
    frag = write(tmp_path, "u.frag", UBER)
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", "--all-configurations", frag], capsys)
    assert code == 1
    assert "`uvv` is not declared [USE_MAP, USE_MAP+USE_FOG]" in out
    assert f"{frag}:14:5: note: P088 no derived configuration makes this line active" in out
    assert out.count("P088") == 1


def test_a_gl_es_block_is_not_reported_as_dead(tmp_path, capsys):
    frag = write(tmp_path, "c.frag", COMPAT_FRAG)
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", "--all-configurations", frag], capsys)
    assert code == 0 and "P088" not in out


def test_the_configuration_bound_is_a_warning(tmp_path, capsys):
    from glslx.variants import MAX_CONFIGURATIONS, derive

    text = "".join(f"#ifdef F{i}\nfloat f{i};\n#endif\n" for i in range(8)) + "void main() {}\n"
    variants, cut = derive([text])
    assert len(variants) == MAX_CONFIGURATIONS == 64 and cut == ["F6", "F7"]
    frag = write(tmp_path, "many.frag", text)
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", "--all-configurations", frag], capsys)
    assert "P087 64 configurations are checked; F6, F7 stay undefined" in out


def test_variants_from_the_configuration(tmp_path, capsys):
    write(tmp_path, "glslx.toml", '[variants]\nplain = []\nmapped = ["USE_MAP"]\n')
    frag = write(tmp_path, "u.frag", UBER)
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", frag], capsys)
    assert "`uvv` is not declared [mapped]" in out
    write(tmp_path, "glslx.toml", '[variants]\nmapped = "USE_MAP"\n')
    code, _, err = run(["check", frag], capsys)
    assert code == 2 and "variants.mapped must be a list" in err


def test_a_malformed_variant_is_a_usage_error(tmp_path, capsys):
    frag = write(tmp_path, "u.frag", UBER)
    code, _, err = run(["check", "--variant", "USE_MAP", frag], capsys)
    assert code == 2 and "NAME=MACRO" in err


def test_source_options_survive_pickling_for_worker_processes():
    import pickle

    options = SourceOptions.build(default_version="100", defines=["A=1"], include_dirs=["inc"],
                                  preludes=[("p.glsl", "float x;\n")])
    assert pickle.loads(pickle.dumps(options)) == options
    assert pickle.loads(pickle.dumps(SourceOptions())) == SourceOptions()


def test_shader_test_with_jobs_hands_the_options_to_its_workers(tmp_path):
    import subprocess
    import sys

    tests = [write(tmp_path, f"d{i}.shader_test", SHADER_TEST) for i in range(2)]
    done = subprocess.run([sys.executable, "-m", "glslx", "shader-test", "-j", "2", "-D",
                           "COLOR=vec4(0.0, 1.0, 0.0, 1.0)", *tests], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.count("PASS") == 2


def test_verify_reads_the_sources_with_defines_and_includes(tmp_path, capsys):
    import json

    pytest.importorskip("moderngl")
    from glslx.verify.cli import main as verify_main

    write(tmp_path, "inc/shade.glsl", "vec3 shade(vec3 n) { return TINT * max(0.0, normalize(n).z); }\n")
    vert = write(tmp_path, "m.vert", "varying vec3 normal;\nvoid main() { normal = gl_NormalMatrix * gl_Normal; "
                                     "gl_Position = ftransform(); }\n")
    frag = write(tmp_path, "m.frag", "#extension GL_GOOGLE_include_directive : require\n#include <shade.glsl>\n"
                                     "varying vec3 normal;\nvoid main() { gl_FragColor = vec4(shade(normal), 1.0); }\n")
    scene = write(tmp_path, "s.toml", 'size = [48, 48]\n[[objects]]\nmesh = "sphere"\nslices = 12\nstacks = 6\n')
    args = [vert, frag, "--scene", scene, "--out", str(tmp_path / "out"), "--json", "--quiet"]
    assert verify_main(args) == 1
    err = capsys.readouterr().err
    assert "P081 cannot find included file `shade.glsl`" in err and "does not compile" in err, err
    status = verify_main(args + ["-I", str(tmp_path / "inc"), "-D", "TINT=vec3(1.0, 0.5, 0.25)"])
    result = json.loads(capsys.readouterr().out)
    assert status == 0 and result["passed"], result
