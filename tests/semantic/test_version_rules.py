"""Compile-time rules that piglit's 1.10 suite does not reach, per version.

Each case is written from the GLSL 1.10 / 1.20 / ES 1.00 specifications and
checked against Mesa and glslangValidator; where the spec is silent and the
oracles differ, the docstring says which one glslx follows and why.
"""

from __future__ import annotations

import pytest

from .test_basics import analyze_text, assert_clean, assert_error

HEADERS = {
    "110": "#version 110\n",
    "120": "#version 120\n",
    "100": "#version 100\nprecision mediump float;\n",
}
ALL = sorted(HEADERS)


def shader(version: str, text: str) -> str:
    return HEADERS[version] + text


def codes(text: str, stage: str = "fragment") -> list[tuple[str, str]]:
    return [(d.code, d.severity.name.lower()) for d in analyze_text(text, stage).diagnostics]


# -- a struct and a function with the same name ---------------------------------

@pytest.mark.parametrize("version", ALL)
def test_function_named_like_an_earlier_struct_is_an_error(version):
    # 1.10 §5.4.3: "Once a structure is defined, and its type is given a name,
    # a constructor is available with the same name" (Mesa rejects both orders).
    assert_error(shader(version, "struct S { float x; };\nfloat S(float a) { return a; }\nvoid main() {}"), "E002")


@pytest.mark.parametrize("version", ALL)
def test_struct_named_like_an_earlier_function_is_an_error(version):
    assert_error(shader(version, "float S(float a) { return a; }\nstruct S { float x; };\nvoid main() {}"), "E002")


def test_variable_and_function_may_share_a_name_in_110_only():
    # 1.10 keeps variables and functions apart; 1.20 §4.2.6 does not.
    assert_clean(shader("110", "float f;\nfloat f(float a) { return a; }\nvoid main() {}"))
    assert_error(shader("120", "float f;\nfloat f(float a) { return a; }\nvoid main() {}"), "E002")


def test_local_struct_may_hide_a_global_function():
    assert_clean(shader("110", "float S(float a) { return a; }\nvoid main() { struct S { float x; }; S s; }"))


# -- a nameless parameter in a definition --------------------------------------

@pytest.mark.parametrize("version", ALL)
def test_unnamed_parameter_in_a_definition_is_a_warning(version):
    # The grammar allows it (a definition's prototype takes bare parameter
    # types) and glslang accepts it; Mesa rejects it, so only a warning.
    text = shader(version, "float f(float) { return 1.0; }\nvoid main() { gl_FragColor = vec4(f(1.0)); }")
    assert codes(text) == [("E063", "warning")]


def test_unnamed_parameter_in_a_prototype_and_void_list_are_clean():
    assert_clean(shader("120", "float f(float);\nfloat g(void) { return 1.0; }\n"
                        "float f(float x) { return x; }\nvoid main() { gl_FragColor = vec4(f(g())); }"))


# -- implicit conversion of a return value ---------------------------------------

@pytest.mark.parametrize("version", ALL)
def test_return_value_must_have_the_return_type(version):
    # §6.1: "the expression's type must match the return type"; 1.20's
    # implicit conversions (§4.1.10) do not apply to returns before 4.20.
    assert_error(shader(version, "float f() { return 1; }\nvoid main() {}"), "E057")


def test_return_value_converts_with_420pack():
    assert_clean("#version 120\n#extension GL_ARB_shading_language_420pack : enable\n"
                 "float f() { return 1; }\nvoid main() {}")


def test_argument_and_assignment_still_convert_in_120():
    # §4.1.10 conversions still apply where 1.20 allows them.
    assert_clean(shader("120", "float f(float x) { return x; }\nvoid main() { float a = 1; a = f(2); }"))


# -- invariant redeclaration ---------------------------------------------------------

@pytest.mark.parametrize("version", ["120", "100"])
def test_builtin_output_made_invariant_after_use_is_an_error(version):
    # 1.20 §4.6.1 / ES 1.00 §4.6.1: the invariant redeclaration must come
    # before any use of the variable.
    text = shader(version, "void main() { gl_Position = vec4(1.0); }\ninvariant gl_Position;")
    assert_error(text, "E038", stage="vertex")


@pytest.mark.parametrize("version", ["120", "100"])
def test_varying_made_invariant_after_use_is_an_error(version):
    text = shader(version, "varying vec4 v;\nvoid main() { v = vec4(1.0); gl_Position = v; }\ninvariant v;")
    assert_error(text, "E038", stage="vertex")


@pytest.mark.parametrize("version", ["120", "100"])
def test_invariant_before_use_at_global_scope_is_clean(version):
    text = shader(version, "varying vec4 v;\ninvariant v;\ninvariant gl_Position;\n"
                  "void main() { v = vec4(1.0); gl_Position = v; }")
    assert_clean(text, stage="vertex")


@pytest.mark.parametrize("version", ["120", "100"])
def test_invariant_inside_a_function_is_an_error(version):
    # 1.20 §4.6.1: "invariant ... only at global scope" (Mesa: "all uses of
    # `invariant' keyword must be at global scope").
    text = shader(version, "varying vec4 v;\nvoid main() { invariant v; v = vec4(1.0); gl_Position = v; }")
    assert_error(text, "E038", stage="vertex")


# -- local function prototypes -----------------------------------------------------

def test_local_prototype_is_allowed_in_110():
    # The 1.10 grammar takes a function prototype as a declaration statement;
    # only 1.20 §6.1 adds "Function declarations (prototypes) cannot occur
    # inside of functions" (glslang: 110scope.vert "int g(); // okay").
    assert_clean(shader("110", "void main() { float f(float); gl_FragColor = vec4(f(1.0)); }\n"
                        "float f(float x) { return x; }"))


@pytest.mark.parametrize("version", ["120", "100"])
def test_local_prototype_is_an_error_from_120_and_in_es(version):
    text = shader(version, "void main() { float f(float); gl_FragColor = vec4(f(1.0)); }\n"
                  "float f(float x) { return x; }")
    assert_error(text, "E058")  # one diagnostic: the call still resolves


@pytest.mark.parametrize("version", ALL)
def test_local_function_definition_is_a_syntax_or_scope_error(version):
    from glslx.semantic import analyze

    from .test_basics import parse_only
    front = parse_only(shader(version, "void main() { float f(float x) { return x; } }"))
    errors = [d for d in front.diagnostics if d.is_error]
    if not errors:
        errors = [d for d in analyze(front.unit, "fragment", front.version, front.source).diagnostics if d.is_error]
    assert errors


# -- declarations in loop conditions and the scope of loop bodies -------------------

@pytest.mark.parametrize("version", ALL)
def test_condition_declarations_are_allowed(version):
    # §6.3: "condition: ... fully_specified_type IDENTIFIER = initializer".
    assert_clean(shader(version, "void main() { float a = 1.0; while (bool b = a < 2.0) { a += 1.0; }\n"
                        " for (int i = 0; bool c = i < 2; i++) { a += 1.0; } gl_FragColor = vec4(a); }"))


@pytest.mark.parametrize("version", ALL)
def test_for_body_redeclaring_the_loop_variable_is_an_error(version):
    # §6.3: the body is a statement-no-new-scope in the scope of the init
    # statement's names.
    assert_error(shader(version, "void main() { for (int i = 0; i < 2; i++) { int i = 3; } }"), "E002")


@pytest.mark.parametrize("version", ALL)
def test_while_body_redeclaring_the_condition_variable_is_an_error(version):
    assert_error(shader(version, "void main() { float a = 1.0;\n"
                        " while (bool b = a < 2.0) { bool b = true; a += 1.0; } }"), "E002")


@pytest.mark.parametrize("version", ALL)
def test_loop_variable_is_out_of_scope_after_the_loop(version):
    assert_error(shader(version, "void main() { float a = 0.0; for (int i = 0; i < 2; i++) { a += 1.0; }\n"
                        " gl_FragColor = vec4(a + float(i)); }"), "E001")


@pytest.mark.parametrize("version", ALL)
def test_nested_block_in_a_loop_body_may_shadow_the_loop_variable(version):
    assert_clean(shader(version, "void main() { for (int i = 0; i < 2; i++) { { int i = 3; } } }"))


def test_do_while_body_keeps_its_own_scope():
    assert_clean(shader("110", "void main() { int i = 0; do { int i = 1; } while (i > 0); }"))


# -- non-constant built-ins in constant expressions ----------------------------------

@pytest.mark.parametrize("version", ["110", "120"])
@pytest.mark.parametrize("call", ["noise1(1.0)", "noise2(vec2(1.0)).x", "noise3(vec3(0.5)).y", "noise4(vec4(0.5)).z"])
def test_noise_is_not_a_constant_expression(version, call):
    # 1.20 §4.3.3 allows built-in calls with constant arguments; the noise
    # functions have no constant value (Mesa and glslang reject them).
    assert_error(shader(version, f"void main() {{ const float n = {call}; gl_FragColor = vec4(n); }}"), "E026")


def test_noise_in_an_array_size_is_an_error():
    assert_error(shader("120", "void main() { float a[int(noise1(1.0)) + 2]; }"), "E029")


def test_ftransform_is_not_a_constant_expression():
    assert_error(shader("120", "void main() { const vec4 p = ftransform(); gl_Position = p; }"), "E026",
                 stage="vertex")


def test_pure_builtins_and_derivatives_of_constants_are_constant_in_120():
    # §4.3.3: "a built-in function call whose arguments are all constant
    # expressions, with the exception of the texture lookup functions".
    assert_clean(shader("120", "void main() { const float n = sin(1.0) + dot(vec2(1.0), vec2(2.0));\n"
                        " const float d = dFdx(1.0); float a[int(max(2.0, 1.0))]; gl_FragColor = vec4(n + d); }"))


def test_noise_in_a_plain_initializer_is_clean():
    assert_clean(shader("110", "void main() { float n = noise1(1.0); gl_FragColor = vec4(n); }"))


# -- a non-void function that can end without return --------------------------------

@pytest.mark.parametrize("version", ALL)
def test_function_without_any_return_is_an_error(version):
    # The specs leave the value undefined; Mesa and glslang reject a non-void
    # function with no return statement at all.
    assert codes(shader(version, "float f(float x) { x += 1.0; }\nvoid main() {}")) == [("E158", "error")]


@pytest.mark.parametrize("version", ALL)
def test_function_returning_on_some_paths_is_a_warning(version):
    # Both oracles accept it; the result on the other path is undefined.
    text = shader(version, "float f(float x) { if (x > 0.0) return 1.0; }\nvoid main() {}")
    assert codes(text) == [("E156", "warning")]


@pytest.mark.parametrize("body", [
    "if (x > 0.0) return 1.0; else return 2.0;",
    "if (x > 0.0) { return 1.0; } return 2.0;",
    "for (;;) { if (x > 0.0) return 1.0; x += 1.0; }",
    "while (true) { return x; }",
    "do { return x; } while (x > 0.0);",
    "{ { return x; } }",
])
def test_functions_that_always_return_are_clean(body):
    assert_clean(shader("110", f"float f(float x) {{ {body} }}\nvoid main() {{}}"))


def test_discard_ends_a_path_in_a_fragment_function():
    assert_clean(shader("110", "float f(float x) { if (x > 0.0) return 1.0; discard; }\nvoid main() {}"))


@pytest.mark.parametrize("body", [
    "for (;;) { if (x > 0.0) break; return x; }",
    "while (x < 1.0) { return x; }",
    "do { if (x > 0.0) continue; return x; } while (x > 0.0);",
])
def test_loops_that_can_be_left_reach_the_end(body):
    assert codes(shader("110", f"float f(float x) {{ {body} }}\nvoid main() {{}}")) == [("E156", "warning")]


def test_void_functions_and_main_need_no_return():
    assert_clean(shader("110", "void f(float x) { x += 1.0; }\nvoid main() { f(1.0); }"))
