"""Extension lookups in execution, on both back ends.

Each ``tests/shader_tests_extensions/*.shader_test`` exercises one rule of an
extension specification with probes of exact colours (rectangle lookups
address texels, array lookups round and clamp the layer, gradients and Lod
choose the mipmap level) and passes on Mesa's own ``shader_runner``.  The
interpreter runs the original program, the GL back end its 3.30 core
translation.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from glslx.shader_test.gl_backend import run_shader_test as run_on_gl
from glslx.shader_test.runner import run_shader_test as run_on_interpreter

TESTS = sorted((Path(__file__).parent / "shader_tests_extensions").glob("*.shader_test"))


def test_the_extension_execution_tests_are_found():
    assert len(TESTS) >= 3


@pytest.mark.parametrize("path", TESTS, ids=[p.stem for p in TESTS])
def test_the_interpreter_runs_the_original(path):
    outcome = run_on_interpreter(path)
    assert outcome.result == "pass", outcome.reason


@pytest.mark.parametrize("path", TESTS, ids=[p.stem for p in TESTS])
def test_gl_runs_the_330_translation(path):
    outcome = run_on_gl(path, target="330 core")
    assert outcome.result == "pass", outcome.reason


def test_a_hexadecimal_uniform_word_is_one_number():
    # piglit's shader_runner reads `uniform uint value 0x12345678` as one
    # number (strtoul); it was read as 0 and 12345678, and a test comparing
    # two such uniforms passed whatever the shader computed.
    from glslx.shader_test.commands import numbers, parse_uniform_values

    assert numbers("0x12345678") == [0x12345678]
    assert numbers("(0xff, -0x10, 2.5)") == [255.0, -16.0, 2.5]
    assert parse_uniform_values("uint", ["0x1e6a2c48"]) == [0x1e6a2c48]
    assert parse_uniform_values("int", ["0xffffffff"]) == [0xFFFFFFFF]
