"""glslx checks, links and translates geometry shaders but does not execute
them: a ``.shader_test`` with a geometry stage fails with M067 on both back
ends (never a pass, never drawn without the stage), and ``verify`` refuses a
geometry shader with M067 (exit 2)."""

from __future__ import annotations

import pytest

from glslx.cli import main

TEST = """[require]
GLSL >= 1.20
GL_ARB_geometry_shader4

[vertex shader]
#version 120
void main() { gl_Position = gl_Vertex; }

[geometry shader]
#version 120
#extension GL_ARB_geometry_shader4: enable
void main() { for (int i = 0; i < gl_VerticesIn; i++) { gl_Position = gl_PositionIn[i]; EmitVertex(); } }

[geometry layout]
input type GL_TRIANGLES
output type GL_TRIANGLE_STRIP
vertices out 3

[fragment shader]
#version 120
void main() { gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); }

[test]
draw rect -1 -1 2 2
probe all rgba 0.0 1.0 0.0 1.0
"""


@pytest.mark.parametrize("body", [TEST, TEST.split("[test]")[0]], ids=["drawing", "compile-only"])
def test_a_shader_test_with_a_geometry_stage_fails_with_m067_on_the_interpreter(tmp_path, body):
    from glslx.shader_test.runner import FAIL, run_shader_test

    path = tmp_path / "g.shader_test"
    path.write_text(body)
    outcome = run_shader_test(path)
    assert outcome.result == FAIL and outcome.reason.startswith("M067")


def test_the_gl_back_end_gives_the_same_verdict(tmp_path):
    from glslx.shader_test.runner import FAIL, LoadedTest, load_test, shader_runner_verdict

    path = tmp_path / "g.shader_test"
    path.write_text(TEST)
    loaded = load_test(path)
    assert isinstance(loaded, LoadedTest)
    verdict = shader_runner_verdict(loaded)  # the GL back end's runner applies it before compiling
    assert verdict is not None and verdict.result == FAIL and verdict.reason.startswith("M067")


def test_the_shader_test_cli_reports_the_failure(tmp_path, capsys):
    path = tmp_path / "g.shader_test"
    path.write_text(TEST)
    assert main(["shader-test", str(path)]) == 1
    assert "M067" in capsys.readouterr().out


def test_verify_refuses_a_geometry_shader_with_m067(tmp_path, capsys):
    (tmp_path / "a.vert").write_text("void main() { gl_Position = gl_Vertex; }\n")
    (tmp_path / "a.geom").write_text("#version 120\n#extension GL_EXT_geometry_shader4 : enable\n"
                                     "void main() { EmitVertex(); }\n")
    assert main(["verify", str(tmp_path / "a.vert"), str(tmp_path / "a.geom")]) == 2
    assert "M067" in capsys.readouterr().err
