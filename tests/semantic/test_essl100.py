"""GLSL ES 1.00 rules, written from the GLSL ES 1.00.17 specification."""

from __future__ import annotations

from .test_basics import analyze_text, assert_clean, assert_error, error_codes

PRECISION = "precision mediump float;\n"


def es(body: str, globals_: str = "", precision: str = PRECISION) -> str:
    return f"#version 100\n{precision}{globals_}\nvoid main() {{ {body} }}\n"


# -- §4.5.3 default precision -------------------------------------------------

def test_fragment_float_without_precision_is_an_error():
    # "The fragment language has no default precision qualifier for floating point types."
    assert_error(es("float x = 1.0;", precision=""), "E037")
    assert_error(es("vec2 v;", precision=""), "E037")
    assert_error("#version 100\nuniform mat3 m;\nvoid main() {}", "E037")


def test_fragment_float_with_default_precision_is_fine():
    assert_clean(es("float x = 1.0; vec4 v = vec4(x); gl_FragColor = v;"))


def test_fragment_float_with_precision_qualifier_is_fine():
    assert_clean(es("mediump float x = 1.0; highp vec2 v = vec2(x); gl_FragColor = vec4(v, 0.0, 1.0);",
                    "uniform lowp vec4 tint;", precision=""))


def test_fragment_int_has_a_default_precision():
    assert_clean(es("int i = 1; bool b = i > 0;", precision=""))


def test_vertex_float_has_a_default_precision():
    assert_clean("#version 100\nattribute vec4 p;\nvoid main() { float x = 1.0; gl_Position = p * x; }", "vertex")


def test_precision_statement_is_scoped():
    assert_error("#version 100\nvoid f() { precision mediump float; float a; }\nvoid main() { float b; }",
                 "E037")


def test_function_parameter_and_return_need_precision_in_fragment_shaders():
    assert_error("#version 100\nvoid f(float x) {}\nvoid main() {}", "E037")
    assert_error("#version 100\nfloat f() { return 1.0; }\nvoid main() {}", "E037")


def test_precision_qualifier_on_bool_is_an_error():
    assert_error(es("lowp bool b = true;"), "E036")


def test_precision_statement_for_bool_is_an_error():
    assert_error("#version 100\nprecision lowp bool;\nvoid main() {}", "E036")


def test_sampler_precision_statement_is_allowed():
    assert_clean("#version 100\nprecision mediump float;\nprecision highp sampler2D;\nuniform sampler2D s;\n"
                 "void main() { gl_FragColor = texture2D(s, vec2(0.0)); }")


def test_mismatched_return_precision_between_prototype_and_definition():
    assert_error(es("", "float f();\nhighp float f() { return 1.0; }"), "E051")


# -- §4.1.10 no implicit conversions ------------------------------------------

def test_int_does_not_convert_to_float_in_es():
    assert_error(es("float f = 1;"), "E028")
    assert_error(es("vec2 v = vec2(1.0) * 2;"), "E101")
    assert_error("#version 100\nprecision mediump float;\nvoid f(float x) {}\nvoid main() { f(1); }", "E070")


# -- §4.3 global initializers ------------------------------------------------

def test_global_initializers_must_be_constant_in_es():
    # "Initializers for global variables must be constant expressions."
    assert_error(es("", "uniform float u;\nfloat g = u;"), "E026")
    assert_clean(es("gl_FragColor = vec4(g);", "const float k = 2.0;\nfloat g = k * 2.0;"))


def test_uniform_initializer_is_an_error_in_es():
    assert_error(es("", "uniform float u = 1.0;"), "E027")


def test_builtin_calls_with_constant_arguments_are_constant_in_es():
    assert_clean(es("const float s = sin(0.0);"))


# -- restrictions --------------------------------------------------------------

def test_array_constructors_and_length_are_not_in_es_100():
    assert_error(es("float x = float[2](1.0, 2.0)[0];"), "E032")
    assert_error(es("float a[2]; int n = a.length();"), "E077")


def test_arrays_cannot_be_assigned_or_compared_in_es_100():
    assert_error(es("float a[2]; float b[2]; a = b;"), "E113")
    assert_error(es("float a[2]; float b[2]; bool e = a == b;"), "E113")


def test_sized_array_type_syntax_is_allowed():
    # ES 1.00 grammar: type_specifier_nonarray [ constant_expression ]
    assert_clean(es("float[2] x; x[0] = 1.0;"))


def test_array_inout_parameters_are_allowed():
    assert_clean(es("float x[2]; f(x);", "void f(inout float x[2]) {}"))


def test_modulus_is_reserved():
    assert_error(es("int a = 5 % 2;"), "E100")


def test_redefining_a_builtin_function_is_an_error():
    assert_error(es("", "float sin(float x) { return x; }"), "E060")


def test_overloading_a_builtin_function_is_allowed():
    assert_clean(es("float s = sin(vec2(1.0), 2.0) + sin(1.0);",
                    "float sin(vec2 v, float k) { return v.x * k; }"))


def test_repeated_prototype_is_an_error():
    assert_error(es("", "int f(int a);\nint f(int a);"), "E062")


def test_embedded_struct_definition_is_an_error():
    assert_error(es("", "struct T { struct U { float f; } u; };"), "E035")


def test_matrix_from_matrix_constructor_is_allowed_in_es():
    assert_clean(es("mat3 m = mat3(mat4(1.0));"))


def test_invariant_builtin_outputs():
    assert_clean("#version 100\ninvariant gl_Position;\ninvariant varying vec2 uv;\n"
                 "void main() { gl_Position = vec4(0.0); uv = vec2(0.0); }", "vertex")


def test_es_fragment_builtins():
    assert_clean(es("gl_FragColor = vec4(gl_PointCoord, gl_FragCoord.x, gl_FrontFacing ? 1.0 : 0.0);"))
    assert "E009" in error_codes(es("gl_FragColor = gl_Color;"))


def test_only_es_texture_functions_exist():
    assert_clean(es("gl_FragColor = texture2D(s, vec2(0.0)) + textureCube(c, vec3(0.0));",
                    "uniform sampler2D s; uniform samplerCube c;"))
    assert_error(es("gl_FragColor = texture2DLod(s, vec2(0.0), 0.0);", "uniform sampler2D s;"), "E075")


def test_derivatives_need_the_standard_derivatives_extension():
    assert_error(es("float d = dFdx(1.0);"), "E076")
    text = "#version 100\n#extension GL_OES_standard_derivatives : enable\n" + es("float d = dFdx(1.0);")[13:]
    assert_clean(text)


def test_es_attribute_is_vertex_only():
    assert_error(es("", "attribute vec4 a;"), "E021")


def test_global_sampler_must_be_uniform():
    assert analyze_text(es("", "sampler2D s;")).has_errors
