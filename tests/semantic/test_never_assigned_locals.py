"""E440: a local read but never assigned a value (declared without an
initializer; only compound assignments or ++/-- write it, and they read it
first).  Mesa warns "used uninitialized" on such reads."""

from __future__ import annotations

import pytest

from .test_basics import analyze_text


def found(body: str, globals_: str = "", header: str = "") -> list[str]:
    analysis = analyze_text(f"{header}{globals_}\nvoid main() {{ {body} }}\n")
    errors = [f"{d.code} {d.message}" for d in analysis.diagnostics if d.is_error]
    assert not errors, errors
    return [d.code for d in analysis.diagnostics]


@pytest.mark.parametrize("body", [
    "vec3 sum; for (int i = 0; i < 4; i++) sum += vec3(1.0); gl_FragColor = vec4(sum, 1.0);",
    "float x; gl_FragColor = vec4(x);",
    "int n; n++; gl_FragColor = vec4(float(n));",
    "vec4 c; c *= 2.0; gl_FragColor = c;",
    "float a[2]; a[0] += 1.0; gl_FragColor = vec4(a[0]);",
])
def test_a_local_only_read_or_accumulated_is_e440(body):
    assert found(body) == ["E440"]


@pytest.mark.parametrize("body", [
    "vec3 sum = vec3(0.0); for (int i = 0; i < 4; i++) sum += vec3(1.0); gl_FragColor = vec4(sum, 1.0);",
    "vec3 sum; sum = vec3(0.0); sum += vec3(1.0); gl_FragColor = vec4(sum, 1.0);",
    "vec4 c; c.x = 1.0; c.yzw = vec3(0.0); gl_FragColor = c;",
    "float x; if (gl_FragCoord.x > 1.0) x = 1.0; gl_FragColor = vec4(x);",  # some path assigns it
    "float x; set(x); gl_FragColor = vec4(x);",
    "float unused; gl_FragColor = vec4(1.0);",
])
def test_a_local_some_statement_assigns_is_fine(body):
    assert found(body, "void set(out float v) { v = 1.0; }") == []


def test_the_length_of_an_unassigned_array_reads_no_value():
    assert found("float a[3]; gl_FragColor = vec4(float(a.length()));", header="#version 120\n") == []


def test_the_warning_points_at_the_first_read_and_says_how_to_initialise(capsys):
    text = "void main() {\n    vec3 sum;\n    sum += vec3(1.0);\n    gl_FragColor = vec4(sum, 1.0);\n}\n"
    diagnostic = next(d for d in analyze_text(text).diagnostics if d.code == "E440")
    assert diagnostic.severity.name == "WARNING"
    assert text[diagnostic.span.start:diagnostic.span.end] == "sum" and diagnostic.span.start == text.index("sum +=")
    assert "`vec3 sum = vec3(0.0);`" in diagnostic.help
