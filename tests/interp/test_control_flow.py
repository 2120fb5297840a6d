"""Control flow under execution masks: every invocation takes its own path."""

from __future__ import annotations

import numpy as np

from .helpers import run_fragment

N = 6


def lanes():
    return np.arange(N, dtype=np.float32)


def test_if_else_runs_each_branch_only_for_its_invocations():
    ctx = run_fragment("""
        uniform float x;
        void main() { float y; if (x < 3.0) y = 1.0; else y = 2.0; gl_FragColor = vec4(y); }
    """, N, x=lanes())
    assert ctx.globals["gl_FragColor"][:, 0].tolist() == [1, 1, 1, 2, 2, 2]


def test_loop_runs_until_every_invocation_has_left_it():
    ctx = run_fragment("""
        uniform float x;
        void main() { float s = 0.0; for (float i = 0.0; i < x; i += 1.0) s += 1.0; gl_FragColor = vec4(s); }
    """, N, x=lanes())
    assert ctx.globals["gl_FragColor"][:, 0].tolist() == [0, 1, 2, 3, 4, 5]


def test_break_and_continue_apply_per_invocation():
    ctx = run_fragment("""
        uniform float x;
        void main() {
            float s = 0.0;
            for (int i = 0; i < 10; i++) {
                if (float(i) == 1.0) continue;
                if (float(i) >= x) break;
                s += 1.0;
            }
            gl_FragColor = vec4(s);
        }
    """, N, x=lanes())
    # i = 0 counts; i = 1 skipped; i = 2.. count while i < x.
    assert ctx.globals["gl_FragColor"][:, 0].tolist() == [0, 1, 1, 2, 3, 4]


def test_early_return_keeps_the_value_of_the_returning_invocations():
    ctx = run_fragment("""
        uniform float x;
        float f(float v) { if (v > 2.0) return 10.0; return v; }
        void main() { gl_FragColor = vec4(f(x)); }
    """, N, x=lanes())
    assert ctx.globals["gl_FragColor"][:, 0].tolist() == [0, 1, 2, 10, 10, 10]


def test_discard_marks_only_the_discarding_invocations():
    ctx = run_fragment("""
        uniform float x;
        void main() { if (x > 3.5) discard; gl_FragColor = vec4(1.0); }
    """, N, x=lanes())
    assert ctx.discarded.tolist() == [False, False, False, False, True, True]


def test_out_parameters_are_copied_back_for_active_invocations_only():
    ctx = run_fragment("""
        uniform float x;
        void set(out float r) { r = 7.0; }
        void main() { float r = 1.0; if (x < 2.0) set(r); gl_FragColor = vec4(r); }
    """, N, x=lanes())
    assert ctx.globals["gl_FragColor"][:, 0].tolist() == [7, 7, 1, 1, 1, 1]


def test_dynamic_array_writes_touch_one_element_per_invocation():
    ctx = run_fragment("""
        uniform float x;
        void main() { float a[4]; for (int i = 0; i < 4; i++) a[i] = 0.0;
                      a[int(x) - 4 * (int(x) / 4)] = 1.0;
                      gl_FragColor = vec4(a[0], a[1], a[2], a[3]); }
    """, N, x=lanes())
    colour = ctx.globals["gl_FragColor"]
    assert colour.sum(axis=1).tolist() == [1] * N
    assert np.argmax(colour, axis=1).tolist() == [0, 1, 2, 3, 0, 1]


def test_logical_and_evaluates_its_right_side_only_where_the_left_is_true():
    ctx = run_fragment("""
        uniform float x;
        float count = 0.0;
        bool bump() { count += 1.0; return true; }
        void main() { bool b = x > 2.0 && bump(); gl_FragColor = vec4(count); }
    """, N, x=lanes())
    assert ctx.globals["gl_FragColor"][:, 0].tolist() == [0, 0, 0, 1, 1, 1]
