"""Per-invocation selection under execution masks, and its every-lane shortcut."""

from __future__ import annotations

import numpy as np
import pytest

from glslx.interp import values as V

from .helpers import compile_stage


def test_select_with_every_invocation_active_gives_what_the_masked_select_gives():
    rng = np.random.default_rng(0)
    old = {"a": rng.random((6, 3)).astype(np.float32), "b": [rng.random(6), rng.random(6)]}
    new = {"a": rng.random((6, 3)).astype(np.float32), "b": [rng.random(6), rng.random(6)]}
    full = np.ones(6, bool)
    got = V.select(full, new, old)
    assert got["a"] is new["a"] and got["b"][1] is new["b"][1]
    assert np.array_equal(got["a"], np.where(full[:, None], new["a"], old["a"]))


def test_select_converts_where_the_new_value_has_another_layout():
    old = np.zeros((4, 2), np.float32)
    got = V.select(np.ones(4, bool), np.ones((4, 2)), old)  # float64 into float32 storage
    assert got.dtype == np.result_type(np.float64, np.float32) and (got == 1).all()
    scalar_into_vector = V.select(np.ones(4, bool), np.float32(2.0) * np.ones((4, 1), np.float32), old)
    assert scalar_into_vector.shape == (4, 2)


def test_select_keeps_the_old_value_of_inactive_invocations():
    mask = np.array([True, False, True, False])
    got = V.select(mask, np.ones((4, 2)), np.zeros((4, 2)))
    assert got[:, 0].tolist() == [1, 0, 1, 0]


SHADER = """
    uniform float x;
    struct S { vec3 v; float f; };
    float half_of(float a) { return a * 0.5; }
    S make(float a) { S s; s.v = vec3(a, 2.0 * a, 3.0); s.f = half_of(a); return s; }
    void main() {
        S s = make(x);
        vec3 n = normalize(s.v);
        n.xz = n.zx;
        float k = max(0.0, dot(n, vec3(0.0, 1.0, 0.0)));
        if (x > 2.0) k = -k;
        gl_FragColor = vec4(n * k, s.f);
    }
"""


@pytest.mark.parametrize("lanes", [np.arange(6, dtype=np.float32), np.full(6, 1.5, np.float32)])
def test_programs_compute_the_same_with_and_without_the_every_lane_shortcut(monkeypatch, lanes):
    shortcut = compile_stage(SHADER).run(6, {"x": lanes}, is_fragment=True).globals["gl_FragColor"]

    def masked_select(mask, new, old):
        if mask is None:
            return new
        if isinstance(old, dict):
            return {k: masked_select(mask, new[k], old[k]) for k in old}
        if isinstance(old, list):
            return [masked_select(mask, a, b) for a, b in zip(new, old)]
        return np.where(V.mask_for(mask, old), new, old)

    monkeypatch.setattr(V, "select", masked_select)
    masked = compile_stage(SHADER).run(6, {"x": lanes}, is_fragment=True).globals["gl_FragColor"]
    assert masked.dtype == shortcut.dtype
    assert np.array_equal(np.asarray(masked), np.asarray(shortcut))
