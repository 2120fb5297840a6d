"""The translator's merging, 1D-as-2D textures and ES rewrites, rendered.

Each case is a small ``.shader_test`` run by the GL back end on the
headless context, translated for 3.30 core and for ES 3.00 (the driver
compiles ES 3.00 shaders in a desktop context, GL_ARB_ES3_compatibility),
so the rewrites are checked by what they draw, not only by a compiler.
"""

from __future__ import annotations

import pytest

from glslx.shader_test.gl_backend import run_shader_test

TARGETS = ("330 core", "300 es")

TESTS = {
    "texture1d": """
[require]
GLSL >= 1.10

[fragment shader]
uniform sampler1D ramp;
void main() { gl_FragColor = texture1D(ramp, gl_TexCoord[0].x); }

[test]
uniform int ramp 0
texture rgbw 1D 0
draw rect tex -1 -1 2 2 0 0 1 1
relative probe rgba (0.125, 0.5) (1.0, 0.0, 0.0, 1.0)
relative probe rgba (0.375, 0.5) (0.0, 1.0, 0.0, 1.0)
relative probe rgba (0.625, 0.5) (0.0, 0.0, 1.0, 1.0)
relative probe rgba (0.875, 0.5) (1.0, 1.0, 1.0, 1.0)
""",
    "shadow1d_proj": """
[require]
GLSL >= 1.10

[vertex shader]
varying vec4 coord;
void main() { gl_Position = gl_Vertex; coord = gl_Vertex + 1.0; }

[fragment shader]
uniform sampler1DShadow depth;
varying vec4 coord;
void main() { gl_FragColor = shadow1DProj(depth, vec4(coord.x, 0.0, coord.y, 2.0)); }

[test]
uniform int depth 0
texture shadow1D 0 (32)
draw rect -1 -1 2 2
relative probe rgba (0.0, 0.1) (1.0, 1.0, 1.0, 1.0)
relative probe rgba (0.9, 1.0) (1.0, 1.0, 1.0, 1.0)
relative probe rgba (0.1, 0.0) (0.0, 0.0, 0.0, 1.0)
relative probe rgba (1.0, 0.9) (0.0, 0.0, 0.0, 1.0)
""",
    "two_fragment_shaders": """
[require]
GLSL >= 1.10

[fragment shader]
float values[];
uniform vec4 tint;
float pick();
float abs(float x) { return x + 0.5; }
void main() { values[2] = 0.25; gl_FragColor = vec4(pick(), abs(0.0), values[2], 1.0) * tint; }

[fragment shader]
float values[];
uniform vec4 tint;
float pick() { return abs(-0.75) * tint.a; }

[test]
uniform vec4 tint 1.0 1.0 1.0 1.0
draw rect -1 -1 2 2
probe all rgba 0.75 0.5 0.25 1.0
""",
    "global_initializers": """
[require]
GLSL >= 1.10

[fragment shader]
uniform vec4 base;
vec4 half_base = base * 0.5;
vec4 shown = half_base + vec4(0.0, 0.25, 0.0, 0.0);
void main() { gl_FragColor = shown; }

[test]
uniform vec4 base 0.5 0.0 1.0 2.0
draw rect -1 -1 2 2
probe all rgba 0.25 0.25 0.5 1.0
""",
    "clip_vertex": """
[require]
GLSL >= 1.10

[vertex shader]
void main() { gl_Position = gl_Vertex; gl_ClipVertex = gl_Vertex; gl_FrontColor = vec4(0.0, 1.0, 0.0, 1.0); }

[fragment shader]
void main() { gl_FragColor = gl_Color; }

[test]
clear color 0.0 0.0 0.0 0.0
clear
enable GL_CLIP_PLANE0
clip plane 0 1.0 0.0 0.0 0.0
draw rect -1 -1 2 2
relative probe rgba (0.25, 0.5) (0.0, 0.0, 0.0, 0.0)
relative probe rgba (0.75, 0.5) (0.0, 1.0, 0.0, 1.0)
""",
    "sampler_in_a_struct_with_a_renamed_member": """
[require]
GLSL >= 1.10

[fragment shader]
struct S { vec4 mix; sampler2D sampler; };
uniform S tex;
void main() { gl_FragColor = texture2D(tex.sampler, vec2(0.75, 0.75)) * tex.mix; }

[test]
uniform int tex.sampler 0
uniform vec4 tex.mix 0.5 0.5 0.5 1.0
texture rgbw 0 (8, 8)
draw rect -1 -1 2 2
probe all rgba 0.5 0.5 0.5 1.0
""",
}


@pytest.mark.parametrize("target", TARGETS)
@pytest.mark.parametrize("name", sorted(TESTS))
def test_translation_draws_what_the_legacy_program_draws(name, target, tmp_path):
    path = tmp_path / f"{name}.shader_test"
    path.write_text(TESTS[name].lstrip())
    outcome = run_shader_test(path, target=target)
    assert outcome.result == "pass", outcome.reason
