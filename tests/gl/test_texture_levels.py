"""Both back ends sample the texels a scene's RGBA8 texture holds: a
program that magnifies the low bits of a texel (``fract(texel * 64)``)
draws the same picture on each, which it does not when one side reads the
given floats and the other their 8-bit levels."""

from __future__ import annotations

import numpy as np

from glslx.verify import meshes
from glslx.verify.scene import Camera, Scene, SceneObject, TextureSpec

VERT = "varying vec2 uv;\nvoid main() { uv = gl_MultiTexCoord0.xy; gl_Position = ftransform(); }\n"
FRAG = ("uniform sampler2D map;\nvarying vec2 uv;\n"
        "void main() { gl_FragColor = vec4(fract(texture2D(map, uv).rgb * 64.0), 1.0); }\n")


def test_a_seeded_texture_reads_the_same_texels_on_both_back_ends():
    from glslx.verify.run import render_gl, render_interpreter

    image = np.ones((8, 8, 4))
    image[..., :3] = np.random.default_rng(7).uniform(0.25, 1.0, (8, 8, 3))  # as verify seeds a sampler
    scene = Scene([SceneObject(meshes.square(), np.eye(4), (1, 1, 1, 1))], 32, 32,
                  camera=Camera(eye=(0.0, 0.0, 2.5)), uniforms={"map": [0]},
                  textures=[TextureSpec(0, image, "nearest")])
    original, translated = render_interpreter(VERT, FRAG, scene), render_gl(VERT, FRAG, scene)
    assert len(np.unique(original.reshape(-1, 4), axis=0)) > 16  # the texels, not a blank square
    differing = np.abs(original.astype(int) - translated.astype(int)).max(-1) > 3
    assert differing.mean() < 0.02, f"{differing.mean():.1%} of the pixels differ"
