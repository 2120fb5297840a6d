"""Whole draws: vertex stage, rasterization, fragment stage, RGBA8 writes, depth test."""

from __future__ import annotations

import numpy as np

from glslx.frontend import run_front_end
from glslx.interp.pipeline import Framebuffer, LinkedProgram, draw
from glslx.render.state import FixedFunctionState
from glslx.source import SourceFile
from glslx.verify.scene import sphere_scene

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


SPHERE_VS = """
varying vec3 n;
void main() { n = gl_Normal; gl_FrontColor = gl_Color; gl_Position = ftransform(); }
"""


def _sphere_program(fragment_body: str):
    vs = run_front_end(SourceFile("s.vert", SPHERE_VS), "vertex")
    fs = run_front_end(SourceFile("s.frag", "varying vec3 n; void main() { " + fragment_body + " }"), "fragment")
    return LinkedProgram([vs], [fs])


def _sphere_draw(prog, levels=False, fb=None):
    """A sphere of 32 x 16 quads (front and back faces overlap) with the depth test."""
    scene = sphere_scene(48, 40)
    obj = scene.objects[0]
    fb = fb or Framebuffer(scene.width, scene.height, levels=levels)
    fb.clear((0.1, 0.2, 0.3, 1.0))
    attrs = obj.mesh.unindexed()
    draw(prog, fb, scene.fixed_function_state(obj), attrs, len(attrs["gl_Vertex"]), "GL_TRIANGLES")
    return fb


SHADE = "gl_FragColor = vec4(normalize(n) * 0.5 + 0.5, 1.0) * gl_Color;"


def test_shading_before_or_after_the_depth_test_leaves_the_same_image_and_depths():
    early = _sphere_draw(_sphere_program(SHADE))  # depth known before shading: only winners shaded
    late = _sphere_draw(_sphere_program("if (gl_FragCoord.x < -1.0) discard; " + SHADE))  # all shaded
    assert np.array_equal(early.color, late.color)
    assert np.array_equal(early.depth, late.depth)
    assert (early.depth < 1).sum() > 500


def test_drawing_in_quads_for_derivatives_leaves_the_same_image():
    plain = _sphere_draw(_sphere_program(SHADE))
    quads = _sphere_draw(_sphere_program(SHADE + " gl_FragColor.a += 0.0 * dFdx(n.x);"))
    assert np.array_equal(plain.color, quads.color)
    assert np.array_equal(plain.depth, quads.depth)


def test_a_levels_framebuffer_draws_the_same_image_as_a_float_one():
    floats = _sphere_draw(_sphere_program(SHADE))
    levels = _sphere_draw(_sphere_program(SHADE), levels=True)
    assert np.array_equal(levels.color, np.rint(floats.color * 255).astype(np.uint8))


def test_framebuffers_that_are_views_of_larger_buffers_get_the_same_image():
    plain = _sphere_draw(_sphere_program(SHADE))
    h, w = plain.color.shape[:2]
    for levels in (False, True):
        dtype = np.uint8 if levels else np.float64
        view = Framebuffer(w, h, np.zeros((h, 2 * w, 4), dtype)[:, ::2], np.ones((h, 2 * w))[:, ::2])
        assert not view.color.flags.c_contiguous and view.levels == levels
        _sphere_draw(_sphere_program(SHADE), fb=view)
        expected = np.rint(plain.color * 255).astype(np.uint8) if levels else plain.color
        assert np.array_equal(view.color, expected)
        assert np.array_equal(view.depth, plain.depth)
