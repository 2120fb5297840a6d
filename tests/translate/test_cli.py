"""``glslx translate`` (the subcommand module on its own parser)."""

from __future__ import annotations

import argparse
import io
import json
import os

import pytest

from glslx.translate import cli

FRAG = "// keep me\nvoid main() { gl_FragColor = gl_Color; }\n"
VERT = "void main() { gl_FrontColor = gl_Color; gl_Position = ftransform(); }\n"


def _run(*argv):
    parser = argparse.ArgumentParser()
    cli.add_parser(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["translate", *argv])
    out, err = io.StringIO(), io.StringIO()
    return args.run(args, out, err), out.getvalue(), err.getvalue()


@pytest.fixture
def program(tmp_path):
    (tmp_path / "a.vert").write_text(VERT)
    (tmp_path / "a.frag").write_text(FRAG)
    return tmp_path


def test_output_dir(program, tmp_path):
    out_dir = tmp_path / "out"
    code, _, _ = _run(str(program / "a.vert"), str(program / "a.frag"), "-o", str(out_dir))
    assert code == 0
    assert sorted(os.listdir(out_dir)) == ["a.frag", "a.vert", "interface.json"]
    manifest = json.loads((out_dir / "interface.json").read_text())
    assert manifest["schema"] == "glslx-interface/1" and manifest["target"] == "330 core"


def test_diff(program):
    code, out, _ = _run(str(program / "a.frag"), str(program / "a.vert"), "--diff")
    assert code == 0 and "+#version 330 core" in out and "-void main() { gl_FragColor = gl_Color; }" in out


def test_in_place(program):
    code, _, _ = _run(str(program / "a.vert"), str(program / "a.frag"), "--in-place", "--target", "410 core")
    assert code == 0
    assert (program / "a.frag").read_text().startswith("// keep me\n#version 410 core\n")
    assert not [n for n in os.listdir(program) if n.endswith(".glslx-tmp")]


def test_in_place_failure_leaves_files_whole(program, monkeypatch):
    def broken_replace(src, dst):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(cli.os, "replace", broken_replace)
    code, _, err = _run(str(program / "a.vert"), str(program / "a.frag"), "--in-place")
    assert code == 2 and "cannot write" in err
    assert (program / "a.frag").read_text() == FRAG and (program / "a.vert").read_text() == VERT
    assert not [n for n in os.listdir(program) if n.endswith(".glslx-tmp")]


def test_untranslatable_exit_1(tmp_path):
    (tmp_path / "r.frag").write_text("#extension GL_ARB_texture_rectangle : enable\nuniform sampler2DRect r;\n"
                                     "void main() { gl_FragColor = texture2DRect(r, vec2(1.0)); }\n")
    code, _, err = _run(str(tmp_path / "r.frag"), "--target", "300 es")
    assert code == 1 and "M004" in err


def test_missing_file_exit_2(tmp_path):
    code, _, err = _run(str(tmp_path / "nope.frag"))
    assert code == 2


def test_bad_target_is_usage_error(program):
    with pytest.raises(SystemExit) as exit_:
        _run(str(program / "a.frag"), "--target", "120")
    assert exit_.value.code == 2


@pytest.mark.parametrize("spelling, name", [("300es", "300 es"), ("300 ES", "300 es"), ("330", "330 core"),
                                            ("410core", "410 core"), (" 450 core ", "450 core")])
def test_target_is_read_as_version_lines_write_it_with_the_space_optional(program, tmp_path, spelling, name):
    out_dir = tmp_path / "out"
    code, _, _ = _run(str(program / "a.vert"), str(program / "a.frag"), "--target", spelling, "-o", str(out_dir))
    assert code == 0
    assert json.loads((out_dir / "interface.json").read_text())["target"] == name
    assert f"#version {name}\n" in (out_dir / "a.frag").read_text()


@pytest.mark.parametrize("spelling", ["300", "es300", "330 compatibility", "110"])
def test_unknown_target_names_the_targets(program, spelling, capsys):
    with pytest.raises(SystemExit) as exit_:
        _run(str(program / "a.frag"), "--target", spelling)
    assert exit_.value.code == 2
    assert "use one of 330 core, 410 core, 450 core, 300 es" in capsys.readouterr().err


SHADE = "vec4 shade() { return gl_Color * 0.5; }\n"
MAIN = "vec4 shade();\nvoid main() { gl_FragColor = shade(); }\n"


def test_merge_writes_one_source_per_stage(tmp_path):
    (tmp_path / "a.frag").write_text(MAIN)
    (tmp_path / "b.frag").write_text(SHADE)
    out_dir = tmp_path / "out"
    code, _, err = _run(str(tmp_path / "a.frag"), str(tmp_path / "b.frag"), "--merge", "-o", str(out_dir))
    assert code == 0, err
    assert sorted(os.listdir(out_dir)) == ["a.frag", "a.vert", "interface.json"]
    manifest = json.loads((out_dir / "interface.json").read_text())
    assert [m["inputs"] for m in manifest["merged"]] == [[str(tmp_path / "a.frag"), str(tmp_path / "b.frag")]]


def test_merge_in_place_is_refused(tmp_path):
    (tmp_path / "a.frag").write_text(MAIN)
    (tmp_path / "b.frag").write_text(SHADE)
    code, _, err = _run(str(tmp_path / "a.frag"), str(tmp_path / "b.frag"), "--target", "300 es", "--in-place")
    assert code == 2 and "-o DIR" in err
    assert (tmp_path / "a.frag").read_text() == MAIN and (tmp_path / "b.frag").read_text() == SHADE


def test_1d_as_2d_for_a_core_target(tmp_path):
    (tmp_path / "t.frag").write_text("uniform sampler1D t;\nvoid main() { gl_FragColor = texture1D(t, 0.5); }\n")
    code, out, _ = _run(str(tmp_path / "t.frag"), "--1d-as-2d")
    assert code == 0 and "uniform sampler2D t;" in out and "glx_texture1D(t, 0.5)" in out
    code, out, _ = _run(str(tmp_path / "t.frag"))
    assert code == 0 and "uniform sampler1D t;" in out
