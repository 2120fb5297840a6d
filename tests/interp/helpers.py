"""Running small shaders on the interpreter in tests."""

from __future__ import annotations

import numpy as np

from glslx.frontend import run_front_end
from glslx.interp.compile import StageProgram
from glslx.source import SourceFile


def compile_stage(source: str, stage: str = "fragment", float_dtype=np.float32) -> StageProgram:
    fe = run_front_end(SourceFile(f"test.{stage[:4]}", source), stage)
    errors = [d.message for d in fe.diagnostics if d.is_error]
    assert not errors, errors
    return StageProgram([fe], stage, float_dtype)


def run_fragment(source: str, n: int, **globals_):
    """Run a fragment shader for ``n`` invocations; returns the context."""
    program = compile_stage(source)
    return program.run(n, dict(globals_), is_fragment=True)
