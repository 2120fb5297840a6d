"""The lighting rules (W008-W010) and L007 report nothing on correct programs:
the corpus and piglit's GLSL 1.10 execution shaders (issue 15's acceptance);
on piglit's programs, linked, nor do the lecture's data-flow rules (W001-W005).
Every hit found while writing them was investigated; this keeps it at zero."""

from __future__ import annotations

from pathlib import Path

import pytest

from glslx.checking import check_files
from glslx.frontend import front_end_bytes
from glslx.link import link
from glslx.piglit import piglit_root, shader_tests
from glslx.program import Program
from glslx.rules.context import run_rules
from glslx.rules.registry import all_rules
from glslx.rules.selection import Selection

CODES = {"W008", "W009", "W010", "L007"}
ROOT = Path(__file__).resolve().parent.parent
SUFFIX = {"vertex": "vert", "fragment": "frag", "geometry": "geom"}


def test_no_lighting_finding_on_the_corpus():
    files = sorted(p for p in (ROOT / "corpus").rglob("*") if p.suffix in (".vert", ".frag"))
    inputs = [(str(p), p.read_bytes(), "vertex" if p.suffix == ".vert" else "fragment") for p in files]
    reports = check_files(inputs, Selection.build().for_path)
    assert len(files) > 40
    assert [(r.path, d.code, d.message) for r in reports for d in r.diagnostics if d.code in CODES] == []


#: The data-flow rules, judged on piglit's programs with their stages linked
#: (a fragment shader reads what its vertex shader wrote: issue 19).
DATA_FLOW_CODES = CODES | {"W001", "W002", "W003", "W004", "W005"}


def test_no_lighting_finding_on_the_piglit_glsl_110_execution_shaders():
    root = piglit_root()
    if root is None:
        pytest.skip("piglit is not installed")
    rules = [rule for rule in all_rules() if rule.code in DATA_FLOW_CODES]
    tests = shader_tests(root, "tests/spec/glsl-1.10/execution", "generated_tests/spec/glsl-1.10/execution")
    hits, analysed = [], 0
    for test in tests:
        fronts = [front_end_bytes(f"{test.path.name}.{i}.{SUFFIX[s.stage]}", s.text.encode(), s.stage)
                  for i, s in enumerate(test.shaders)]
        program = Program(fronts)
        for front in fronts:
            if front.unit is not None and not front.has_errors:
                analysed += 1
                hits += [(str(test.path), d.code, d.message) for d in run_rules(rules, front, (program,))]
        if fronts and not test.passthrough_vertex:
            hits += [(str(test.path), d.code, d.message) for d in link(Program(fronts)) if d.code in CODES]
    assert analysed > 3000
    assert hits == []
