"""Core checks of the semantic checker (GLSL 1.10), positive and negative."""

from __future__ import annotations

import re

import pytest

from glslx.frontend import run_front_end
from glslx.semantic import CODES, analyze
from glslx.source import SourceFile
from glslx.types import FLOAT, INT, VEC3, VEC4, ArrayType


def parse_only(text: str, path: str = "<test>", stage: str = "fragment"):
    """Preprocess and parse without the semantic pass (the tests run it themselves)."""
    return run_front_end(SourceFile(path, text), stage, semantic=False)


def analyze_text(text: str, stage: str = "fragment"):
    front = parse_only(text, stage=stage)
    syntax = [f"{d.code} {d.message}" for d in front.diagnostics if d.is_error]
    assert not syntax, f"syntax errors in a semantic test: {syntax}"
    return analyze(front.unit, stage, front.version, front.source, extensions=front.preprocessed.extensions)


def error_codes(text: str, stage: str = "fragment") -> list[str]:
    return [d.code for d in analyze_text(text, stage).diagnostics if d.is_error]


def assert_clean(text: str, stage: str = "fragment") -> None:
    analysis = analyze_text(text, stage)
    errors = [f"{d.code} {d.message}" for d in analysis.diagnostics if d.is_error]
    assert not errors, errors


def assert_error(text: str, code: str, stage: str = "fragment") -> None:
    codes = error_codes(text, stage)
    assert codes == [code], codes


def frag(body: str, globals_: str = "") -> str:
    return f"{globals_}\nvoid main() {{ {body} }}\n"


# -- the code table ---------------------------------------------------------

def test_codes_are_semantic_kebab_case_and_unique():
    names = [name for name, _ in CODES.values()]
    assert len(names) == len(set(names))
    for code, (name, summary) in CODES.items():
        assert re.fullmatch(r"E\d{3}", code) and code != "E000"  # ranges per phase: glslx/codes.py
        assert re.fullmatch(r"[a-z]+(-[a-z0-9]+)*", name)
        assert summary


def test_every_reported_code_is_registered():
    text = frag("float x = y; vec2 v = vec2(1.0).xyz; return 1;")
    for d in analyze_text(text).diagnostics:
        assert d.code in CODES and d.help


# -- valid code stays clean -------------------------------------------------

def test_typical_vertex_shader_is_clean():
    assert_clean("""
        attribute vec4 position; attribute vec3 normal;
        uniform mat4 mvp; uniform mat3 normal_matrix; uniform float scale[2];
        varying vec3 v_normal; varying vec2 v_uv[2];
        const int N = 2;
        float weight(float x) { return x * x; }
        vec3 shade(in vec3 n, out float w, inout int count) { w = weight(n.x); count++; return n.zyx; }
        void main() {
            float w; int count = 0;
            v_normal = shade(normal_matrix * normal, w, count);
            for (int i = 0; i < N; ++i) { v_uv[i] = position.xy * scale[i]; if (i > 5) break; else continue; }
            gl_Position = mvp * position * w + vec4(ftransform().xyz, 1.0);
            gl_TexCoord[1] = gl_MultiTexCoord0;
            gl_FrontColor.rgb = vec3(1.0, 0.0, 0.0);
        }""", "vertex")


def test_typical_fragment_shader_is_clean():
    assert_clean("""
        uniform sampler2D tex; uniform samplerCube env;
        varying vec2 uv;
        struct Light { vec3 dir; float power; };
        uniform Light lights[gl_MaxLights];
        void main() {
            vec4 c = texture2D(tex, uv) + textureCube(env, vec3(uv, 1.0), 0.5);
            Light l = Light(vec3(0.0), 1.0);
            float d = max(dot(l.dir, lights[0].dir), 0.0) * l.power;
            bvec2 b = lessThan(uv, vec2(0.5));
            if (any(b) && !(d > 1.0) ^^ true) discard;
            mat2 m = mat2(1.0, 2.0, 3.0, 4.0); vec2 r = m * uv; r = uv * m; m *= m;
            gl_FragColor = c * d + vec4(r, gl_FragCoord.z, gl_FrontFacing ? 1.0 : 0.0);
        }""")


def test_shadowing_in_inner_scope_is_allowed():
    assert_clean(frag("float x = 1.0; { int x = 2; x++; } gl_FragColor = vec4(x);", "float x;"))


def test_initializer_sees_the_outer_name():
    assert_clean(frag("{ float x = x + 1.0; gl_FragColor = vec4(x); }", "const float x = 1.0;"))


# -- names --------------------------------------------------------------

def test_undeclared_variable():
    assert_error(frag("gl_FragColor = vec4(y);"), "E001")


def test_errors_do_not_cascade():
    assert error_codes(frag("float x = y + 1.0; vec4 v = vec4(x) * y.x; gl_FragColor = v;")) == ["E001", "E001"]


def test_redeclaration_in_same_scope():
    assert_error(frag("float x; int x;"), "E002")


def test_gl_prefix_is_reserved():
    assert_error("struct gl_S { float f; }; void main() {}", "E003")


def test_double_underscore_is_only_a_warning():
    analysis = analyze_text(frag("float a__b = 1.0;"))
    assert [d.code for d in analysis.diagnostics] == ["E004"] and not analysis.has_errors


def test_function_and_variable_namespaces_are_separate_in_110():
    assert_clean("float f; float f(float x) { return x; } void main() { f = f(1.0); }")


# -- operators ----------------------------------------------------------

def test_modulus_is_reserved_in_110():
    assert_error(frag("int a = 5 % 2;"), "E100")


def test_int_literal_does_not_convert_to_float_in_110():
    assert_error(frag("float f = 1;"), "E028")
    assert_error(frag("float f = 1.0 + 1;"), "E101")


def test_logical_operators_take_scalar_bools():
    assert_error(frag("bool b = 1.0 && true;"), "E101")
    assert_error(frag("bvec2 b; bool c = !b;"), "E101")


def test_relational_operators_take_scalars():
    assert_error(frag("vec2 a; bool b = a < a;"), "E101")


def test_array_equality_is_not_allowed_in_110():
    assert_error(frag("float a[2]; float b[2]; bool e = a == b;"), "E113")


def test_vector_sizes_must_match():
    assert_error(frag("vec3 a = vec2(1.0) + vec3(1.0);"), "E101")


def test_matrix_vector_product_types():
    analysis = analyze_text(frag("mat3 m; vec3 v; vec3 a = m * v; vec3 b = v * m;"))
    assert not analysis.has_errors
    assert error_codes(frag("mat3 m; vec4 v = m * vec4(1.0);")) == ["E101"]


def test_ternary_condition_and_branches():
    assert_error(frag("float x = 1 ? 1.0 : 2.0;"), "E102")
    assert_error(frag("float x = true ? 1.0 : 2;"), "E103")


def test_void_value_in_expression():
    assert_error("void f() {} void main() { float x = 1.0 + f(); }", "E114")


# -- l-values -----------------------------------------------------------

@pytest.mark.parametrize("body, globals_", [
    ("c = vec4(1.0);", "uniform vec4 c;"),
    ("k = 2.0;", "const float k = 1.0;"),
    ("v = vec4(1.0);", "varying vec4 v;"),
    ("gl_FragCoord = vec4(1.0);", ""),
    ("gl_FrontFacing = true;", ""),
    ("gl_ModelViewMatrix[0] = vec4(1.0);", ""),
])
def test_read_only_values_cannot_be_written(body, globals_):
    assert_error(frag(body, globals_), "E105")


def test_attributes_cannot_be_written():
    assert_error("attribute vec4 a; void main() { a = vec4(1.0); gl_Position = a; }", "E105", "vertex")
    assert_error("void main() { gl_Vertex = vec4(1.0); gl_Position = gl_Vertex; }", "E105", "vertex")


@pytest.mark.parametrize("body", [
    "v.xx = vec2(1.0);", "(v + v) = v;", "vec4(1.0) = v;", "v++ = v;", "++(v.xx);",
])
def test_non_lvalues_cannot_be_written(body):
    assert_error(frag(body, "vec4 v;"), "E104")


def test_out_argument_must_be_lvalue():
    assert_error("void f(out float x) { x = 1.0; } void main() { f(1.0); }", "E072")
    assert_error("uniform float u; void f(inout float x) { } void main() { f(u); }", "E072")


def test_const_parameter_cannot_be_out():
    assert_error("void f(const out float x) { x = 1.0; } void main() {}", "E041")


# -- swizzles, fields, indexing -------------------------------------------

@pytest.mark.parametrize("expr", ["v.xyzwx", "v.xg", "vec2(1.0).z", "v.q1"])
def test_invalid_swizzles(expr):
    assert_error(frag(f"vec4 r = vec4({expr});", "vec4 v;"), "E107")


def test_swizzle_on_scalar_is_not_allowed_in_110():
    assert_error(frag("float f; vec2 v = f.xx;"), "E109")


def test_swizzle_result_types():
    analysis = analyze_text(frag("vec4 v; vec3 a = v.zyx; float b = v.a; vec2 c = v.st;"))
    assert not analysis.has_errors


def test_struct_field_selection():
    assert_error("struct S { float a; }; void main() { S s; float b = s.b; }", "E108")


def test_constant_index_out_of_range():
    assert_error(frag("float a[3]; float x = a[3];"), "E112")
    assert_error(frag("vec3 v; float x = v[-1];"), "E112")
    assert_error(frag("mat2 m; vec2 c = m[2];"), "E112")


def test_index_must_be_int():
    assert_error(frag("float a[3]; float x = a[1.0];"), "E111")


def test_texcoord_index_beyond_max_texture_coords():
    assert_error("void main() { gl_TexCoord[gl_MaxTextureCoords] = vec4(1.0); gl_Position = vec4(0.0); }",
                 "E112", "vertex")


def test_texcoord_can_be_redeclared_with_a_size():
    assert_clean("varying vec4 gl_TexCoord[4]; void main() { gl_FragColor = gl_TexCoord[3]; }")
    assert_error("varying vec3 gl_TexCoord[4]; void main() { }", "E010")
    assert_error("uniform vec4 gl_TexCoord[4]; void main() { }", "E010")


# -- calls and constructors --------------------------------------------------

def test_calls_need_exact_match_in_110():
    assert_error("void f(float x) {} void main() { f(1); }", "E070")


def test_undeclared_function():
    assert_error(frag("float x = g(1.0);"), "E001")


def test_builtin_lod_lookup_is_vertex_only_in_110():
    assert_error("uniform sampler2D s; void main() { gl_FragColor = texture2DLod(s, vec2(0.0), 0.0); }", "E075")
    assert_clean("uniform sampler2D s; void main() { gl_Position = texture2DLod(s, vec2(0.0), 0.0); }", "vertex")


@pytest.mark.parametrize("expr, code", [
    ("vec4(1.0, 2.0, 3.0, 4.0, 5.0)", "E073"),
    ("vec4(vec3(1.0), vec2(1.0))", None),
    ("vec4(vec4(1.0), 1.0)", "E073"),
    ("vec4(1.0, 2.0)", "E073"),
    ("vec4(mat2(1.0))", None),
    ("vec4(vec3(1.0), 1.0)", None),
    ("vec4(1)", None),
    ("vec4(bvec4(true))", None),
])
def test_vector_constructor_component_counts(expr, code):
    text = frag(f"vec4 v = {expr};")
    if code is None:
        assert_clean(text)
    else:
        assert_error(text, code)


def test_matrix_from_matrix_is_an_error_in_110():
    assert_error(frag("mat3 m = mat3(mat4(1.0));"), "E074")


def test_struct_constructor_takes_exact_field_types():
    assert_clean("struct S { float a; vec2 b; }; void main() { S s = S(1.0, vec2(0.0)); }")
    assert_error("struct S { float a; vec2 b; }; void main() { S s = S(1, vec2(0.0)); }", "E074")
    assert_error("struct S { float a; }; void main() { S s = S(1.0, 2.0); }", "E073")


def test_scalar_constructor_takes_one_argument():
    assert_error(frag("float f = float(1.0, 2.0);"), "E073")


# -- declarations ---------------------------------------------------------

def test_attribute_rules():
    assert_error("attribute vec4 a; void main() {}", "E021", "fragment")
    assert_error("attribute int a; void main() { gl_Position = vec4(0.0); }", "E023", "vertex")
    assert_error("void main() { attribute vec4 a; }", "E022", "vertex")


def test_varying_rules():
    assert_error("varying bool b; void main() {}", "E024")
    assert_error("struct S { float f; }; varying S s; void main() {}", "E024")
    assert_clean("varying mat3 m; varying float f[3]; void main() { gl_FragColor = vec4(m[0], f[2]); }")


def test_in_is_a_parameter_qualifier_only_in_110():
    assert_error("in vec4 v; void main() {}", "E020")


def test_uniform_initializer_is_an_error_in_110():
    assert_error("uniform float u = 1.0; void main() {}", "E027")


def test_const_needs_a_constant_initializer():
    assert_error(frag("const float k;"), "E025")
    assert_error("uniform float u; void main() { const float k = u; }", "E026")


def test_non_const_globals_may_have_non_constant_initializers_on_desktop():
    assert_clean("uniform float u; float g = u * 2.0; void main() { gl_FragColor = vec4(g); }")


def test_array_sizes_are_positive_integral_constants():
    assert_error("uniform int n; void main() { float a[n]; }", "E029")
    assert_error(frag("float a[0];"), "E030")
    assert_error(frag("float a[2.0];"), "E029")
    assert_clean(frag("const int n = 2 * 3 - 1; float a[n]; float b[gl_MaxLights]; a[4] = b[7];"))


def test_unsized_array_can_be_sized_by_redeclaration():
    assert_clean("float a[]; float a[3]; void main() { a[2] = 1.0; }")


def test_samplers_must_be_uniforms_or_parameters():
    assert_error("sampler2D s; void main() {}", "E033")
    assert_error("struct S { sampler2D t; }; S g; void main() {}", "E033")
    assert_error("void f(out sampler2D s) {} void main() {}", "E041")
    assert_error("uniform sampler2D t; sampler2D f() { return t; } void main() {}", "E061")


def test_void_variable():
    assert_error(frag("void v;"), "E034")


def test_undeclared_type():
    assert_error("B x[1]; void main() {}", "E007")


def test_sampler2drect_works_with_its_extension():
    assert_clean("#extension GL_ARB_texture_rectangle : enable\nuniform sampler2DRect s;\n"
                 "void main() { gl_FragColor = texture2DRect(s, vec2(0.0)); }")


# -- functions and statements ---------------------------------------------

def test_function_redefinition():
    assert_error("void f() {} void f() {} void main() {}", "E050")


def test_overload_by_return_type_only():
    assert_error("float f(float x); int f(float x); void main() {}", "E052")


def test_prototype_then_definition_is_fine():
    assert_clean("float f(float x); void main() { gl_FragColor = vec4(f(1.0)); } float f(float x) { return x; }")


def test_static_recursion_is_an_error():
    assert_error("float f(float x) { return f(x); } void main() {}", "E053")
    assert_error("float g(float x); float f(float x) { return g(x); } float g(float x) { return f(x); }"
                 " void main() {}", "E053")


def test_main_must_be_void_without_parameters():
    assert_error("void main(float x) {}", "E054")
    assert_error("int main() { return 0; }", "E054")


def test_return_rules():
    assert_error("void f() { return 1.0; } void main() {}", "E055")
    assert_error("void a() {} void f() { return a(); } void main() {}", "E055")
    assert_error("float f() { return; } void main() {}", "E056")
    assert_error("float f() { return vec2(1.0); } void main() {}", "E057")
    assert_clean("float f(bool b) { if (b) return 1.0; } void main() {}")


def test_discard_only_in_fragment_shaders():
    assert_error("void main() { discard; }", "E150", "vertex")


def test_break_and_continue_need_a_loop():
    assert_error(frag("break;"), "E151")
    assert_error(frag("continue;"), "E152")


def test_conditions_must_be_scalar_bool():
    assert_error(frag("if (1) {}"), "E102")
    assert_error(frag("while (bvec2(true)) {}"), "E102")
    assert_error(frag("do {} while (1.0);"), "E102")
    assert_error(frag("for (;2;) {}"), "E102")


def test_unbraced_loop_body_has_its_own_scope():
    assert_error(frag("do int v = 0; while (false); v++;"), "E001")


def test_gl_fragcolor_and_gl_fragdata_together():
    assert_error(frag("gl_FragColor = vec4(1.0); if (false) gl_FragData[0] = vec4(1.0);"), "E115")


def test_fragment_builtins_are_not_in_vertex_shaders():
    assert_error("void main() { gl_FragColor = vec4(1.0); }", "E009", "vertex")


# -- the Analysis ---------------------------------------------------------

def test_analysis_records_types_symbols_and_uses():
    text = """attribute vec3 n; uniform mat3 m; varying vec3 v; const int K = 3;
        float helper(float x) { return x; }
        float unused(float x) { return x; }
        void main() { v = m * n; float a[K]; a[0] = helper(v.x); gl_Position = vec4(a[0]); }"""
    analysis = analyze_text(text, "vertex")
    assert not analysis.has_errors
    assert [s.name for s in analysis.attributes] == ["n"]
    assert [s.name for s in analysis.uniforms] == ["m"]
    assert [s.name for s in analysis.outputs] == ["v"]
    assert [f.name for f in analysis.functions_called_from_main()] == ["helper"]
    assert analysis.builtins_written == {"gl_Position"}
    v = next(s for s in analysis.symbols if s.name == "v")
    assert [u.is_write for u in v.uses] == [True, False]
    types = {str(t) for t in analysis.types.values()}
    assert {"vec3", "mat3", "float", "float[3]"} <= types
    a = next(s for s in analysis.symbols if s.name == "a")
    assert a.type == ArrayType(FLOAT, 3)
    k_uses = [node for node, sym in analysis.symbol_of.items() if sym.name == "K" and node is not sym.declaration]
    assert analysis.constants[k_uses[0]].data == (3,)


def test_constant_folding_results_are_recorded():
    analysis = analyze_text(frag("const int n = 2 * 3 + 1; const vec3 c = vec3(1.0, 2.0, 3.0).zyx;"))
    values = [v for v in analysis.constants.values() if v.type in (INT, VEC3)]
    assert any(v.type == INT and v.data == (7,) for v in values)
    assert any(v.type == VEC3 and v.data == (3.0, 2.0, 1.0) for v in values)


def test_builtin_reads_are_tracked():
    analysis = analyze_text(frag("gl_FragColor = gl_Color * gl_FragCoord.x;"))
    assert analysis.builtins_read == {"gl_Color", "gl_FragCoord"}
    assert analysis.builtins_written == {"gl_FragColor"}
    assert VEC4 in analysis.types.values()


def test_very_long_operator_chains_do_not_crash():
    chain = " + ".join(["1.0"] * 5000)
    analysis = analyze_text(frag(f"float x = {chain};"))
    assert not analysis.has_errors
