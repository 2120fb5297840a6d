"""GLSL 1.20 features, written from the GLSL 1.20.8 specification."""

from __future__ import annotations

import pytest

from glslx.semantic import analyze
from glslx.types import FLOAT, MAT3, VEC2, VEC3, ArrayType, matrix_of

from .test_basics import analyze_text, assert_clean, assert_error, parse_only


def v120(body: str, globals_: str = "") -> str:
    return f"#version 120\n{globals_}\nvoid main() {{ {body} }}\n"


def v110(body: str, globals_: str = "") -> str:
    return f"#version 110\n{globals_}\nvoid main() {{ {body} }}\n"


# -- §4.1.6 non-square matrices ----------------------------------------------

def test_non_square_matrix_types_exist_in_120():
    assert_clean(v120("mat2x3 a = mat2x3(1.0); mat4x2 b = mat4x2(0.0); mat3x3 c = mat3(1.0); mat3 d = c;"))


def test_non_square_matrix_types_do_not_exist_in_110():
    # mat2x3 is not a keyword before 1.20: the parser or the checker rejects it.
    front = parse_only(v110("mat2x3 a;"), stage="fragment")
    analysis = analyze(front.unit, "fragment", front.version, front.source)
    assert front.has_errors or analysis.has_errors


def test_non_square_matrix_products_follow_linear_algebra():
    # §5.10: "the number of columns of the left operand [equals] the number of rows of the right"
    analysis = analyze_text(v120("mat2x3 m; mat3x2 n; vec2 v; vec3 w;"
                                 " vec3 a = m * v; vec2 b = w * m; mat3 c = m * n; mat2 d = n * m;"))
    assert not analysis.has_errors
    types = set(analysis.types.values())
    assert {VEC3, VEC2, MAT3, matrix_of(2, 2)} <= types


def test_non_square_matrix_product_with_wrong_shape_is_an_error():
    assert_error(v120("mat2x3 m; vec3 v; vec3 a = m * v;"), "E101")
    assert_error(v120("mat2x3 m; mat2x3 n; mat2x3 a = m * n;"), "E101")


def test_non_square_component_wise_operators_need_the_same_shape():
    assert_clean(v120("mat2x3 m; mat2x3 n; mat2x3 a = m + n; a = m / 2.0;"))
    assert_error(v120("mat2x3 m; mat3x2 n; mat2x3 a = m + n;"), "E101")


def test_non_square_matrix_columns_and_constructors():
    assert_clean(v120("mat2x3 m = mat2x3(vec3(1.0), vec3(2.0)); vec3 c = m[1]; float f = m[1][2];"))
    assert_error(v120("mat2x3 m; vec3 c = m[2];"), "E112")
    assert_error(v120("mat2x3 m = mat2x3(1.0, 2.0, 3.0, 4.0, 5.0);"), "E073")


def test_matrix_can_be_constructed_from_matrix_in_120():
    # §5.4.2: "a matrix can be constructed from a matrix"
    assert_clean(v120("mat4 a = mat4(1.0); mat3 b = mat3(a); mat2x3 c = mat2x3(a); mat4 d = mat4(c);"))


def test_matrix_argument_must_be_alone_in_a_matrix_constructor():
    assert_error(v120("mat2 a; mat3 b = mat3(a, 1.0);"), "E073")


def test_transpose_and_outer_product():
    assert_clean(v120("mat2x3 m; mat3x2 t = transpose(m); mat2x3 o = outerProduct(vec3(1.0), vec2(1.0));"))


# -- §4.1.9 / §5.4.4 arrays ---------------------------------------------------

def test_array_constructor_and_length_in_120():
    analysis = analyze_text(v120("float a[3] = float[3](1.0, 2.0, 3.0); int n = a.length();"
                                 " const int k = a.length(); float b[k];"))
    assert not analysis.has_errors
    assert ArrayType(FLOAT, 3) in analysis.types.values()


def test_unsized_array_constructor_takes_its_size_from_the_arguments():
    analysis = analyze_text(v120("float a[] = float[](1.0, 2.0); float b = a[1]; int n = a.length();"))
    assert not analysis.has_errors
    assert ArrayType(FLOAT, 2) in analysis.types.values()


def test_array_constructor_argument_count_must_match_size():
    assert_error(v120("float a[3] = float[3](1.0, 2.0);"), "E073")


def test_array_constructor_element_types_must_match():
    assert_error(v120("float a[2] = float[2](1.0, vec2(2.0));"), "E074")


def test_array_constructors_do_not_exist_in_110():
    assert_error(v110("float x = float[2](1.0, 2.0)[0];"), "E032")


def test_length_method_does_not_exist_in_110():
    assert_error(v110("float a[2]; int n = a.length();"), "E077")


def test_length_needs_an_array():
    assert_error(v120("vec4 v; int n = v.length();"), "E077")


def test_array_assignment_and_equality_in_120():
    assert_clean(v120("float a[2]; float b[2]; a = b; bool e = a == b;"))
    assert_error(v110("float a[2]; float b[2]; a = b;"), "E113")


def test_array_size_mismatch_in_assignment():
    assert_error(v120("float a[2]; float b[3]; a = b;"), "E106")


def test_array_type_syntax_and_array_returns_in_120():
    assert_clean("#version 120\nfloat[2] f() { return float[2](1.0, 2.0); }\n"
                 "void main() { float[2] x = f(); gl_FragColor = vec4(x[1]); }")


def test_unsized_array_return_type_is_an_error():
    assert_error("#version 120\nvec4[] f();\nvoid main() {}", "E031")


# -- §4.1.10 implicit conversions ---------------------------------------------

def test_int_converts_to_float_in_120():
    assert_clean(v120("float f = 1; vec3 v = ivec3(1); float g = 1.0 + 2; vec2 w = vec2(1.0) * 2;"
                      " f += 1; bool b = 1 < 2.0; float h = true ? 1 : 2.0;"))


def test_float_does_not_convert_to_int_in_120():
    assert_error(v120("int i = 1.0;"), "E028")
    assert_error(v120("ivec2 v = vec2(1.0);"), "E028")
    assert_error(v120("int i; i += 1.0;"), "E106")


def test_int_converts_to_float_in_function_calls_in_120():
    assert_clean("#version 120\nfloat f(float x) { return x; }\nvoid main() { float a = f(1) + sin(2); }")


def test_exact_match_wins_over_conversion():
    assert_clean("#version 120\nfloat f(float x) { return x; } float f(int x) { return 1.0; }\n"
                 "void main() { float a = f(1); }")


def test_ambiguous_call_after_conversions_is_an_error():
    assert_error("#version 120\nvoid f(float a, int b) {} void f(int a, float b) {}\n"
                 "void main() { f(1, 1); }", "E071")


def test_return_value_does_not_convert_in_120():
    # §6.1: "the expression's type must match the return type"; returns
    # convert only from 4.20 (ARB_shading_language_420pack).
    assert_error("#version 120\nfloat f() { return 1; }\nvoid main() {}", "E057")
    assert_error("#version 120\nvec2 f() { return ivec2(1); }\nvoid main() {}", "E057")


def test_struct_constructor_arguments_convert_in_120():
    assert_clean("#version 120\nstruct S { float a; };\nvoid main() { S s = S(1); }")


# -- §4.3 qualifiers ------------------------------------------------------------

def test_uniform_initializer_allowed_in_120():
    assert_clean("#version 120\nuniform float u = 1.0;\nuniform vec2 v = vec2(1.0, 2.0);\nvoid main() {}")


def test_uniform_initializer_must_be_constant():
    assert_error("#version 120\nuniform float a; uniform float u = a;\nvoid main() {}", "E026")


def test_invariant_on_varyings_and_builtin_outputs():
    # §4.6.1: "invariant gl_Position;" and "invariant varying vec3 Color;"
    assert_clean("#version 120\ninvariant varying vec3 color; invariant gl_Position;\n"
                 "varying vec2 uv; invariant uv;\nvoid main() { gl_Position = vec4(0.0); color = vec3(1.0); uv = vec2(0.0); }",
                 "vertex")


def test_invariant_on_a_uniform_is_an_error():
    assert_error("#version 120\ninvariant uniform vec4 u;\nvoid main() {}", "E038")


def test_invariant_after_use_is_an_error():
    assert_error("#version 120\nvarying vec2 uv;\nvoid f() { uv = vec2(0.0); }\ninvariant uv;\nvoid main() {}",
                 "E038", "vertex")


def test_centroid_only_on_varyings():
    assert_clean("#version 120\ncentroid varying vec2 uv;\nvoid main() { gl_FragColor = vec4(uv, 0.0, 1.0); }")
    assert_error("#version 120\ncentroid uniform vec2 uv;\nvoid main() {}", "E039")


def test_gl_pointcoord_exists_in_120_fragment_shaders():
    assert_clean(v120("gl_FragColor = vec4(gl_PointCoord, 0.0, 1.0);"))


def test_constant_builtin_calls_are_constant_expressions_in_120():
    assert_clean(v120("const float s = sin(0.5); const vec2 m = max(vec2(1.0), 2.0); float a[int(abs(-3.0))];"))


def test_builtin_calls_are_not_constant_expressions_in_110():
    assert_error(v110("const float s = sin(0.5);"), "E026")


def test_variable_hides_function_in_120():
    # §4.2.6: one namespace, so a local variable hides the function.
    assert_error("#version 120\nfloat f(float x) { return x; }\nvoid main() { float f = 1.0; float y = f(2.0); }",
                 "E006")
    assert_error("#version 120\nfloat f;\nfloat f(float x) { return x; }\nvoid main() {}", "E002")


@pytest.mark.parametrize("body", ["float x = 1.0; x.x = 2.0;", "int i = 1; float f = i.x;"])
def test_scalar_swizzle_is_still_an_error_in_120(body):
    assert_error(v120(body), "E109")
