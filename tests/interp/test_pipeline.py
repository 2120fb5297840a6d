"""Whole draws: vertex stage, rasterization, fragment stage, RGBA8 writes, depth test."""

from __future__ import annotations

import numpy as np

from glslx.frontend import run_front_end
from glslx.interp.pipeline import Framebuffer, LinkedProgram, draw
from glslx.interp.state import FixedFunctionState
from glslx.source import SourceFile

VS = "varying vec4 c; void main() { gl_Position = gl_Vertex; c = gl_Vertex * 0.5 + 0.5; }"
FS = "varying vec4 c; uniform float z; void main() { gl_FragColor = vec4(c.xy, z, 1.0); }"


def program():
    vs = run_front_end(SourceFile("t.vert", VS), "vertex")
    fs = run_front_end(SourceFile("t.frag", FS), "fragment")
    return LinkedProgram([vs], [fs])


def quad(z=0.0):
    return np.array([[-1, -1, z, 1], [1, -1, z, 1], [-1, 1, z, 1], [1, 1, z, 1.0]])


def test_a_full_window_quad_writes_every_pixel_with_interpolated_varyings():
    fb = Framebuffer(8, 8)
    draw(program(), fb, FixedFunctionState(), {"gl_Vertex": quad()}, 4, "GL_TRIANGLE_STRIP")
    # Pixel (x, y) centre (x + 0.5) / 8 of the way across.
    expected_red = np.round((np.arange(8) + 0.5) / 8 * 255) / 255
    assert np.allclose(fb.color[0, :, 0], expected_red)
    assert np.allclose(fb.color[:, 0, 1], expected_red)


def test_colours_are_clamped_and_quantised_like_an_rgba8_buffer():
    prog = program()
    prog.uniforms["z"] = np.array([2.0], np.float32)
    fb = Framebuffer(4, 4)
    draw(prog, fb, FixedFunctionState(), {"gl_Vertex": quad()}, 4, "GL_TRIANGLE_STRIP")
    assert (fb.color[..., 2] == 1.0).all()
    assert np.allclose(fb.color * 255, np.round(fb.color * 255))


def test_depth_test_less_keeps_the_nearer_draw():
    prog = program()
    state = FixedFunctionState(depth_test=True)
    fb = Framebuffer(4, 4)
    prog.uniforms["z"] = np.array([0.2], np.float32)
    draw(prog, fb, state, {"gl_Vertex": quad(-0.5)}, 4, "GL_TRIANGLE_STRIP")
    prog.uniforms["z"] = np.array([0.8], np.float32)
    draw(prog, fb, state, {"gl_Vertex": quad(0.5)}, 4, "GL_TRIANGLE_STRIP")
    assert np.allclose(fb.color[..., 2], np.round(0.2 * 255) / 255)
