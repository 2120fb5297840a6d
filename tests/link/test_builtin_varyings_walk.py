"""L007's scan of the trees: one walk a shader, none for a shader that uses
none of the fixed-function varyings (the link phase's cost on large programs)."""

from __future__ import annotations

from glslx.link import builtin_varyings

from .util import program

V, F = "vertex", "fragment"


def _counting_walk(monkeypatch) -> list[int]:
    walks: list[int] = []
    real = builtin_varyings.walk

    def walk(node):
        walks.append(1)
        return real(node)

    monkeypatch.setattr(builtin_varyings, "walk", walk)
    return walks


def test_a_shader_without_fixed_function_varyings_is_not_walked(monkeypatch):
    walks = _counting_walk(monkeypatch)
    vs = "uniform vec4 p;\nvoid main() { gl_Position = p; }\n"
    fs = "uniform vec4 c;\nvoid main() { gl_FragColor = c; }\n"
    assert builtin_varyings.check_builtin_varyings(program((V, vs), (F, fs))) == []
    assert walks == []


def test_a_shader_is_walked_once_and_the_finding_stays(monkeypatch):
    walks = _counting_walk(monkeypatch)
    vs = "void main() { gl_TexCoord[0] = gl_MultiTexCoord0; gl_Position = ftransform(); }\n"
    fs = "uniform sampler2D t;\nvoid main() { gl_FragColor = texture2D(t, gl_TexCoord[1].st) * gl_Color; }\n"
    found = builtin_varyings.check_builtin_varyings(program((V, vs), (F, fs)))
    assert sorted(d.message.split("`")[1] for d in found) == ["gl_Color", "gl_TexCoord[1]"]
    assert len(walks) == 2  # the vertex shader's and the fragment shader's tree, once each
