"""Large draws in batches: bands of rows and bounded set-up give the image
one pass gives, in bounded memory."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest

import glslx.interp.fragments as fragments
import glslx.interp.spans as spans_module
from glslx.frontend import run_front_end
from glslx.interp.fragments import span_batches
from glslx.interp.pipeline import Framebuffer, LinkedProgram, draw
from glslx.interp.raster import Triangles
from glslx.interp.spans import row_spans
from glslx.render.state import FixedFunctionState
from glslx.source import SourceFile
from glslx.verify.scene import sphere_scene

VS = """varying vec3 n; varying vec4 c;
void main() { n = gl_Normal; c = gl_Vertex; gl_FrontColor = vec4(gl_Normal * 0.5 + 0.5, 1.0);
              gl_Position = ftransform(); }"""
FRAGMENT_BODIES = {
    "depth": "gl_FragColor = vec4(normalize(n) * 0.5 + 0.5, 1.0) * gl_Color;",
    "derivatives": "gl_FragColor = vec4(abs(dFdx(n.x)) * 20.0, abs(dFdy(c.y)) * 20.0, fwidth(c.z) * 9.0, 1.0);",
    "discard": "if (fract(c.x * 7.0) < 0.3) discard; gl_FragColor = vec4(gl_FragCoord.xy / 64.0, 0.5, 1.0);",
    "facing": "gl_FragColor = gl_FrontFacing ? gl_Color : vec4(gl_FragCoord.z, 0.0, 1.0, 1.0);",
}


def _program(body):
    fs = "varying vec3 n; varying vec4 c; void main() { " + body + " }"
    return LinkedProgram([run_front_end(SourceFile("b.vert", VS), "vertex")],
                         [run_front_end(SourceFile("b.frag", fs), "fragment")])


def _sphere(prog, depth_test):
    """The sphere with front and back faces overlapping at each pixel."""
    scene = sphere_scene(56, 46)
    obj = scene.objects[0]
    state = scene.fixed_function_state(obj)
    state.depth_test = depth_test
    fb = Framebuffer(scene.width, scene.height)
    fb.clear((0.1, 0.2, 0.3, 1.0))
    attrs = obj.mesh.unindexed()
    draw(prog, fb, state, attrs, len(attrs["gl_Vertex"]), "GL_TRIANGLES")
    return fb


@pytest.mark.parametrize("kind", sorted(FRAGMENT_BODIES))
@pytest.mark.parametrize("depth_test", [True, False])
def test_a_draw_in_small_batches_writes_what_one_batch_writes(monkeypatch, kind, depth_test):
    prog = _program(FRAGMENT_BODIES[kind])
    whole = _sphere(prog, depth_test)
    monkeypatch.setattr(fragments, "FRAGMENTS_AT_ONCE", 100)
    monkeypatch.setattr(spans_module, "ROWS_AT_ONCE", 30)
    cut = _sphere(prog, depth_test)
    assert whole.color.any()
    assert np.array_equal(whole.color, cut.color)
    assert np.array_equal(whole.depth, cut.depth)


def _random_triangles(count=300, seed=2):
    rng = np.random.default_rng(seed)
    window = np.concatenate([rng.uniform(-4, 68, (count, 3, 2)), rng.uniform(0, 1, (count, 3, 1)),
                             np.ones((count, 3, 1))], axis=2)
    return Triangles.setup(window)


def _fragments(spans, width):
    """(triangle, flat pixel) of every fragment of ``spans``, in order."""
    owner = spans.owners()
    k = np.arange(spans.total) - spans.first[owner]
    return spans.tri[owner], spans.y[owner] * width + spans.x0[owner] + k


def test_spans_set_up_in_row_chunks_are_the_spans_set_up_at_once(monkeypatch):
    tris = _random_triangles()
    at_once = row_spans(tris, 64, 64)
    monkeypatch.setattr(spans_module, "ROWS_AT_ONCE", 7)
    chunked = row_spans(tris, 64, 64)
    for name in ("tri", "y", "x0", "count", "first", "origin_x", "origin_y"):
        assert np.array_equal(getattr(at_once, name), getattr(chunked, name)), name


def test_batches_are_bounded_and_keep_every_pixels_fragments_in_draw_order():
    width = 64
    spans = row_spans(_random_triangles(), width, 64)
    budget = 256
    batches = list(span_batches(spans, width, budget))
    assert len(batches) > 4
    pieces = [_fragments(b, width) for b in batches]
    for b, (_tri, _) in zip(batches, pieces):
        assert (np.diff(b.tri) >= 0).all()  # triangle-major
        assert b.total <= 2 * budget
        rows = np.unique(b.y // max(2, budget // width & ~1))
        assert rows.size == 1  # one band
    tri = np.concatenate([p[0] for p in pieces])
    pid = np.concatenate([p[1] for p in pieces])
    all_tri, all_pid = _fragments(spans, width)
    assert sorted(zip(tri.tolist(), pid.tolist())) == sorted(zip(all_tri.tolist(), all_pid.tolist()))
    # Per pixel, the fragments come in the triangles' order.
    order = np.lexsort((np.arange(pid.size), pid))
    same_pixel = pid[order][1:] == pid[order][:-1]
    assert (tri[order][1:][same_pixel] > tri[order][:-1][same_pixel]).all()


def test_a_2048_square_draw_stays_within_a_memory_bound():
    """A full-window quad at 2048 x 2048 (4.2 million fragments, depth test
    on): the memory the draw allocates beyond the framebuffer stays bounded
    (one pass over every fragment at once took about 600 MiB)."""
    vs = "varying vec3 n; void main() { n = gl_Normal; gl_Position = gl_Vertex; }"
    fs = "varying vec3 n; void main() { gl_FragColor = vec4(normalize(n) * 0.5 + 0.5, 1.0); }"
    prog = LinkedProgram([run_front_end(SourceFile("m.vert", vs), "vertex")],
                         [run_front_end(SourceFile("m.frag", fs), "fragment")])
    fb = Framebuffer(2048, 2048, levels=True)
    quad = np.array([[-1, -1, 0.5, 1], [1, -1, 0.5, 1], [-1, 1, 0.5, 1], [1, 1, 0.5, 1.0]])
    normals = np.array([[0.0, 0.0, 1.0]] * 4)
    tracemalloc.start()
    try:
        draw(prog, fb, FixedFunctionState(depth_test=True), {"gl_Vertex": quad, "gl_Normal": normals}, 4,
             "GL_TRIANGLE_STRIP")
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert (fb.color[..., 2] == 255).all() and (fb.depth == 0.75).all()
    assert peak < 160 * 2**20, f"{peak / 2**20:.0f} MiB"
