"""A call valid only in the target (``min(int, int)`` in 1.10 code) is
translated with warning E157 and exit status 0."""

from __future__ import annotations

import glslx

VERTEX = """#version 110
uniform int n;
void main() {
  float x = 0.0;
  for (int i = 0; i < min(n, 4); i++) x += 1.0;
  gl_Position = gl_Vertex + vec4(x);
}
"""


def test_int_min_translates_with_a_warning():
    result = glslx.translate({"a.vert": VERTEX}, target="330 core")
    assert not [d for d in result.diagnostics if d.is_error]
    assert [d.code for d in result.diagnostics] == ["E157"]
    assert "i < min(n, 4)" in result.sources["a.vert"]


def test_cli_exit_status_is_zero_and_the_warning_is_shown(tmp_path, capsys):
    from glslx.cli import main

    path = tmp_path / "a.vert"
    path.write_text(VERTEX)
    assert main(["translate", str(path), "-o", str(tmp_path / "out")]) == 0
    assert "E157" in capsys.readouterr().err
