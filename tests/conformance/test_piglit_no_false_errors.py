"""No false errors: every shader of piglit's GLSL 1.10 execution and linker
``.shader_test`` files is a shader Mesa compiles, so glslx must report no
error-severity diagnostic on it.  Disagreements are listed, with a reason,
in ``expected_failures/no_false_errors.txt`` (test id: ``path:index``, the
index of the shader section in the file).
"""

from __future__ import annotations

import pytest

from glslx.frontend import run_front_end
from glslx.piglit import piglit_root, shader_tests
from glslx.semantic import analyze
from glslx.source import SourceFile

from .expected import judge, require_piglit

TREES = ("tests/spec/glsl-1.10/execution", "tests/spec/glsl-1.10/linker",
         "generated_tests/spec/glsl-1.10/execution")

pytestmark = pytest.mark.piglit

def parse_only(text: str, path: str = "<test>", stage: str = "fragment"):
    """Preprocess and parse without the semantic pass (the tests run it themselves)."""
    return run_front_end(SourceFile(path, text), stage, semantic=False)



def _collect():
    root = piglit_root()
    if root is None:
        return root, []
    cases = []
    for test in shader_tests(root, *TREES):
        rel = str(test.path.relative_to(root))
        for index, shader in enumerate(test.shaders):
            cases.append((f"{rel}:{index}", shader))
    return root, cases


ROOT, CASES = _collect()


def test_at_least_1000_shaders_are_found():
    require_piglit()
    assert len(CASES) >= 1000, f"only {len(CASES)} shaders found under {TREES}"


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_piglit_shader_has_no_false_errors(case):
    require_piglit()
    test_id, shader = case
    front = parse_only(shader.text, path=test_id, stage=shader.stage)
    errors = [d for d in front.diagnostics if d.is_error]
    if front.unit is not None and front.version is not None:
        analysis = analyze(front.unit, shader.stage, front.version, front.source,
                           extensions=front.preprocessed.extensions)
        errors += [d for d in analysis.diagnostics if d.is_error]
    shown = "; ".join(f"{d.code} {d.message} at {front.source.location(d.span.start).line}" for d in errors[:3])
    judge("no_false_errors", test_id, not errors, f"{test_id} ({shader.stage}): {shown}")
