"""``#pragma STDGL invariant(all)`` in translations: an error in a fragment
shader of every target (GLSL 1.20+ and ES 3.00 §4.6.1), valid in a vertex
shader."""

from __future__ import annotations

import pytest

import glslx
from glslx.translate.validate import glslang, validate

TARGETS = ("330 core", "410 core", "450 core", "300 es")
VS = "#pragma STDGL invariant(all)\nattribute vec2 aPos;\nvoid main() { gl_Position = vec4(aPos, 0.0, 1.0); }\n"
FS = "#pragma STDGL invariant(all)\nprecision mediump float;\nvoid main() { gl_FragColor = vec4(1.0, 0.5, 0.25, 1.0); }\n"


def _translate(target: str):
    result = glslx.translate({"a.vert": VS, "a.frag": FS}, target)
    assert result.ok, [(d.code, d.message) for d in result.diagnostics]
    return result


@pytest.mark.parametrize("target", TARGETS)
def test_invariant_all_pragma_becomes_a_comment_in_the_fragment_translation(target):
    out = _translate(target).sources["a.frag"]
    assert "// #pragma STDGL invariant(all)\n" in out
    assert "\n#pragma STDGL invariant(all)" not in out


@pytest.mark.parametrize("target", TARGETS)
def test_invariant_all_pragma_stays_in_the_vertex_translation(target):
    out = _translate(target).sources["a.vert"]
    assert "\n#pragma STDGL invariant(all)\n" in out and "// #pragma" not in out


@pytest.mark.parametrize("target", TARGETS)
def test_dropped_invariant_all_pragma_is_in_the_translation_notes(target):
    notes = _translate(target).manifest["notes"]
    assert any("#pragma STDGL invariant(all) dropped from a.frag" in n and target in n for n in notes), notes
    assert not any("a.vert" in n and "invariant(all)" in n for n in notes), notes


@pytest.mark.parametrize("target", TARGETS)
def test_translation_without_the_fragment_pragma_still_validates(target):
    if glslang() is None:
        pytest.fail("glslangValidator is not installed (run scripts/setup)")
    result = _translate(target)
    stages = [("vertex" if n.endswith(".vert") else "fragment", t) for n, t in result.sources.items()]
    verdict = validate(stages)
    assert verdict.ok, verdict.detail
