"""``glslx verify`` on programs whose user attributes no scene stream
feeds: such an attribute reads GL's current attribute value (0, 0, 0, 1)
(OpenGL 2.1 §2.7), so verify names it, and an undefined result it causes
is blamed on it, with the scene table that fixes it, not on uniforms or
the seed; tangent-space programs get the meshes' tangent frame."""

from __future__ import annotations

import json

import numpy as np
import pytest

from glslx.verify.cli import main

FRAG = "varying vec3 t;\nvoid main() { gl_FragColor = vec4(t * 0.5 + 0.5, 1.0); }\n"
# `axis` follows no engine naming convention: nothing binds it
AXIS_VERT = """attribute vec3 axis;
attribute float unused;
varying vec3 t;
void main() {
    t = normalize(gl_NormalMatrix * axis);
    gl_Position = ftransform();
}
"""
# the NaN is computed in the fragment stage, from a varying the vertex stage
# assigns through a local and a user function
THROUGH_VERT = """attribute vec3 axis;
varying vec3 t;
vec3 spin(vec3 v) { return gl_NormalMatrix * v; }
void main() {
    vec3 s = spin(axis);
    t = s;
    gl_Position = ftransform();
}
"""
THROUGH_FRAG = "varying vec3 t;\nvoid main() { vec3 d = normalize(t); gl_FragColor = vec4(d * 0.5 + 0.5, 1.0); }\n"


@pytest.fixture
def program(tmp_path):
    def write(vert: str, frag: str = FRAG, scene: str | None = None, *extra: str):
        (tmp_path / "p.vert").write_text(vert)
        (tmp_path / "p.frag").write_text(frag)
        args = [str(tmp_path / "p.vert"), str(tmp_path / "p.frag"), "--quiet", "--out", str(tmp_path / "out"),
                "--size", "40x40", *extra]
        if scene is not None:
            (tmp_path / "s.toml").write_text(scene)
            args += ["--scene", str(tmp_path / "s.toml")]
        return args
    return write


def test_an_attribute_no_stream_feeds_is_named_in_the_engine_inputs_and_in_json(program, capsys):
    args = program(AXIS_VERT)
    main(args)
    line = next(x for x in capsys.readouterr().out.splitlines() if x.startswith("engine inputs:"))
    assert "attribute axis has no stream (reads (0, 0, 0, 1); map it under [attributes])" in line
    assert "unused" not in line  # declared, never read: it reads nothing
    main(args + ["--json"])
    payload = json.loads(capsys.readouterr().out)
    assert payload["engine_inputs"]["unbound_attributes"] == ["axis"]


def test_nan_from_an_unbound_attribute_blames_the_attribute_and_says_which_table_fixes_it(program, capsys):
    assert main(program(AXIS_VERT)) == 3
    out = capsys.readouterr().out
    assert "INCONCLUSIVE" in out
    assert "`normalize()` at " in out and "uniforms involved: none; attributes involved: `axis`" in out
    assert ("attribute `axis` has no stream in this scene and reads (0, 0, 0, 1): map it under [attributes] "
            "in the scene to a mesh stream (position, normal, texcoord, color, tangent, bitangent), "
            'e.g. axis = "normal"') in out
    assert "--seed" not in out and "set these uniforms" not in out  # neither can change the attribute
    # the advice holds: with the table, the same program passes
    assert main(program(AXIS_VERT, FRAG, '[attributes]\naxis = "normal"\n', "--size", "40x40")) == 0
    assert "PASS" in capsys.readouterr().out


def test_an_unbound_attribute_is_followed_through_a_function_a_local_and_a_varying(program, capsys):
    assert main(program(THROUGH_VERT, THROUGH_FRAG, None, "--json")) == 3
    payload = json.loads(capsys.readouterr().out)
    (nonfinite,) = payload["nonfinite"]
    assert "p.frag:2:" in nonfinite and "attributes involved: `axis`" in nonfinite
    assert payload["nonfinite_unbound_attributes"] == ["axis"]


def test_nan_from_uniforms_still_advises_uniforms_and_the_seed_and_names_a_bound_attribute(program, capsys):
    vert = ("attribute vec3 aNormal;\nuniform float gain;\nvarying vec3 t;\n"
            "void main() { t = normalize(aNormal * gain); gl_Position = ftransform(); }\n")
    assert main(program(vert, FRAG, '[uniforms]\ngain = 0.0\n', "--size", "40x40")) == 3
    out = capsys.readouterr().out
    assert "uniforms involved: `gain`; attributes involved: `aNormal`" in out
    assert "set these uniforms in the scene ([uniforms]) or try another --seed" in out
    assert "has no stream" not in out  # aNormal is fed the normal stream


TANGENT_VERT = """attribute vec3 tangent;
attribute vec3 a_bitangent;
varying vec3 light;
varying vec3 frame;
void main() {
    gl_Position = ftransform();
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 t = normalize(gl_NormalMatrix * tangent);
    vec3 b = normalize(gl_NormalMatrix * a_bitangent);
    vec3 l = normalize(vec3(-1.0, 2.0, 3.0));
    light = vec3(dot(t, l), dot(b, l), dot(n, l));
    frame = vec3(abs(dot(n, t)), abs(dot(n, b)), length(cross(t, b)));
}
"""
TANGENT_FRAG = """varying vec3 light;
varying vec3 frame;
void main() {
    vec3 l = normalize(light);
    gl_FragColor = vec4(max(l.z, 0.0), l.x * 0.5 + 0.5, frame.z * 0.5, 1.0);
}
"""


def test_a_tangent_space_program_passes_on_the_built_in_meshes_tangent_frame(program, capsys):
    assert main(program(TANGENT_VERT, TANGENT_FRAG)) == 0
    out = capsys.readouterr().out
    assert "engine inputs: attribute tangent = tangent; attribute a_bitangent = bitangent\n" in out
    assert "PASS" in out


def test_the_tangent_frame_reaches_the_shader_orthonormal(tmp_path):
    """The streams as the interpreter reads them: t and b unit, both
    perpendicular to the normal, and to each other."""
    from glslx.program import Program
    from glslx.verify.engine import bind
    from glslx.verify.run import render_interpreter
    from glslx.verify.scene import default_scene

    frag = "varying vec3 frame;\nvoid main() { gl_FragColor = vec4(frame, 1.0); }\n"
    program = Program.from_sources([("t.vert", TANGENT_VERT, "vertex"), ("t.frag", frag, "fragment")])
    image = render_interpreter(TANGENT_VERT, frag, bind(default_scene(48, 48), program)).astype(int)
    drawn = np.any(image[..., :3] > 0, axis=-1)
    assert drawn.sum() > 200
    assert image[drawn, 0].max() <= 3 and image[drawn, 1].max() <= 3  # |n.t|, |n.b| ~ 0
    assert image[drawn, 2].min() >= 250  # |t x b| ~ 1
