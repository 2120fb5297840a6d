"""The interpreter bounds a draw: a vertex count or a framebuffer beyond
its limits is a clear failure, in bounded time and memory, not a
``MemoryError`` after gigabytes (a fuzzed ``draw arrays GL_TRIANGLES 0
100000000`` grew to 11 GB)."""

from __future__ import annotations

import resource
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from glslx.interp.pipeline import (
    MAX_DRAW_VERTICES,
    MAX_FRAMEBUFFER_PIXELS,
    Framebuffer,
    InterpreterLimit,
    check_draw_count,
)
from glslx.shader_test.runner import run_shader_test

ROOT = Path(__file__).resolve().parents[2]

TEST = """[require]
GLSL >= 1.10
{size}
[vertex shader]
attribute vec4 piglit_vertex;
void main() {{ gl_Position = piglit_vertex; }}

[fragment shader]
void main() {{ gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); }}

[vertex data]
piglit_vertex/float/2
-1.0 -1.0
 1.0 -1.0
 1.0  1.0

[test]
{command}
probe all rgba 0.0 1.0 0.0 1.0
"""


def _write(tmp_path, command, size=""):
    path = tmp_path / "bounds.shader_test"
    path.write_text(TEST.format(command=command, size=size))
    return path


def test_huge_vertex_count_fails_with_the_bound(tmp_path):
    outcome = run_shader_test(_write(tmp_path, "draw arrays GL_TRIANGLES 0 100000000"))
    assert outcome.result == "fail"
    assert "100,000,000 vertices exceeds the interpreter's bound" in outcome.reason
    assert outcome.seconds < 30


def test_negative_vertex_count_fails_as_gl_invalid_value(tmp_path):
    outcome = run_shader_test(_write(tmp_path, "draw arrays GL_TRIANGLES 0 -3"))
    assert outcome.result == "fail" and "GL_INVALID_VALUE" in outcome.reason


def test_huge_window_fails_with_the_bound(tmp_path):
    outcome = run_shader_test(_write(tmp_path, "draw rect -1 -1 2 2", size="SIZE 100000 100000"))
    assert outcome.result == "fail" and "100000x100000 framebuffer" in outcome.reason


def test_draw_within_the_bounds_still_runs(tmp_path):
    outcome = run_shader_test(_write(tmp_path, "draw rect -1 -1 2 2"))
    assert outcome.result == "pass", outcome.reason


def test_bounds_are_checked_directly():
    check_draw_count(MAX_DRAW_VERTICES)
    with pytest.raises(InterpreterLimit):
        check_draw_count(MAX_DRAW_VERTICES + 1)
    with pytest.raises(InterpreterLimit):
        Framebuffer(MAX_FRAMEBUFFER_PIXELS, 2)
    with pytest.raises(InterpreterLimit):
        Framebuffer(0, 10)


def test_huge_draw_stays_within_a_memory_limit(tmp_path):
    """In a child limited to 1.5 GiB of address space the 10^8-vertex draw
    is reported, not a MemoryError."""
    path = _write(tmp_path, "draw arrays GL_TRIANGLES 0 100000000")
    code = textwrap.dedent(f"""
        from glslx.shader_test.runner import run_shader_test
        o = run_shader_test({str(path)!r})
        print(o.result, o.reason)
    """)
    limit = int(1.5 * 1024**3)

    def _limit():
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, preexec_fn=_limit,
                          timeout=300, cwd=ROOT)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "exceeds the interpreter's bound" in done.stdout and "MemoryError" not in done.stdout
