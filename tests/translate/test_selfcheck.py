"""Every translation is compiled and linked by glslx itself, in the target
version, before it is written; what fails is an M error, exit 1, and
nothing is written."""

from __future__ import annotations

import shutil
import subprocess

import pytest

import glslx
from glslx.cli import main

MODERN_FRAG = "#version 330 core\nin vec3 n;\nout vec4 c;\nvoid main() { c = vec4(n, 1.0); }\n"


def test_an_empty_fragment_shader_is_not_translated_and_the_error_says_it_has_no_main(tmp_path, capsys):
    (tmp_path / "empty.frag").write_text("")
    assert main(["translate", str(tmp_path / "empty.frag"), "-o", str(tmp_path / "out")]) == 1
    err = capsys.readouterr().err
    assert err.splitlines() == [f"{tmp_path / 'empty.frag'}:1:1: error: M054 {tmp_path / 'empty.frag'} is empty: "
                                "the fragment stage has no `main`, so there is no program to translate"]
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("text", ["// a comment only\n", "float halve(float x) { return x * 0.5; }\n"])
def test_a_shader_without_main_given_alone_is_m054_not_a_failed_link(text):
    result = glslx.translate({"lib.frag": text}, "330 core")
    assert [d.code for d in result.diagnostics if d.is_error] == ["M054"]
    assert "lib.frag defines no `main`" in result.diagnostics[0].message and not result.ok


def test_a_library_shader_given_with_the_one_that_defines_main_translates():
    lib = "float halve(float x) { return x * 0.5; }\n"
    main_frag = "float halve(float x);\nvoid main() { gl_FragColor = vec4(halve(1.0)); }\n"
    result = glslx.translate([("lib.frag", lib, "fragment"), ("main.frag", main_frag, "fragment")], "330 core")
    assert not any(d.code == "M054" for d in result.diagnostics)


def test_an_already_modern_input_gets_a_note_and_a_program_that_cannot_link_is_refused(tmp_path, capsys):
    (tmp_path / "n.frag").write_text(MODERN_FRAG)
    assert main(["translate", str(tmp_path / "n.frag"), "-o", str(tmp_path / "out")]) == 1
    err = capsys.readouterr().err
    assert "note: M016" in err and "already GLSL 330 core: nothing to translate" in err
    assert "M015" in err and "`n`" in err
    assert not (tmp_path / "out").exists()


def test_the_api_reports_the_failed_self_check():
    result = glslx.translate({"n.frag": MODERN_FRAG}, "330 core")
    assert not result.ok
    assert [d.code for d in result.diagnostics if d.is_error] == ["M015"]


@pytest.mark.parametrize("target", ["330 core", "300 es"])
def test_a_fragment_only_program_reading_a_user_varying_gets_a_vertex_stage_that_writes_it(target):
    source = "varying vec2 uv;\nvarying float k;\nvoid main() { gl_FragColor = vec4(uv, k, 1.0); }\n"
    result = glslx.translate({"a.frag": source}, target)
    assert result.ok, [d.message for d in result.diagnostics]
    vertex = result.sources["a.vert"]
    assert "out vec2 uv;" in vertex and "uv = vec2(0.0);" in vertex and "k = float(0.0);" in vertex


@pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="glslangValidator is not installed")
def test_what_the_self_check_passes_glslang_links_too(tmp_path):
    lambert = {name: open(f"corpus/lambert/lambert.{name[-4:]}").read() for name in ("lambert.vert", "lambert.frag")}
    result = glslx.translate(lambert, "330 core")
    assert result.ok
    paths = []
    for name, text in result.sources.items():
        (tmp_path / name).write_text(text)
        paths.append(str(tmp_path / name))
    assert subprocess.run(["glslangValidator", "-l", *paths], capture_output=True).returncode == 0


def test_a_modern_vertex_output_read_but_never_written_is_a_warning_not_an_error():
    vert = "#version 330 core\nout vec3 n;\nvoid main() { gl_Position = vec4(0.0); }\n"
    result = glslx.translate({"p.vert": vert, "p.frag": MODERN_FRAG}, "330 core")
    assert result.ok, [d.message for d in result.diagnostics]
