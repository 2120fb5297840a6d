"""``glslx translate`` over configurations: the flags that choose them,
and a one-file program written as one file."""

from __future__ import annotations

import io
import json
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

from glslx.cli import main

ROOT = Path(__file__).resolve().parents[2]
UBER = [str(ROOT / "corpus/sources/uber/surface.vert"), str(ROOT / "corpus/sources/uber/surface.frag")]


def _run(args) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        code = main(args)
    return code, out.getvalue(), err.getvalue()


def test_one_configuration_does_not_go_with_variants():
    code, _, err = _run(["translate", "--one-configuration", "--variant", "a=USE_FOG", *UBER])
    assert code == 2 and "--one-configuration does not go with" in err


def test_a_malformed_variant_is_a_usage_error():
    code, _, err = _run(["translate", "--variant", "nameless", *UBER])
    assert code == 2 and "--variant wants NAME=" in err


def test_the_configuration_files_variants_are_the_configurations_translated(tmp_path):
    for path in UBER:
        (tmp_path / Path(path).name).write_text(Path(path).read_text())
    (tmp_path / "glslx.toml").write_text('[variants]\nplain = []\nfogged = ["USE_FOG"]\n')
    code, _, err = _run(["translate", str(tmp_path / "surface.vert"), str(tmp_path / "surface.frag"),
                         "-o", str(tmp_path / "out")])
    # USE_NORMAL_MAP and USE_VERTEX_COLOR are in neither variant: their attributes stay M002
    assert code == 1 and err.count("M002") == 2
    (tmp_path / "glslx.toml").write_text('[variants]\nplain = []\nall = ["USE_FOG", "USE_NORMAL_MAP", '
                                         '"USE_VERTEX_COLOR"]\nmapped = ["USE_NORMAL_MAP"]\n'
                                         'colored = ["USE_VERTEX_COLOR"]\n')
    code, _, err = _run(["translate", str(tmp_path / "surface.vert"), str(tmp_path / "surface.frag"),
                         "-o", str(tmp_path / "out")])
    assert code == 0, err
    manifest = json.loads((tmp_path / "out" / "interface.json").read_text())
    assert [c["name"] for c in manifest["configurations"]] == ["plain", "all", "mapped", "colored"]


def test_a_one_file_program_is_written_as_one_file(tmp_path):
    code, _, err = _run(["translate", str(ROOT / "corpus/sources/crt-legacy/crt-aperture.glsl"),
                         "-o", str(tmp_path)])
    assert code == 0, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["crt-aperture.glsl", "interface.json"]
    text = (tmp_path / "crt-aperture.glsl").read_text()
    assert "#if defined(VERTEX)" in text and "gl_FragColor" not in text


def test_verify_of_one_file_that_is_not_a_program_says_what_to_give(tmp_path):
    shader = tmp_path / "plain.glsl"
    shader.write_text("void main() { gl_FragColor = vec4(1.0); }\n")
    code, _, err = _run(["verify", str(shader)])
    assert code == 2 and "give a vertex and a fragment shader" in err
