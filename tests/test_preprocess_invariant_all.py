"""``#pragma STDGL invariant(all)`` by stage and version (GLSL 1.20 §4.6.1,
GLSL ES 1.00 and 3.00 §4.6.1): "It is an error to use this pragma in a
fragment shader" from GLSL 1.20 and ES 3.00 on; ES 1.00 allows it."""

from __future__ import annotations

import pytest

from glslx.api import check
from glslx.diagnostics import Severity
from glslx.source import SourceFile
from glslx.syntax.preprocess import CODES, preprocess

BODY = "void main() { gl_FragColor = vec4(1.0); }\n"


def _errors(text: str, path: str) -> list[str]:
    pp = preprocess(SourceFile(path, text))
    return [d.code for d in pp.diagnostics if d.severity is Severity.ERROR]


def test_the_code_is_declared():
    assert CODES["P097"][0] == "invariant-all-in-fragment-shader"


@pytest.mark.parametrize("version", ["120", "130", "150", "330", "450", "300 es", "310 es"])
def test_invariant_all_pragma_in_a_fragment_shader_is_an_error(version):
    text = f"#version {version}\n#pragma STDGL invariant(all)\n"
    assert _errors(text, "a.frag") == ["P097"]


@pytest.mark.parametrize("spelling", ["STDGL invariant(all)", "STDGL  invariant ( all )"])
def test_invariant_all_pragma_error_points_at_the_directive(spelling):
    diags = [d for d in check(f"#version 120\n#pragma {spelling}\n{BODY}", stage="fragment") if d.code == "P097"]
    assert len(diags) == 1 and diags[0].severity is Severity.ERROR
    assert "fragment shader" in diags[0].message


@pytest.mark.parametrize("version", ["100", "110"])
def test_invariant_all_pragma_in_an_es_100_or_110_fragment_shader_is_accepted(version):
    # ES 1.00 §4.6.1 has no such restriction; 1.10 has no invariance (the
    # pragma is one the implementation does not recognise and ignores)
    assert _errors(f"#version {version}\n#pragma STDGL invariant(all)\n", "a.frag") == []


@pytest.mark.parametrize("version", ["100", "120", "330", "300 es"])
def test_invariant_all_pragma_in_a_vertex_shader_is_accepted(version):
    assert _errors(f"#version {version}\n#pragma STDGL invariant(all)\n", "a.vert") == []


def test_other_stdgl_pragmas_in_a_fragment_shader_are_accepted():
    assert _errors("#version 120\n#pragma STDGL invariant(none)\n#pragma STDGL something\n", "a.frag") == []
