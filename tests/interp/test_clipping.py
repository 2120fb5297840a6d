"""Clipping all triangles of a draw at once gives what clipping each one gives."""

from __future__ import annotations

import numpy as np

import glslx.interp.pipeline as pipeline
import glslx.interp.raster as raster
from glslx.frontend import run_front_end
from glslx.interp.clipping import clip_polygons, clip_to_window, polygon_areas, view_volume_distances
from glslx.interp.pipeline import Framebuffer, LinkedProgram, draw
from glslx.interp.raster import VIEW_VOLUME, Viewport, clip_polygon, signed_area
from glslx.render.state import FixedFunctionState, frustum_matrix
from glslx.source import SourceFile

USER_PLANES = np.array([[1.0, 0.3, 0.0, 0.2], [-0.2, 1.0, 0.5, 0.3]])


def _triangles(rng, count=400):
    """Clip positions spread around the view volume (many crossing one or
    several planes, some behind the eye, some wholly outside) and two attributes."""
    xyz = rng.uniform(-3, 3, (count, 3, 3))
    w = rng.uniform(-0.5, 2.0, (count, 3, 1))
    xyz[:40] = rng.uniform(-0.9, 0.9, (40, 3, 3))  # inside
    w[:40] = 1.0
    return np.concatenate([xyz, w, rng.standard_normal((count, 3, 2))], axis=2)


def _distances(data):
    position = data[:, :, :4].reshape(-1, 4)
    view = view_volume_distances(position)
    user = position @ USER_PLANES.T
    return np.concatenate([view, user], axis=1).reshape(data.shape[0], 3, -1)


def test_view_volume_distances_are_the_plane_equations():
    position = np.random.default_rng(1).uniform(-2, 2, (50, 4))
    assert np.array_equal(view_volume_distances(position), position @ VIEW_VOLUME.T)


def test_bulk_clipping_gives_the_one_polygon_clipper_result_bit_for_bit():
    data = _triangles(np.random.default_rng(7))
    distances = _distances(data)
    poly, count = clip_polygons(data, distances)
    lengths = set()
    for t in range(data.shape[0]):
        expected = clip_polygon(data[t], distances[t])
        lengths.add(len(expected))
        assert count[t] == (len(expected) if len(expected) >= 3 else 0), t
        assert np.array_equal(poly[t, :count[t]], expected.reshape(-1, data.shape[2])[:count[t]]), t
    assert {0, 3}.issubset(lengths) and max(lengths) >= 6  # empty, untouched and many-sided polygons


def test_polygon_areas_are_the_one_polygon_areas_bit_for_bit():
    rng = np.random.default_rng(5)
    for m in range(3, 14):  # below and above numpy's eight-term pairwise summation
        window = rng.uniform(-1e3, 1e3, (20, m, 4))
        areas = polygon_areas(window, np.full(20, m))
        assert [float(a) for a in areas] == [signed_area(w) for w in window]


def _clip_one_by_one(data, distances, viewport):
    """The reference: each triangle clipped, fanned and faced on its own."""
    windows, attrs, fronts = [], [], []
    for t in range(data.shape[0]):
        inside = np.all(distances[t] >= 0)
        polygon = data[t] if inside else clip_polygon(data[t], distances[t])
        if len(polygon) < 3:
            continue
        with np.errstate(all="ignore"):
            win = viewport.to_window(polygon[:, :4])
            front = signed_area(win) > 0
        for k in range(1, len(polygon) - 1):
            windows.append(win[[0, k, k + 1]])
            attrs.append(polygon[[0, k, k + 1], 4:])
            fronts.append(front)
    return np.stack(windows), np.stack(attrs), np.array(fronts)


def test_clipped_triangles_are_fanned_in_place_in_draw_order():
    data = _triangles(np.random.default_rng(11))
    distances = _distances(data)
    corners = np.arange(3 * data.shape[0]).reshape(-1, 3)
    viewport = Viewport(0, 0, 37, 29)
    got = clip_to_window(data, corners, distances.reshape(-1, distances.shape[2]), viewport)
    expected = _clip_one_by_one(data, distances, viewport)
    assert got[0].shape[0] > data.shape[0] // 2
    for a, b in zip(got, expected):
        assert np.array_equal(a, b, equal_nan=True)


def _program(vs, fs):
    return LinkedProgram([run_front_end(SourceFile("t.vert", vs), "vertex")],
                         [run_front_end(SourceFile("t.frag", fs), "fragment")])


def test_a_draw_crossing_every_plane_clips_without_a_per_triangle_clipper(monkeypatch):
    """Triangles around and behind the eye, with two user planes: the draw
    clips them all in array operations (the one-polygon clipper is not called)
    and draws the clipped fans: every pixel it writes passes both planes."""
    prog = _program("varying vec4 e; void main() { e = gl_Vertex; gl_ClipVertex = gl_Vertex; "
                    "gl_Position = ftransform(); }",
                    "varying vec4 e; uniform vec4 p0; uniform vec4 p1; void main() {"
                    " bool kept = dot(p0, e) > -1e-4 && dot(p1, e) > -1e-4;"
                    " gl_FragColor = vec4(1.0, kept ? 1.0 : 0.0, 0.0, 1.0); }")
    prog.uniforms["p0"], prog.uniforms["p1"] = (plane[None].astype(np.float32) for plane in USER_PLANES)
    rng = np.random.default_rng(3)
    vertices = np.concatenate([rng.uniform(-3, 3, (900, 3)), np.ones((900, 1))], axis=1)
    state = FixedFunctionState(depth_test=True, projection=frustum_matrix(-0.5, 0.5, -0.4, 0.4, 0.5, 6))
    state.clip_enabled[0] = state.clip_enabled[1] = True
    state.clip_planes[0], state.clip_planes[1] = USER_PLANES

    def refuse(*args):
        raise AssertionError("a triangle was clipped on its own")

    monkeypatch.setattr(raster, "clip_polygon", refuse)
    monkeypatch.setattr(pipeline, "clip_polygon", refuse, raising=False)
    fb = Framebuffer(40, 32)
    draw(prog, fb, state, {"gl_Vertex": vertices}, 900, "GL_TRIANGLES")
    written = fb.color[..., 0] > 0
    assert written.sum() > 50
    assert (fb.color[..., 1][written] == 1.0).all()
