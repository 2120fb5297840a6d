"""Every lint rule runs without raising on every shader piglit's GLSL 1.10
and 1.20 trees hold (compiler tests and the shaders of the ``.shader_test``
files) that compiles: a rule that raises turns ``glslx check`` into a
traceback (``run_rules`` names the rule and re-raises), so the conformance
suites, which do not run the rules, must not be the only shaders they see."""

from __future__ import annotations

import pytest

from glslx.piglit import compiler_tests, piglit_root, shader_tests
from glslx.program import Program
from glslx.rules.context import run_rules
from glslx.rules.registry import all_rules

TREES = ("tests/spec/glsl-1.10", "generated_tests/spec/glsl-1.10",
         "tests/spec/glsl-1.20", "generated_tests/spec/glsl-1.20")
SUFFIX = {"vertex": "vert", "fragment": "frag", "geometry": "geom"}


def _shaders(root):
    for test in compiler_tests(root, *TREES):
        yield f"{test.path}.{SUFFIX.get(test.stage, 'frag')}", test.text, test.stage
    for test in shader_tests(root, *TREES):
        for number, shader in enumerate(test.shaders):
            yield f"{test.path}.{number}.{SUFFIX.get(shader.stage, 'frag')}", shader.text, shader.stage


def test_no_rule_raises_on_a_piglit_shader():
    root = piglit_root()
    if root is None:
        pytest.fail("piglit is not installed: run scripts/setup")
    rules = list(all_rules())
    analysed, raised = 0, []
    for name, text, stage in _shaders(root):
        front = Program.from_sources([(name, text, stage)]).shaders[0]
        if front.analysis is None or front.has_errors:
            continue
        analysed += 1
        try:
            run_rules(rules, front)
        except RuntimeError as error:
            raised.append(str(error))
    assert analysed > 4000
    assert raised == []


def test_a_global_array_of_structs_written_by_member_is_no_crash():
    """piglit's glsl-1.10 shader ``a[0].f = 1.0`` on a global ``s a[1]``: the
    data flow keys a member's facts by (MEMBER, symbol, path), and the
    summary of the globals written skipped only variables."""
    source = ("struct s { vec4 v[1]; float f; };\ns a[1];\n"
              "void main() { a[0].v[0] = vec4(0.0); a[0].f = 1.0; gl_FragColor = vec4(0.0, a[0].f, 0.0, 1.0); }\n")
    front = Program.from_sources([("a.frag", source, "fragment")]).shaders[0]
    assert not front.has_errors
    assert [d.code for d in run_rules(list(all_rules()), front)] == []
