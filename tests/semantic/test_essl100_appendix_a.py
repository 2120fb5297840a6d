"""GLSL ES 1.00 Appendix A ("Limitations for ES 2.0") §4 and §5, from the
GLSL ES 1.00.17 specification: warnings E436-E439 (WebGL 1 rejects what
they report: its specification takes only shaders "which do not exceed the
minimum functionality mandated in Sections 4 and 5 of Appendix A")."""

from __future__ import annotations

import pytest

from .test_basics import analyze_text

HEADER = "#version 100\nprecision mediump float;\n"


def warnings(body: str, globals_: str = "", stage: str = "fragment", header: str = HEADER) -> list[str]:
    output = "gl_Position = vec4(0.0);" if stage == "vertex" else "gl_FragColor = vec4(0.0);"
    text = f"{header}{globals_}\nvoid main() {{ {body} {output} }}\n"
    analysis = analyze_text(text, stage)
    errors = [f"{d.code} {d.message}" for d in analysis.diagnostics if d.is_error]
    assert not errors, errors
    return [d.code for d in analysis.diagnostics]


# -- §4 Control Flow ------------------------------------------------------------------

def test_while_and_do_while_loops_are_not_mandated():
    # "Support for while and do-while loops is not mandated."
    assert warnings("float x = 1.0; while (x > 0.1) x *= 0.5;") == ["E436"]
    assert warnings("float x = 1.0; do { x *= 0.5; } while (x > 0.1);") == ["E436"]


@pytest.mark.parametrize("loop", [
    "for (int i = 0; i < 4; i++) s += 1.0;",
    "for (int i = 3; i >= 0; i--) s += 1.0;",
    "for (int i = 0; i != 8; i += 2) s += 1.0;",
    "for (float f = 0.0; f < 1.0; f += 0.25) s += f;",
    "for (int i = N - 1; i > 0; i -= N / 2) s += 1.0;",
    "for (int i = 0; i <= N; ++i) s += 1.0;",
    "for (int i = 0; i < 4; i++) for (int j = 0; j < 4; j++) s += 1.0;",
])
def test_loops_of_the_appendix_form_are_fine(loop):
    # "for_init_statement has the form: type_specifier identifier = constant_expression";
    # "condition has the form loop_index relational_operator constant_expression";
    # "expression has the form loop_index++, loop_index--, loop_index += constant_expression,
    # loop_index -= constant_expression" (++i as glslang and ANGLE take it).
    assert warnings("float s = 0.0; " + loop, "const int N = 4;") == []


@pytest.mark.parametrize("loop, part", [
    ("for (int i = 0; i < n; i++) s += 1.0;", "condition"),
    ("for (int i = 0; 4 > i; i++) s += 1.0;", "condition"),
    ("for (int i = 0; i < 4 && s < 2.0; i++) s += 1.0;", "condition"),
    ("for (int i = 0; ; i++) { s += 1.0; if (s > 2.0) break; }", "condition"),
    ("for (int i = 0; i < 4; i += n) s += 1.0;", "step"),
    ("for (int i = 0; i < 4; i = i + 1) s += 1.0;", "step"),
    ("for (int i = 0; i < 4; i *= 2) s += 1.0;", "step"),
    ("int k; for (k = 0; k < 4; k++) s += 1.0;", "initialiser"),
    ("for (int a = 0, b = 1; a < 4; a++) s += 1.0;", "initialiser"),
    ("for (int i = n; i < 4; i++) s += 1.0;", "start"),
    ("for (int i = 0; i < 4; i++) for (int j = i; j < 4; j++) s += 1.0;", "start"),
    ("for (bool b = true; b == true; ) s += 1.0;", "not an int"),
])
def test_loops_outside_the_appendix_form_are_e437(loop, part):
    # "There is one loop index." "The loop index has type int or float."
    text = f"{HEADER}uniform int n;\nvoid main() {{ float s = 0.0; {loop} gl_FragColor = vec4(s); }}\n"
    found = [d for d in analyze_text(text).diagnostics if d.code == "E437"]
    assert len(found) == 1 and part in found[0].message, [d.message for d in analyze_text(text).diagnostics]
    assert found[0].severity.name == "WARNING"


@pytest.mark.parametrize("body", [
    "for (int i = 0; i < 4; i++) { i = 3; }",
    "for (int i = 0; i < 4; i++) { i += 1; }",
    "for (int i = 0; i < 4; i++) { i++; }",
    "for (int i = 0; i < 4; i++) { bump(i); }",
    "for (int i = 0; i < 4; i++) { int j = 0; for (int k = 0; k < 2; k++) { set(j, i); set(i, k); } }",
])
def test_writing_the_loop_index_in_the_body_is_e438(body):
    # "Within the body of the loop, the loop index is not statically assigned to nor is it
    # used as the argument to a function out or inout parameter."
    helpers = "void bump(inout int k) { k++; }\nvoid set(out int k, int v) { k = v; }"
    assert warnings(body, helpers) == ["E438"]


def test_reading_the_loop_index_and_passing_it_to_an_in_parameter_is_fine():
    assert warnings("float s = 0.0; for (int i = 0; i < 4; i++) { s += f(i); int j = i; j++; }",
                    "float f(int k) { return float(k); }") == []


# -- §5 Indexing of Arrays, Vectors and Matrices ------------------------------------------

def test_fragment_uniforms_take_only_constant_index_expressions():
    # "Uniforms (excluding samplers): ... In the fragment shader, support for indexing is only
    # mandated for constant-index-expressions."
    assert warnings("vec4 c = colors[pick];", "uniform vec4 colors[4];\nuniform int pick;") == ["E439"]


def test_loop_indices_and_constants_are_constant_index_expressions():
    # "Constant-index-expressions can include loop indices as defined in Appendix A section 4";
    # "Expressions composed of both of the above".
    globals_ = "uniform vec4 colors[4];\nconst int N = 4;"
    assert warnings("vec4 c = colors[N - 1]; for (int i = 0; i < N; i++) c += colors[N - 1 - i] + colors[i / 2];",
                    globals_) == []
    assert warnings("float a[4]; for (int i = 0; i < 4; i++) a[i] = 1.0; vec4 c = vec4(a[int(abs(-2.0))]);") == []


def test_vertex_uniforms_take_any_index_but_samplers_do_not():
    # "In the vertex shader, support for all forms of array indexing is mandated" (uniforms
    # excluding samplers); "Samplers: ... support for indexing with a constant-index-expression
    # is mandated".
    globals_ = "attribute float which;\nuniform mat4 bones[8];\nuniform sampler2D maps[2];"
    assert warnings("mat4 m = bones[int(which)];", globals_, stage="vertex") == []
    assert warnings("vec4 t = texture2DLod(maps[int(which)], vec2(0.5), 0.0);", globals_,
                    stage="vertex").count("E439") == 1


def test_sampler_arrays_take_loop_indices():
    # In ES 1.00 a loop index is allowed (E116 is the desktop rule, E439 the ES one).
    globals_ = "uniform sampler2D maps[2];"
    assert warnings("vec4 c = vec4(0.0); for (int i = 0; i < 2; i++) c += texture2D(maps[i], vec2(0.5));",
                    globals_) == []
    assert warnings("int k = 1; vec4 c = texture2D(maps[k], vec2(0.5));", globals_) == ["E439"]


@pytest.mark.parametrize("expression, globals_", [
    ("a[k]", ""),
    ("v[k]", ""),
    ("m[k][0]", ""),
    ("var[k]", "varying vec4 var;"),
    ("a[f(0)]", "int f(int x) { return x; }"),
])
def test_variables_and_varyings_take_only_constant_index_expressions(expression, globals_):
    # "Varyings: Support for indexing with a constant-index-expression is mandated."
    # "Variables: Support for indexing with a constant-index-expression is mandated."
    body = f"float a[4]; a[0] = 0.0; vec4 v = vec4(1.0); mat2 m = mat2(1.0); int k = 1; float x = {expression};"
    assert warnings(body, globals_) == ["E439"]


def test_desktop_glsl_has_no_appendix_a():
    header = "#version 120\n"
    body = "float s = 0.0; for (int i = 0; i < n; i++) s += 1.0; while (s > 1.0) s *= 0.5; float a[2]; a[0] = 1.0; s += a[n];"
    assert warnings(body, "uniform int n;", header=header) == []
