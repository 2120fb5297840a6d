"""glslx.moderngl.program: the lecture's Lambert program on a core context."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import glslx.moderngl
from glslx.gl.context import shared_context
from glslx.verify.scene import Camera

CORPUS = Path(__file__).resolve().parents[2] / "corpus" / "lambert"
SIZE = 64


def _render(prog, ctx, colour=(1.0, 1.0, 1.0, 1.0)):
    # The lecture's square in the x,y-plane with normal <0,0,1>, two triangles.
    corners = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, -1, 0], [1, 1, 0], [-1, 1, 0]], "f4")
    columns = {"gl_Vertex": corners, "gl_Normal": np.tile([0, 0, 1], (6, 1)), "gl_Color": np.tile(colour, (6, 1))}
    buffers, content = [], []
    for legacy, data in columns.items():
        if prog.legacy.attribute_location(legacy) >= 0:
            buffers.append(ctx.buffer(np.asarray(data, "f4").tobytes()))
            content.append((buffers[-1], f"{data.shape[1]}f", prog.legacy.attribute_name(legacy)))
    vao = ctx.vertex_array(prog.program, content)
    fbo = ctx.simple_framebuffer((SIZE, SIZE))
    fbo.use()
    fbo.clear(0, 0, 0, 0)
    vao.render()
    pixels = np.frombuffer(fbo.read(components=4), np.uint8).reshape(SIZE, SIZE, 4) / 255.0
    vao.release()
    for vbo in buffers:
        vbo.release()
    fbo.release()
    return pixels


def _lambert(prog, ctx, modelview, projection):
    """Lambert's prediction: max(0, dot(normalize(L - p), n)) at each pixel centre."""
    inv = np.linalg.inv(projection @ modelview)
    out = np.zeros((SIZE, SIZE))
    for row in range(SIZE):
        for col in range(SIZE):
            ndc = np.array([(col + 0.5) / SIZE * 2 - 1, (row + 0.5) / SIZE * 2 - 1])
            near, far = inv @ [*ndc, -1, 1], inv @ [*ndc, 1, 1]
            near, far = near[:3] / near[3], far[:3] / far[3]
            t = -near[2] / (far[2] - near[2])
            point = np.append(near + t * (far - near), 1)
            eye = (modelview @ point)[:3]
            n = np.linalg.inv(modelview[:3, :3]).T @ [0, 0, 1]
            n /= np.linalg.norm(n)
            light = np.array([-1.0, 2.0, 3.0]) - eye
            out[row, col] = max(0.0, float(np.dot(light / np.linalg.norm(light), n)))
    return out


def test_the_lit_square_is_lit_as_lambert_predicts():
    ctx = shared_context()
    prog = glslx.moderngl.program(ctx, vertex_shader=(CORPUS / "lambert.vert").read_text(),
                                  fragment_shader=(CORPUS / "lambert.frag").read_text())
    camera = Camera(eye=(0.0, 0.0, 4.0), fovy=40.0)
    prog.legacy.modelview = camera.view_matrix()
    prog.legacy.projection = camera.projection_matrix(1.0)
    pixels = _render(prog, ctx)
    expected = _lambert(prog, ctx, camera.view_matrix(), camera.projection_matrix(1.0))
    # Gouraud: per-vertex cosines interpolated, so compare where the square
    # is and with a tolerance for the interpolation of a nearly linear term.
    covered = pixels[..., 3] > 0
    assert covered[SIZE // 2, SIZE // 2]
    for row, col in ((SIZE // 2, SIZE // 2), (20, 20), (40, 44), (28, 36)):
        assert abs(pixels[row, col, 0] - expected[row, col]) < 0.06, (row, col)
    # The light is up and to the left: the top-left corner is brighter than the bottom right.
    assert pixels[44, 20, 0] > pixels[20, 44, 0]


def test_legacy_attributes_have_locations_and_unknown_ones_minus_one():
    ctx = shared_context()
    prog = glslx.moderngl.program(ctx, vertex_shader=(CORPUS / "lambert.vert").read_text(),
                                  fragment_shader=(CORPUS / "lambert.frag").read_text())
    assert prog.legacy.attribute_location("gl_Vertex") >= 0
    assert prog.legacy.attribute_location("gl_Normal") >= 0
    assert prog.legacy.attribute_location("gl_MultiTexCoord3") == -1


def test_light_and_material_set_by_legacy_name_reach_the_uniforms():
    ctx = shared_context()
    vs = ("void main() { gl_FrontColor = gl_LightSource[0].diffuse * gl_FrontMaterial.diffuse;"
          " gl_Position = ftransform(); }")
    fs = "void main() { gl_FragColor = gl_Color; }"
    prog = glslx.moderngl.program(ctx, vertex_shader=vs, fragment_shader=fs)
    prog.legacy.light[0].diffuse = (1.0, 0.5, 0.25, 1.0)
    prog.legacy.front_material.diffuse = (0.5, 1.0, 1.0, 1.0)
    pixels = _render(prog, ctx)
    assert np.allclose(pixels[SIZE // 2, SIZE // 2], [0.5, 0.5, 0.25, 1.0], atol=2 / 255)
