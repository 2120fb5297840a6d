"""``glslx verify`` verdicts that can be trusted: undefined results of the
original are inconclusive (exit 3), uniforms the scene leaves unset get
seeded non-degenerate values, and a FAIL says where it differs."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from glslx.cli import main
from glslx.frontend import run_front_end
from glslx.interp.pipeline import LinkedProgram
from glslx.source import SourceFile
from glslx.verify.scene import default_scene
from glslx.verify.uniform_sets import uniform_sets

VERT = "varying vec3 n;\nvoid main() { n = gl_NormalMatrix * gl_Normal; gl_Position = ftransform(); }\n"
# A hatching shader: with every uniform 0 it computes log2(0) = -inf and
# then inf * 0 = NaN.
HATCH = """uniform float density;
uniform float weight;
varying vec3 n;
void main() {
    float level = log2(density * weight);
    float stripe = fract(level * 4.0);
    gl_FragColor = vec4(vec3(stripe) * max(0.0, normalize(n).z), 1.0);
}
"""
NOISE = ("uniform float gain;\nvarying vec3 n;\nvoid main() { float r = fract(sin(gl_FragCoord.x * 12.9898 + "
         "gl_FragCoord.y * 78.233) * 43758.5453) * gain; gl_FragColor = vec4(r, r, r, 1.0); }\n")


@pytest.fixture
def program(tmp_path):
    def write(frag: str, scene: str | None = None):
        (tmp_path / "p.vert").write_text(VERT)
        (tmp_path / "p.frag").write_text(frag)
        args = [str(tmp_path / "p.vert"), str(tmp_path / "p.frag"), "--quiet", "--out", str(tmp_path / "out")]
        if scene is not None:
            (tmp_path / "s.toml").write_text(scene)
            args += ["--scene", str(tmp_path / "s.toml")]
        else:
            args += ["--size", "40x40"]
        return args
    return write


def uniform_types(frag: str) -> dict:
    fronts = [run_front_end(SourceFile("p.vert", VERT), "vertex"), run_front_end(SourceFile("p.frag", frag), "fragment")]
    return LinkedProgram([fronts[0]], [fronts[1]]).uniform_types


def test_nan_in_the_original_is_inconclusive_and_names_the_operation_and_uniforms(program, capsys):
    scene = 'name = "zero"\nsize = [40, 40]\n[uniforms]\ndensity = 0.0\nweight = 0.5\n[[objects]]\nmesh = "sphere"\n'
    assert main(["verify", *program(HATCH, scene)]) == 3
    out = capsys.readouterr().out
    assert "INCONCLUSIVE" in out and "FAIL" not in out
    assert re.search(r"`log2\(\)` at \S*p\.frag:5:", out) and "`density`, `weight`" in out  # the path as given


def test_inconclusive_in_json(program, capsys):
    scene = 'size = [24, 24]\n[uniforms]\ndensity = 0.0\nweight = 0.0\n[[objects]]\nmesh = "sphere"\n'
    assert main(["verify", "--json", *program(HATCH, scene)]) == 3
    payload = json.loads(capsys.readouterr().out)
    assert payload["verdict"] == "inconclusive" and payload["passed"] is False
    assert "log2()" in payload["nonfinite"][0]


def test_unset_uniforms_get_printed_seeded_values_and_the_hatching_shader_passes(program, capsys):
    args = program(HATCH)
    assert main(["verify", *args]) == 0
    first = capsys.readouterr().out
    sets = [line for line in first.splitlines() if line.startswith("uniform set ")]
    assert len(sets) == 3 and all("density = " in line and "weight = " in line for line in sets)
    assert main(["verify", *args]) == 0
    assert [line for line in capsys.readouterr().out.splitlines() if line.startswith("uniform set ")] == sets
    assert main(["verify", "--seed", "7", "--sets", "1", *args]) == 0
    other = [line for line in capsys.readouterr().out.splitlines() if line.startswith("uniform set ")]
    assert len(other) == 1 and "--seed 7" in other[0] and other[0] not in sets


def test_generated_values_are_deterministic_and_non_degenerate():
    frag = ("uniform float f; uniform vec3 v; uniform int i; uniform mat3 m; uniform float a[2];\n"
            "struct L { vec3 c; float k; }; uniform L light; uniform sampler2D tex;\nvarying vec3 n;\n"
            "void main() { gl_FragColor = texture2D(tex, n.xy) * (f + v.x + float(i) + m[0][0] + a[1] + light.k); }\n")
    types = uniform_types(frag)
    scene = default_scene(8, 8)
    sets = uniform_sets(types, scene, seed=3, count=2)
    again = uniform_sets(types, scene, seed=3, count=2)
    assert [s.uniforms for s in sets] == [s.uniforms for s in again]
    assert sets[0].uniforms != sets[1].uniforms
    values = sets[0].uniforms
    assert set(values) == {"f", "v", "i", "m", "a[0]", "a[1]", "light.c", "light.k", "tex"}
    assert all(0.25 <= x <= 1.0 for name in ("f", "v", "a[0]", "a[1]", "light.c", "light.k") for x in values[name])
    assert 1 <= values["i"][0] <= 3
    assert abs(np.linalg.det(np.array(values["m"]).reshape(3, 3))) > 0.1
    (texture,) = sets[0].textures
    assert values["tex"] == [texture.unit] and texture.image.min() >= 0.25


def test_a_uniform_the_scene_sets_is_not_generated():
    types = uniform_types(HATCH)
    scene = default_scene(8, 8)
    scene.uniforms = {"density": [0.5]}
    (first, *_) = uniform_sets(types, scene)
    assert list(first.uniforms) == ["weight"]
    scene.uniforms = {"density": [0.5], "weight": [0.5]}
    assert uniform_sets(types, scene) == []


def test_a_fail_says_which_objects_which_pixels_and_which_uniform_set(program, capsys):
    assert main(["verify", "--tolerance", "0,0", *program(NOISE)]) == 1
    out = capsys.readouterr().out
    differs = next(line for line in out.splitlines() if line.strip().startswith("differs:"))
    assert "px)" in differs and "pixels x " in differs and "(origin bottom left)" in differs
    assert "uniform set " in differs and "--seed 0" in differs
    assert any(name in differs for name in ("sphere", "square", "torus", "teapot"))


@pytest.mark.parametrize("frag, vert", [
    ("void main() { discard; }\n", VERT),
    ("void main() { gl_FragColor = vec4(0.0, 0.0, 0.0, 1.0); }\n", VERT),  # the background's colour
    ("void main() { gl_FragColor = vec4(1.0); }\n",
     "void main() { gl_Position = vec4(5.0, 5.0, 0.0, 1.0) + 0.0 * ftransform(); }\n"),
])
def test_an_original_that_draws_no_pixel_is_inconclusive_not_a_pass(program, capsys, frag, vert, tmp_path):
    """Both images are the background alone: they compare equal and test
    nothing about the translation."""
    args = program(frag)
    (tmp_path / "p.vert").write_text(vert)
    assert main(["verify", *args]) == 3
    out = capsys.readouterr().out
    assert "INCONCLUSIVE" in out and "PASS" not in out and "drew no pixel" in out
    assert main(["verify", *args, "--json"]) == 3
    row = json.loads(capsys.readouterr().out)
    assert row["verdict"] == "inconclusive" and row["covered_pixels"] == 0 and not row["passed"]


def test_an_original_that_draws_only_where_it_keeps_fragments_still_passes(program, capsys):
    frag = ("varying vec3 n;\nvoid main() { if (gl_FragCoord.x < 20.0) discard; "
            "gl_FragColor = vec4(normalize(n) * 0.5 + 0.5, 1.0); }\n")
    assert main(["verify", *program(frag), "--json"]) == 0
    row = json.loads(capsys.readouterr().out)
    assert row["verdict"] == "pass" and row["covered_pixels"] > 0


def test_a_difference_where_the_original_reads_a_never_assigned_local_is_inconclusive(program, capsys):
    """E440: the original's result is undefined (the interpreter reads zero,
    a driver may read anything), so a FAIL would blame the translation."""
    frag = ("varying vec3 n;\nvoid main() { vec3 sum; sum += normalize(n) * 0.5 + 0.5; "
            "gl_FragColor = vec4(sum, 1.0); }\n")
    code = main(["verify", *program(frag), "--json"])
    row = json.loads(capsys.readouterr().out)
    if row["verdict"] == "pass":  # the driver happened to read zero as well
        assert code == 0 and row["never_assigned"] == []
    else:
        assert code == 3 and row["verdict"] == "inconclusive"
        assert "`sum` is read but never assigned a value" in row["never_assigned"][0]


@pytest.mark.parametrize("matrix, read", [("mat2", "vec4(m[0], m[1])"), ("mat3", "vec4(m[2], 1.0)"),
                                          ("mat4", "m * vec4(0.2, 0.4, 0.6, 1.0) * 0.25")])
def test_an_unfed_matrix_attribute_reads_the_same_on_both_back_ends(program, capsys, tmp_path, matrix, read):
    """OpenGL 3.3 §2.7.2: a matrix attribute takes one generic attribute per
    column, each (0, 0, 0, 1) when nothing feeds it (a zero mat2/mat3; a mat4
    with a last row of ones): the interpreter gave the identity, the GL back
    end (0, 0, 0, 1) spread over the whole matrix."""
    args = program("varying vec4 c;\nvoid main() { gl_FragColor = vec4(c.xyz * 0.5 + 0.25, 1.0) + vec4(c.w * 0.25); }\n")
    (tmp_path / "p.vert").write_text(f"attribute {matrix} m;\nvarying vec4 c;\n"
                                     f"void main() {{ c = {read}; gl_Position = ftransform(); }}\n")
    assert main(["verify", *args, "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["verdict"] == "pass"
