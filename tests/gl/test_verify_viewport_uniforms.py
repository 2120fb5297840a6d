"""Uniforms named like the viewport's size (``resolution``, ``u_resolution``,
Shadertoy's ``iResolution``, ``screenSize``) are engine inputs bound to the
framebuffer's size, and ``texelSize``-style names to its reciprocal, not
seeded values below one pixel that turn ``1.0 / resolution`` steps into
jumps of whole texture repeats."""

from __future__ import annotations

import json

import pytest

from glslx.program import Program
from glslx.verify import meshes
from glslx.verify.cli import main
from glslx.verify.engine import bind
from glslx.verify.scene import Scene, SceneObject

VERT = ("attribute vec2 aPos;\nvarying vec2 vUv;\n"
        "void main() { vUv = aPos * 0.5 + 0.5; gl_Position = vec4(aPos, 0.0, 1.0); }\n")
# An FXAA-style step along the luma, one texel per unit of 1.0 / resolution.
FXAA = """precision mediump float;
uniform sampler2D tDiffuse;
uniform vec2 resolution;
varying vec2 vUv;
void main() {
    vec2 texel = 1.0 / resolution;
    float l = dot(texture2D(tDiffuse, vUv).rgb, vec3(0.299, 0.587, 0.114));
    vec2 dir = vec2(l - 0.5) * 8.0 * texel;
    gl_FragColor = texture2D(tDiffuse, vUv + dir);
}
"""


def _files(tmp_path, frag: str):
    (tmp_path / "p.vert").write_text(VERT)
    (tmp_path / "p.frag").write_text(frag)
    return [str(tmp_path / "p.vert"), str(tmp_path / "p.frag")]


def test_a_post_processing_shader_stepping_one_over_resolution_passes(tmp_path, capsys):
    code = main(["verify", *_files(tmp_path, FXAA), "--size", "40x40", "--quiet"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "engine inputs: attribute aPos = position; uniform resolution = viewport size" in out
    assert "resolution = (" not in out  # not among the seeded values


@pytest.mark.parametrize("declaration, kind, value", [
    ("vec2 u_resolution", "viewport", [40.0, 30.0]),
    ("vec2 uResolution", "viewport", [40.0, 30.0]),
    ("vec3 iResolution", "viewport", [40.0, 30.0, 1.0]),
    ("vec2 screenSize", "viewport", [40.0, 30.0]),
    ("vec2 u_screenSize", "viewport", [40.0, 30.0]),
    ("vec2 texelSize", "texel", [1 / 40, 1 / 30]),
    ("vec2 inverseResolution", "texel", [1 / 40, 1 / 30]),
])
def test_viewport_size_names_bind_to_the_framebuffer_size(declaration, kind, value):
    name = declaration.split()[1]
    frag = f"uniform {declaration};\nvoid main() {{ gl_FragColor = vec4(gl_FragCoord.xy / {name}.xy, 0.0, 1.0); }}\n"
    program = Program.from_sources([("p.vert", VERT, "vertex"), ("p.frag", frag, "fragment")])
    scene = Scene([SceneObject(meshes.square())], 40, 30)
    bound = bind(scene, program)
    assert bound.bound_uniforms == {name: kind}
    obj = bound.objects[0]
    assert bound.object_uniforms(obj, bound.fixed_function_state(obj))[name] == pytest.approx(value)


def test_a_float_or_vec4_named_resolution_is_seeded_as_before():
    frag = "uniform vec4 resolution;\nvoid main() { gl_FragColor = resolution; }\n"
    program = Program.from_sources([("p.vert", VERT, "vertex"), ("p.frag", frag, "fragment")])
    assert bind(Scene([SceneObject(meshes.square())], 40, 30), program).bound_uniforms == {}


def test_a_resolution_the_scene_sets_keeps_the_scenes_value(tmp_path, capsys):
    (tmp_path / "s.toml").write_text('[uniforms]\nresolution = [64.0, 64.0]\n[[objects]]\nmesh = "square"\n')
    code = main(["verify", *_files(tmp_path, FXAA), "--size", "40x40", "--quiet", "--json",
                 "--scene", str(tmp_path / "s.toml")])
    payload = json.loads(capsys.readouterr().out.splitlines()[0])
    assert code == 0, payload
    assert "resolution" not in payload["engine_inputs"]["uniforms"]


def test_the_json_report_lists_the_viewport_binding(tmp_path, capsys):
    code = main(["verify", *_files(tmp_path, FXAA), "--size", "40x40", "--quiet", "--json"])
    payload = json.loads(capsys.readouterr().out.splitlines()[0])
    assert code == 0, payload
    assert payload["engine_inputs"]["uniforms"] == {"resolution": "viewport"}
