"""Samplers the scene sets no texture for: verify gives each a texture
unit of its own and a seeded texture of its kind (1D, 2D, 3D, cube), or an
empty unit both back ends read as (0, 0, 0, 1), so that two samplers of
different kinds never share unit 0 and a correct translation passes."""

from __future__ import annotations

import json

import pytest

from glslx.cli import main

VERT = ("attribute vec4 vertex;\nvarying vec3 dir;\n"
        "void main() { dir = vec3(vertex.xy, 1.0); gl_Position = vertex; }\n")
NORMAL_VERT = "varying vec3 dir;\nvoid main() { dir = gl_Normal; gl_Position = ftransform(); }\n"


def _verify(tmp_path, frag: str, vert: str = VERT, *extra: str):
    (tmp_path / "p.vert").write_text(vert)
    (tmp_path / "p.frag").write_text(frag)
    return main(["verify", str(tmp_path / "p.vert"), str(tmp_path / "p.frag"), "--size", "40x40", "--quiet",
                 "--sets", "1", *extra])


@pytest.mark.parametrize("declaration, lookup, described", [
    ("samplerCube env", "textureCube(env, dir)", "6 faces 8x8 seeded RGBA Cube texture"),
    ("sampler3D vol", "texture3D(vol, dir)", "8x8x8 seeded RGBA 3D texture"),
    ("sampler1D ramp", "texture1D(ramp, dir.x)", "8 seeded RGBA 1D texture"),
])
def test_a_sampler_of_another_kind_next_to_a_sampler2d_gets_its_own_unit_and_texture_and_passes(
        tmp_path, capsys, declaration, lookup, described):
    frag = (f"uniform sampler2D t;\nuniform {declaration};\nvarying vec3 dir;\n"
            f"void main() {{ gl_FragColor = texture2D(t, dir.xy) * 0.5 + {lookup} * 0.5; }}\n")
    code = _verify(tmp_path, frag)
    out = capsys.readouterr().out
    assert code == 0, out
    (line,) = [line for line in out.splitlines() if line.startswith("uniform set 1")]
    assert described in line and "8x8 seeded RGBA 2D texture" in line
    assert "PASS" in out


def test_every_unset_sampler_has_a_distinct_unit_in_the_json_report(tmp_path, capsys):
    frag = ("uniform sampler2D t;\nuniform sampler2DShadow sh;\nuniform samplerCube env[2];\nvarying vec3 dir;\n"
            "void main() { gl_FragColor = texture2D(t, dir.xy) * 0.3 + shadow2D(sh, dir) * 0.3"
            " + textureCube(env[1], dir) * 0.3; }\n")
    code = _verify(tmp_path, frag, VERT, "--json")
    payload = json.loads(capsys.readouterr().out.splitlines()[0])
    assert code == 0, payload
    samplers = payload["uniform_sets"][0]["samplers"]
    assert set(samplers) == {"t", "sh", "env[0]", "env[1]"}
    units = [s["unit"] for s in samplers.values()]
    assert len(set(units)) == len(units)
    assert samplers["sh"]["texture"] == "empty"
    assert payload["uniform_sets"][0]["uniforms"]["sh"] == [samplers["sh"]["unit"]]


def test_an_empty_unit_reads_0001_on_both_back_ends(tmp_path, capsys):
    # A shadow sampler gets no texture: both back ends read an incomplete
    # texture as (0, 0, 0, 1), and verify compares them (PASS only when they agree).
    frag = ("uniform sampler2D t;\nuniform sampler2DShadow sh;\nvarying vec3 dir;\n"
            "void main() { gl_FragColor = texture2D(t, dir.xy) * 0.5 + shadow2D(sh, dir); }\n")
    code = _verify(tmp_path, frag)
    out = capsys.readouterr().out
    assert code == 0, out
    assert "sh = unit 0: no texture (reads (0, 0, 0, 1))" in out and "t = unit 1: 8x8 seeded RGBA 2D texture" in out


def test_a_cube_map_looked_up_across_its_face_edges_passes(tmp_path, capsys):
    frag = "uniform samplerCube env;\nvarying vec3 dir;\nvoid main() { gl_FragColor = textureCube(env, dir); }\n"
    code = _verify(tmp_path, frag, NORMAL_VERT)
    out = capsys.readouterr().out
    assert code == 0, out
    assert "env = unit 0: 6 faces 8x8 seeded RGBA Cube texture" in out


def test_a_scene_putting_samplers_of_two_kinds_on_one_unit_is_a_usage_error(tmp_path, capsys):
    frag = ("uniform sampler2D t;\nuniform samplerCube env;\nvarying vec3 dir;\n"
            "void main() { gl_FragColor = texture2D(t, dir.xy) + textureCube(env, dir); }\n")
    (tmp_path / "s.toml").write_text('[uniforms]\nt = 0\nenv = 0\n[[objects]]\nmesh = "square"\n')
    assert _verify(tmp_path, frag, VERT, "--scene", str(tmp_path / "s.toml")) == 2
    err = capsys.readouterr().err
    assert "t (sampler2D) and env (samplerCube) are both on texture unit 0" in err
    assert "Traceback" not in err


def test_a_sampler_the_scene_leaves_unset_avoids_the_unit_the_scene_gives_another(tmp_path, capsys):
    frag = ("uniform sampler2D t;\nuniform samplerCube env;\nvarying vec3 dir;\n"
            "void main() { gl_FragColor = texture2D(t, dir.xy) + textureCube(env, dir); }\n")
    (tmp_path / "s.toml").write_text('[uniforms]\nenv = 0\n[[objects]]\nmesh = "square"\n')
    _verify(tmp_path, frag, VERT, "--scene", str(tmp_path / "s.toml"))
    out = capsys.readouterr().out
    assert "t = unit 1: 8x8 seeded RGBA 2D texture" in out
