"""Derived configurations (``--all-configurations``, and ``translate``'s
default): macros an ``#if`` compares with integer constants get the values
that change the comparisons, and ``GL_``-prefixed macros an engine defines
are configuration macros like the others."""

from __future__ import annotations

import shutil
import subprocess

import pytest

from glslx import variants as derived
from glslx.cli import main
from glslx.source_options import OptionError, SourceOptions, parse_define
from glslx.variants import MAX_CONFIGURATIONS, derive, macro_values, parse_variant

needs_glslang = pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="glslangValidator missing")

UNITS_VERT = """\
void main() {
    gl_Position = ftransform();
#ifdef USE_TEX
    gl_TexCoord[0] = gl_MultiTexCoord0;
  #if UNITS > 1
    gl_TexCoord[1] = gl_MultiTexCoord1;
  #endif
#endif
}
"""

UNITS_WRONG = """\
void main() {
    gl_Position = ftransform();
#if UNITS >= 2
    gl_Position.x += secondUnit;
#endif
}
"""

ENGINE_VERT = """\
#pragma import_defines(GL_LIGHTING)
varying vec4 color;
void main() {
    gl_Position = ftransform();
    color = gl_Color;
#ifdef GL_LIGHTING
    color *= gl_LightSource[0].diffuse;
#endif
}
"""
ENGINE_FRAG = """\
varying vec4 color;
void main() { gl_FragColor = color; }
"""


def run(args, capsys):
    code = main(args)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def write(directory, name, text):
    path = directory / name
    path.write_text(text)
    return str(path)


# -- values of macros compared with integer constants -------------------------

@pytest.mark.parametrize("condition, values", [
    ("UNITS > 1", ["1", "2"]),
    ("UNITS >= 2", ["1", "2"]),
    ("UNITS < 3", ["1", "3"]),
    ("3 < UNITS", ["1", "4"]),
    ("MAX_BONES == 4", ["1", "4"]),
    ("MAX_BONES != 4", ["1", "4"]),
    ("UNITS == 0", ["1", "0"]),
    ("UNITS > 0x1", ["1", "2"]),
    ("defined(UNITS) && UNITS > 1", ["1", "2"]),
    ("UNITS", ["1"]),
    ("UNITS + OTHER", ["1"]),
])
def test_a_macro_compared_with_a_constant_gets_a_value_for_each_outcome(condition, values):
    assert macro_values([f"#if {condition}\n#endif\n"], "UNITS" if "UNITS" in condition else "MAX_BONES") == values


def test_comparisons_in_elif_count_and_each_outcome_is_tried_once():
    text = "#if N >= 2 && N <= 4\n#elif N == 0\n#endif\n"
    assert macro_values([text], "N") == ["1", "0", "2", "5"]


def test_a_derived_configuration_names_the_value_it_gives():
    variants, cut = derive([UNITS_VERT])
    assert cut == []
    # UNITS is only read under #ifdef USE_TEX: without USE_TEX its value changes nothing
    assert [v.name for v in variants] == ["default", "USE_TEX", "USE_TEX+UNITS", "USE_TEX+UNITS=2"]
    assert dict(variants[-1].defines) == {"USE_TEX": "1", "UNITS": "2"}


def test_a_macro_read_only_under_another_is_not_combined_with_that_one_undefined():
    text = "#ifdef USE_TEX\n#if UNITS > 1\nx\n#endif\n#endif\n#if UNITS == 3\n#endif\n"
    names = [v.name for v in derive([text])[0]]
    assert "UNITS=2" in names and "UNITS=3" in names  # the second test is outside #ifdef USE_TEX
    text = "#ifdef USE_TEX\n#if UNITS > 1\nx\n#endif\n#endif\n#define COUNT UNITS\n"
    assert "UNITS=2" in [v.name for v in derive([text])[0]]  # COUNT may carry it anywhere


def test_five_switches_and_a_count_under_one_of_them_fit_the_bound():
    # the shape of a real 3Dlabs-ShaderGen-style shader: TEXTURE_UNITS is only read under ENABLE_TEXTURES
    text = "".join(f"#ifdef {name}\nx\n#endif\n" for name in ("SKY", "LIGHTING", "FOG")) + (
        "#ifdef ENABLE_TEXTURES\n#if TEXTURE_UNITS > 1\nx\n#endif\n#endif\n#ifdef SHADOWS\nx\n#endif\n")
    variants, cut = derive([text])
    assert cut == [] and len(variants) == MAX_CONFIGURATIONS
    assert sum("TEXTURE_UNITS=2" in v.name for v in variants) == 16


def test_macros_of_several_states_are_kept_within_the_bound_and_the_rest_are_cut():
    text = "".join(f"#if L{i} > 1\n#endif\n" for i in range(4)) + "#ifdef LAST\n#endif\n"
    variants, cut = derive([text])
    # each L is undefined, 1 or 2: three of them make 27 configurations; the fourth fits only as
    # undefined or 1 (54), and LAST no longer fits
    assert len(variants) == 54 <= MAX_CONFIGURATIONS
    assert cut == ["L3=2", "LAST"]
    assert len({v.name for v in variants}) == len(variants)


def test_the_bound_warning_names_the_values_not_tried(tmp_path, capsys):
    text = "".join(f"#if L{i} > 1\nfloat f{i};\n#endif\n" for i in range(4)) + "void main() {}\n"
    frag = write(tmp_path, "many.frag", text)
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", "--all-configurations", frag], capsys)
    assert "P087 54 configurations are checked; L3=2 is not tried" in out


def test_derived_configurations_come_in_the_same_order_every_time():
    texts = [UNITS_VERT, "#if MAX_BONES == 4\n#endif\n"]
    assert derive(texts) == derive(list(texts))


def test_lines_under_a_comparison_are_not_reported_as_never_active(tmp_path, capsys):
    vert = write(tmp_path, "units.vert", UNITS_VERT)
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", "--all-configurations", vert], capsys)
    assert code == 0 and "P088" not in out, out


def test_a_finding_of_a_value_configuration_names_the_value(tmp_path, capsys):
    vert = write(tmp_path, "wrong.vert", UNITS_WRONG)
    code, out, _ = run(["check", "--no-link", "--output-format", "concise", "--all-configurations", vert], capsys)
    assert code == 1
    assert f"{vert}:4:22: error: E001 `secondUnit` is not declared [UNITS=2]" in out
    assert "P088" not in out


def test_never_active_lines_say_they_are_about_the_derived_configurations(tmp_path, capsys):
    frag = write(tmp_path, "dead.frag", "void main() {\n#ifdef A\n#ifndef A\n    gl_FragColor = vec4(0.0);\n"
                                        "#endif\n#endif\n    gl_FragColor = vec4(1.0);\n}\n")
    code, out, _ = run(["check", "--no-link", "--all-configurations", frag], capsys)
    assert code == 0
    assert "note[P088]: no derived configuration makes this line active" in out
    assert "--variant NAME=MACRO=VALUE" in out


# -- GL_-prefixed macros an engine defines ------------------------------------

def test_a_gl_prefixed_macro_the_source_only_tests_is_a_configuration_macro():
    assert derived.tested_macros([ENGINE_VERT]) == ["GL_LIGHTING"]
    assert derived.tested_macros(["#ifdef GL_TEXTURE_2D\n#endif\n"]) == ["GL_TEXTURE_2D"]


def test_predefined_and_extension_macros_are_not_configuration_macros():
    text = ("#ifdef GL_ES\n#endif\n#ifdef GL_FRAGMENT_PRECISION_HIGH\n#endif\n#if __VERSION__ > 110\n#endif\n"
            "#ifdef GL_ARB_texture_rectangle\n#endif\n#ifdef GL_EXT_shadow_samplers\n#endif\n")
    assert derived.tested_macros([text]) == []


def test_an_extension_like_name_is_a_configuration_macro_when_import_defines_names_it():
    text = "#pragma import_defines(GL_EXT_shadow_samplers, GL_LIGHTING)\n#ifdef GL_EXT_shadow_samplers\n#endif\n"
    assert derived.tested_macros([text]) == ["GL_EXT_shadow_samplers"]


def test_a_finding_under_an_engine_gl_macro_is_found_with_all_configurations(tmp_path, capsys):
    vert = write(tmp_path, "lit.vert", ENGINE_VERT.replace("gl_LightSource[0].diffuse", "lightColour"))
    frag = write(tmp_path, "lit.frag", ENGINE_FRAG)
    code, out, _ = run(["check", "--output-format", "concise", "--all-configurations", vert, frag], capsys)
    assert code == 1
    assert "E001 `lightColour` is not declared [GL_LIGHTING]" in out


def test_an_engine_gl_macro_can_be_given_with_d_and_variant(tmp_path, capsys):
    vert = write(tmp_path, "lit.vert", ENGINE_VERT.replace("gl_LightSource[0].diffuse", "lightColour"))
    frag = write(tmp_path, "lit.frag", ENGINE_FRAG)
    code, out, err = run(["check", "--output-format", "concise", "-D", "GL_LIGHTING", vert, frag], capsys)
    assert code == 1 and "E001 `lightColour` is not declared" in out, err
    code, out, err = run(["check", "--output-format", "concise", "--variant", "plain=", "--variant", "lit=GL_LIGHTING",
                          vert, frag], capsys)
    assert code == 1 and "E001 `lightColour` is not declared [lit]" in out, err
    assert parse_define("GL_LIGHTING") == ("GL_LIGHTING", "1")


@pytest.mark.parametrize("name", ["GL_ES", "GL_FRAGMENT_PRECISION_HIGH", "__VERSION__", "GL_ARB_texture_rectangle"])
def test_a_predefined_macro_is_refused_naming_the_option_used(tmp_path, capsys, name):
    vert = write(tmp_path, "lit.vert", ENGINE_VERT)
    code, _, err = run(["check", "--variant", f"v={name}", vert], capsys)
    assert code == 2 and f"--variant '{name}'" in err and "-D" not in err
    code, _, err = run(["check", "-D", name, vert], capsys)
    assert code == 2 and f"-D '{name}'" in err
    with pytest.raises(OptionError):
        SourceOptions.build(defines=[name])
    with pytest.raises(OptionError, match="--variant"):
        parse_variant(f"v={name}")


# -- translation of both --------------------------------------------------------

def _glslang(directory, names, defines) -> subprocess.CompletedProcess:
    flags = [f"-D{name}={value}" for name, value in defines.items()]  # a bare -DNAME is empty there
    return subprocess.run(["glslangValidator", "-l", *flags, *names], cwd=directory, capture_output=True, text=True)


@needs_glslang
def test_code_under_a_comparison_translates_and_compiles_for_values_beyond_the_derived_ones(tmp_path, capsys):
    vert = write(tmp_path, "units.vert", UNITS_VERT)
    out_dir = tmp_path / "out"
    code, out, err = run(["translate", vert, "-o", str(out_dir)], capsys)
    assert code == 0, out + err
    translated = (out_dir / "units.vert").read_text()
    assert "UNITS > 1" in translated  # the guard holds for every value the derived UNITS=2 stands for
    for defines in ({}, {"USE_TEX": "1"}, {"USE_TEX": "1", "UNITS": "1"}, {"USE_TEX": "1", "UNITS": "2"},
                    {"USE_TEX": "1", "UNITS": "3"}, {"UNITS": "8"}):
        done = _glslang(out_dir, ["units.vert", "units.frag"], defines)
        assert done.returncode == 0, f"{defines}: {done.stdout}{done.stderr}"


@needs_glslang
def test_code_under_an_engine_gl_macro_translates_and_compiles_with_and_without_it(tmp_path, capsys):
    vert = write(tmp_path, "lit.vert", ENGINE_VERT)
    frag = write(tmp_path, "lit.frag", ENGINE_FRAG)
    out_dir = tmp_path / "out"
    code, out, err = run(["translate", vert, frag, "-o", str(out_dir)], capsys)
    assert code == 0, out + err
    assert "gl_LightSource" not in (out_dir / "lit.vert").read_text()
    for defines in ({}, {"GL_LIGHTING": "1"}):
        done = _glslang(out_dir, ["lit.vert", "lit.frag"], defines)
        assert done.returncode == 0, f"{defines}: {done.stdout}{done.stderr}"


def test_a_guard_holds_in_a_left_out_combination_exactly_where_it_holds_in_its_equivalent():
    from glslx.translate.guards import condition

    text = "#ifdef USE_TEX\n#if UNITS > 1\nx\n#endif\n#endif\n"
    inside = [{"USE_TEX": "1", "UNITS": "2"}]
    outside = [{}, {"USE_TEX": "1"}, {"USE_TEX": "1", "UNITS": "1"}]
    # UNITS=2 without USE_TEX is left out of the configurations: its text is that of {} (outside)
    assert derived.equivalents([text]) == [({"USE_TEX": None, "UNITS": "1"}, {"USE_TEX": None, "UNITS": None}),
                                           ({"USE_TEX": None, "UNITS": "2"}, {"USE_TEX": None, "UNITS": None})]
    guard = condition(inside, outside, derived.value_ranges([text], ["UNITS"]), derived.equivalents([text]))
    assert guard == "defined(USE_TEX) && (defined(UNITS) && UNITS > 1)"


@needs_glslang
def test_a_translation_declares_a_count_dependent_input_only_where_the_switch_reads_it(tmp_path, capsys):
    vert = write(tmp_path, "units.vert", UNITS_VERT)
    out_dir = tmp_path / "out"
    code, out, err = run(["translate", vert, "-o", str(out_dir)], capsys)
    assert code == 0, out + err
    translated = (out_dir / "units.vert").read_text()
    assert "#if defined(USE_TEX) && (defined(UNITS) && UNITS > 1)\nout vec4 glx_TexCoord[2];" in translated


def test_a_gl_macro_handed_to_a_driver_is_defined_under_a_name_the_driver_allows():
    from glslx.source_options import for_driver

    text = "#version 110\nvoid main() {\n#ifdef GL_LIGHTING\n    gl_FragColor = vec4(1.0);\n#endif\n}\n"
    out = for_driver(text, "lit.frag", SourceOptions(defines=(("GL_LIGHTING", "1"), ("USE_MAP", "1"))))
    assert "#define GL_" not in out
    assert out.startswith("#version 110\n#define GLXD_GL_LIGHTING 1\n#define USE_MAP 1\n")
    assert "#ifdef GLXD_GL_LIGHTING\n" in out and "GL_LIGHTING\n" not in out.replace("GLXD_GL_LIGHTING", "")
