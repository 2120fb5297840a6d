"""Built-in overloads of a later version (the translation target), E157.

GLSL 1.10 §8.3 defines ``min``, ``max``, ``clamp``, ``abs`` and ``sign`` for
genType (float) only; GLSL 1.30 adds the genIType overloads.  A strict
checker rejects ``min(int, int)`` in 1.10 code; the translator, whose
target has the overload, accepts it with a warning.
"""

from __future__ import annotations

from glslx.frontend import run_front_end
from glslx.source import SourceFile
from glslx.version import Version

INT_MIN = """#version 110
uniform int n;
void main() { int k = min(n, 4); gl_FragColor = vec4(float(k)); }
"""


def diagnostics(text: str, later=None):
    return run_front_end(SourceFile("t.frag", text), "fragment", later_builtins=later).diagnostics


def test_int_min_is_an_error_in_glsl_110_without_a_later_version():
    assert [d.code for d in diagnostics(INT_MIN) if d.is_error] == ["E070"]


def test_int_min_resolves_to_the_targets_overload_with_a_warning():
    found = diagnostics(INT_MIN, Version(330, "core"))
    assert not [d for d in found if d.is_error]
    assert [d.code for d in found] == ["E157"]
    assert "330 core" in found[0].message


def test_es_300_target_has_the_integer_overloads_too():
    text = "#version 100\nprecision mediump float;\nuniform int n;\n" \
           "void main() { gl_FragColor = vec4(float(abs(n))); }\n"
    assert [d.code for d in diagnostics(text)] == ["E070"]
    assert [d.code for d in diagnostics(text, Version(300, "es"))] == ["E157"]


def test_a_call_no_version_takes_stays_an_error():
    text = "#version 110\nvoid main() { gl_FragColor = vec4(min(true, false)); }\n"
    assert "E070" in [d.code for d in diagnostics(text, Version(330, "core"))]


def test_a_user_function_still_hides_the_later_builtins():
    text = "#version 110\nfloat min(float a, float b) { return a; }\n" \
           "void main() { gl_FragColor = vec4(float(min(1, 2))); }\n"
    assert "E070" in [d.code for d in diagnostics(text, Version(330, "core"))]


def test_float_calls_do_not_warn():
    text = "#version 110\nvoid main() { gl_FragColor = vec4(min(1.0, 2.0)); }\n"
    assert diagnostics(text, Version(330, "core")) == []
