"""GL_EXT_gpu_shader4 in desktop GLSL 1.10/1.20: every addition only under
``#extension GL_EXT_gpu_shader4 : enable|require`` (``warn``: E400 at each
use), nothing of it without the directive.

The extension's overview: "full signed integer and unsigned integer
support", "the operators ... bitwise ... shift ... modulus", new samplers
and lookups, "flat" and "noperspective" varyings, "varying out" fragment
outputs, and the vertex inputs ``gl_VertexID``/``gl_InstanceID`` and the
fragment input ``gl_PrimitiveID``.
"""

from __future__ import annotations

import pytest

from glslx.ast.printer import print_unit
from glslx.frontend import run_front_end
from glslx.source import SourceFile
from glslx.types import ArrayType

from .test_basics import analyze_text

ON = "#version 110\n#extension GL_EXT_gpu_shader4 : enable\n"
OFF = "#version 110\n"


def diagnostics(text: str, stage: str = "fragment"):
    front = run_front_end(SourceFile("t.frag" if stage == "fragment" else "t.vert", text), stage)
    return front.diagnostics


def errors(text: str, stage: str = "fragment") -> list[str]:
    return [d.code for d in diagnostics(text, stage) if d.is_error]


def warnings(text: str, stage: str = "fragment") -> list[str]:
    return [d.code for d in diagnostics(text, stage) if not d.is_error]


def frag(globals_: str, body: str) -> str:
    return f"{globals_}\nvoid main() {{ {body} gl_FragColor = vec4(0.0); }}\n"


# Each fragment is valid with the extension and an error without it.
WITH_THE_EXTENSION_ONLY = [
    # §5.9: "The operator modulus (%) is not reserved anymore"
    frag("", "int a = 7 % 3;"),
    frag("", "int a = 7; a %= 3;"),
    # §5.9: bitwise and shift operators on signed and unsigned integers
    frag("", "int a = 6 & 3;"),
    frag("", "int a = 6 | 3;"),
    frag("", "int a = 6 ^ 3;"),
    frag("", "int a = ~6;"),
    frag("", "int a = 1 << 4;"),
    frag("", "ivec2 a = ivec2(8) >> 1;"),
    frag("", "int a = 1; a <<= 2; a |= 1; a &= 3; a ^= 1; a >>= 1;"),
    # §4.1: "unsigned int" and the unsigned vectors; §3.6 the `u` suffix
    frag("", "unsigned int a = 1u;"),
    frag("", "unsigned int a = 1U;"),
    frag("", "uvec2 a = uvec2(1u, 2u);"),
    frag("", "uvec4 a = uvec4(3u) % 2u;"),
    # §4.1: new samplers and §8.7 their lookups
    frag("uniform isampler2D s;", "ivec4 a = texture2D(s, vec2(0.5));"),
    frag("uniform usampler3D s;", "uvec4 a = texelFetch3D(s, ivec3(0), 0);"),
    frag("uniform sampler2D s;", "ivec2 a = textureSize2D(s, 0);"),
    frag("uniform sampler2D s;", "vec4 a = texture2DOffset(s, vec2(0.5), ivec2(1));"),
    frag("uniform samplerCubeShadow s;", "vec4 a = shadowCube(s, vec4(0.5));"),
    frag("uniform sampler2DArray s;", "vec4 a = texture2DArrayGrad(s, vec3(0.5), vec2(0.0), vec2(0.0));"),
    # §8.3: integer common functions, truncate, round
    frag("", "int a = abs(-3) + sign(-2) + min(1, 2) + max(1, 2) + clamp(5, 0, 3);"),
    frag("", "uvec2 a = clamp(uvec2(5u), 0u, 3u);"),
    frag("", "vec2 a = truncate(vec2(1.5)) + round(vec2(1.5));"),
    # §8.6: relational functions on uvec
    frag("", "bvec2 a = lessThan(uvec2(1u), uvec2(2u));"),
    # §4.3.8 / §4.3.6: interpolation qualifiers and integer varyings, varying out
    frag("flat varying vec4 c;", "vec4 a = c;"),
    frag("noperspective varying vec4 c;", "vec4 a = c;"),
    frag("flat varying ivec2 c;", "ivec2 a = c;"),
    frag("varying out vec4 o;", "o = vec4(1.0);"),
    # §8.7: the Lod lookups in a fragment shader
    frag("uniform sampler2D s;", "vec4 a = texture2DLod(s, vec2(0.5), 0.0);"),
    # §7.2
    frag("", "int a = gl_PrimitiveID;"),
]


@pytest.mark.parametrize("text", WITH_THE_EXTENSION_ONLY)
def test_an_addition_is_accepted_with_the_extension(text):
    assert errors(ON + text) == []
    assert errors(ON.replace("enable", "require") + text) == []


@pytest.mark.parametrize("text", WITH_THE_EXTENSION_ONLY)
def test_an_addition_is_an_error_without_the_extension(text):
    assert errors(OFF + text), "GLSL 1.10 reserves it or does not have it"
    # GLSL 1.10 §3.3: "disable: Behave ... as if the extension extension_name
    # is not part of the language definition"
    assert errors(ON.replace("enable", "disable") + text)
    assert errors("#version 110\n#extension GL_EXT_gpu_shader4 : enable\n#extension all : disable\n" + text)


@pytest.mark.parametrize("text", WITH_THE_EXTENSION_ONLY)
def test_an_addition_under_warn_compiles_with_a_warning(text):
    # GLSL 1.10 §3.3: "warn: Behave as specified by the extension
    # extension_name, except issue warnings on any detectable use of that
    # extension".
    warned = ON.replace("enable", "warn") + text
    assert errors(warned) == []
    assert "E400" in warnings(warned)
    assert "E400" not in warnings(ON + text)


def test_glsl_120_has_the_extension_too():
    assert errors("#version 120\n#extension GL_EXT_gpu_shader4 : enable\n" + frag("", "int a = 7 % 3;")) == []
    assert errors("#version 120\n" + frag("", "int a = 7 % 3;"))


def test_es_100_has_no_gpu_shader4():
    # The extension is a desktop one: in ES 1.00 the directive names an
    # unsupported extension and `%` stays reserved (ES 1.00 §5.1).
    text = "#version 100\n#extension GL_EXT_gpu_shader4 : enable\nprecision mediump float;\n" \
        + frag("", "int a = 7 % 3;")
    assert errors(text)


def test_the_macro_is_defined():
    # "#define GL_EXT_gpu_shader4 1" for an implementation with the extension.
    text = OFF + "#if GL_EXT_gpu_shader4 != 1\n#error no macro\n#endif\n" + frag("", "")
    assert errors(text) == []


def test_the_directive_no_longer_says_the_additions_are_unchecked():
    assert "E401" not in warnings(ON + frag("", ""))


# -- types and conversions --------------------------------------------------------

@pytest.mark.parametrize("body", [
    "unsigned int a = 1;",            # int -> unsigned int: no implicit conversion
    "int a = 1u;",                    # unsigned int -> int
    "uvec2 a = ivec2(1);",
    "unsigned int a = 1u; int b = 2; int c = a + b;",
    "ivec2 a = ivec2(1) & uvec2(1u);",  # §5.9: & | ^ need the same signedness
    "unsigned int a = 3u % 2;",
    "float a = 1.5 % 2.0;",           # % takes integers only
    "int a = ~1.0;",
    "float a = 1.0 << 2;",
    "int a = 1 << ivec2(1);",          # a scalar shifted by a vector
    "ivec2 a = ivec2(1) << ivec3(1);",
    "bvec2 a = lessThan(uvec2(1u), ivec2(1));",
    "int a = abs(1u);",                # no unsigned abs
])
def test_integer_rules_of_the_extension(body):
    assert errors(ON + frag("", body)), body


def test_unsigned_int_is_one_type_with_uint():
    analysis = analyze_text(ON + frag("", "unsigned int a = 1u; uint b = a; unsigned int c = unsigned int(2.5);"))
    assert [d.code for d in analysis.diagnostics if d.is_error] == []


def test_unsigned_alone_stays_reserved():
    # GLSL 1.10 §3.6 reserves `unsigned`; only `unsigned int` is a type.
    assert "S003" in errors(ON + frag("", "unsigned a = 1u;"))
    assert "S003" in errors(ON + frag("", "unsigned float a = 1.0;"))
    assert "S003" in errors(OFF + frag("", "unsigned int a = 1;"))


def test_unsigned_int_may_have_a_comment_between_its_words():
    assert errors(ON + frag("", "unsigned /* x */ int a = 1u;")) == []


def test_a_declaration_with_unsigned_int_prints_back():
    front = run_front_end(SourceFile("t.frag", ON + frag("uniform unsigned int w;", "")), "fragment")
    assert "uniform unsigned int w;" in print_unit(front.unit)


def test_the_integer_operators_fold_with_32_bit_wrap():
    # §4.1.3 of GLSL 1.30, which the extension's integers follow: "the
    # low-order 32 bits are kept"; array sizes need the folded value.
    analysis = analyze_text(ON + frag("", "float a[7 % 4]; float b[(1 << 31) == -2147483648 ? 2 : 5];"
                                          " float c[int((0xFFFFFFFFu + 2u) | 4u)]; float d[~(-4) ^ 1];"))
    assert [d.code for d in analysis.diagnostics if d.is_error] == []
    sizes = {s.name: s.type.size for s in analysis.symbols if isinstance(s.type, ArrayType)}
    assert sizes == {"a": 3, "b": 2, "c": 5, "d": 2}


# -- lookups ----------------------------------------------------------------------

def test_an_integer_sampler_lookup_returns_an_integer_vector():
    assert errors(ON + frag("uniform isampler2D s;", "vec4 a = texture2D(s, vec2(0.5));"))
    assert errors(ON + frag("uniform usampler2D s;", "ivec4 a = texture2D(s, vec2(0.5));"))
    assert errors(ON + frag("uniform usampler2D s;", "uvec4 a = texture2D(s, vec2(0.5));")) == []


def test_texel_fetch_takes_integer_coordinates():
    assert errors(ON + frag("uniform sampler2D s;", "vec4 a = texelFetch2D(s, vec2(0.5), 0);"))
    assert errors(ON + frag("uniform sampler2DRect s;", "vec4 a = texelFetch2DRect(s, ivec2(1), 0);"))
    assert errors(ON + frag("uniform sampler2DRect s;", "vec4 a = texelFetch2DRect(s, ivec2(1));")) == []


def test_bias_lookups_are_fragment_only():
    # GLSL 1.10 §8.7, kept by the extension: "The bias parameter is not
    # accepted in a vertex shader."
    body = "gl_Position = vec4(texture2DOffset(s, vec2(0.5), ivec2(1), 1.0));"
    vert = ON + "uniform sampler2D s;\nvoid main() { " + body + " }\n"
    assert errors(vert, "vertex")
    assert errors(vert.replace(", 1.0)", ")"), "vertex") == []


def test_no_integer_shadow_sampler():
    # §4.1: the integer samplers have no Shadow forms.
    assert errors(ON + frag("uniform isampler2DShadow s;", ""))


# -- stages -----------------------------------------------------------------------

def test_vertex_and_instance_ids_are_vertex_inputs():
    # §7.1: "gl_VertexID ... gl_InstanceID" are vertex shader inputs.
    vert = ON + "void main() { gl_Position = vec4(float(gl_VertexID + gl_InstanceID)); }\n"
    assert errors(vert, "vertex") == []
    assert errors(vert.replace(ON, OFF), "vertex")
    assert errors(ON + frag("", "int a = gl_VertexID;"))
    assert errors(ON + frag("", "int a = gl_InstanceID;"))


def test_the_primitive_id_is_a_fragment_input():
    vert = ON + "void main() { gl_Position = vec4(float(gl_PrimitiveID)); }\n"
    assert errors(vert, "vertex")


def test_the_ids_are_read_only():
    assert errors(ON + "void main() { gl_VertexID = 1; gl_Position = vec4(0.0); }\n", "vertex")


def test_varying_out_is_a_fragment_output_only():
    # §4.3.6: "varying out" outputs "are only available in fragment shaders".
    vert = ON + "varying out vec4 o;\nvoid main() { gl_Position = vec4(0.0); }\n"
    assert "E402" in errors(vert, "vertex")


def test_varying_out_types():
    assert "E405" in errors(ON + frag("varying out mat4 o;", ""))
    assert "E405" in errors(ON + frag("varying out bool o;", ""))
    for t in ("float", "vec3", "int", "ivec4", "unsigned int", "uvec2"):
        assert errors(ON + frag(f"varying out {t} o;", "")) == [], t


def test_varying_out_is_global_only():
    assert errors(ON + frag("", "varying out vec4 o;"))


def test_an_integer_varying_must_be_flat():
    # §4.3.6: "If a varying ... is a signed or unsigned integer or integer
    # vector, then it must be qualified with the interpolation qualifier flat."
    assert "E403" in errors(ON + frag("varying ivec2 v;", ""))
    assert "E403" in errors(ON + frag("varying unsigned int v[2];", ""))
    assert errors(ON + frag("flat varying unsigned int v[2];", "")) == []
    assert "E403" in errors(ON + "varying int v;\nvoid main() { v = 1; gl_Position = vec4(0.0); }\n", "vertex")


def test_interpolation_qualifiers_qualify_varyings_only():
    assert "E404" in errors(ON + frag("flat uniform int u;", ""))
    assert "E404" in errors(ON + "flat attribute vec4 a;\nvoid main() { gl_Position = a; }\n", "vertex")
    assert errors(ON + frag("centroid noperspective varying vec2 a; noperspective centroid varying vec2 b;", "")) == []


def test_attributes_may_be_integers_but_not_arrays_or_bools():
    # §4.3.3: attributes "can be ... signed and unsigned integer scalars and vectors".
    ok = ON + "attribute ivec2 a; attribute unsigned int b;\nvoid main() { gl_Position = vec4(a, b, 1); }\n"
    assert errors(ok.replace("vec4(a, b, 1)", "vec4(float(a.x), float(b), 0.0, 1.0)"), "vertex") == []
    assert "E023" in errors(ON + "attribute bool a;\nvoid main() { gl_Position = vec4(0.0); }\n", "vertex")
    assert "E023" in errors(OFF + "attribute ivec2 a;\nvoid main() { gl_Position = vec4(0.0); }\n", "vertex")


def test_a_varying_of_bool_stays_an_error():
    assert "E024" in errors(ON + frag("flat varying bool b;", ""))


def test_truncate_and_round_fold():
    # GLSL 1.20 §4.3.3: built-in calls with constant arguments are constant
    # expressions (GLSL 1.10 has no such rule).
    analysis = analyze_text(ON.replace("110", "120") + frag("", "float a[int(truncate(2.7)) + int(round(2.5))];"))
    assert [d.code for d in analysis.diagnostics if d.is_error] == []
    sizes = {s.name: s.type.size for s in analysis.symbols if isinstance(s.type, ArrayType)}
    assert sizes == {"a": 5}


def test_user_functions_named_like_the_additions_stay_user_functions_without_it():
    # Without the directive `round`, `truncate` and `texelFetch2D` are no
    # built-ins of GLSL 1.10: a shader may define them.
    text = OFF + ("float round(float x) { return floor(x + 0.5); }\nfloat truncate(float x) { return x; }\n"
                  "vec4 texelFetch2D(vec2 p) { return vec4(p, 0.0, 1.0); }\n"
                  "void main() { gl_FragColor = texelFetch2D(vec2(round(0.4), truncate(0.2))); }\n")
    assert errors(text) == []


def test_a_lookup_offset_must_be_constant():
    # §8.7: "a constant integer vector used to offset the texel locations";
    # GLSL 1.30 §8.7: "The offset value must be a constant expression."
    assert "E406" in errors(ON + frag("uniform sampler2D s; uniform ivec2 o;", "vec4 a = texture2DOffset(s, vec2(0.5), o);"))
    assert "E406" in errors(ON + frag("uniform sampler1DShadow s; uniform int o;",
                                      "vec4 a = shadow1DOffset(s, vec3(0.5), o, 1.0);"))
    assert errors(ON + frag("uniform sampler2D s; const ivec2 o = ivec2(1, -1);",
                            "vec4 a = texture2DOffset(s, vec2(0.5), o, 1.0) + texelFetch2DOffset(s, ivec2(0), 0, o);")) == []
    assert "E406" in errors("#version 130\nuniform sampler2D s; uniform ivec2 o; out vec4 c;\n"
                            "void main() { c = textureOffset(s, vec2(0.5), o); }\n")


def test_a_plain_global_out_is_a_fragment_output_under_the_extension():
    # Mesa takes `out vec4 c;` in a 1.10/1.20 fragment shader with the
    # extension as `varying out` (piglit's open-coded-bitfieldReverse).
    assert errors(ON + "out vec4 c;\nvoid main() { c = vec4(1.0); }\n") == []
    assert "E020" in errors(OFF + "out vec4 c;\nvoid main() { c = vec4(1.0); }\n")
    assert errors(ON + "out vec4 c;\nvoid main() { c = vec4(1.0); gl_Position = c; }\n", "vertex")


def test_the_new_words_are_plain_names_without_the_extension():
    # GLSL 1.10 §3.6 neither reserves nor defines `uint`, `uvec2`, `flat`,
    # `noperspective` or `isampler2D`: without the directive they may name
    # variables.
    body = "float uint = 1.0; float uvec2 = 2.0; float flat = 3.0; float noperspective = 4.0; float isampler2D = 5.0;"
    assert errors(OFF + frag("", body)) == []
    assert errors(ON + frag("", body))


def test_a_reserved_unsigned_says_which_extension_makes_it_a_type():
    found = [d for d in diagnostics(OFF + frag("", "unsigned int a = 1;")) if d.code == "S003"]
    assert found and "#extension GL_EXT_gpu_shader4 : enable" in (found[0].help or "")


@pytest.mark.parametrize("word", ["flat", "noperspective"])
def test_an_interpolation_word_without_the_extension_says_which_extension_makes_it_a_qualifier(word):
    """GL_EXT_gpu_shader4 §4.3.8: `flat` and `noperspective` qualify
    varyings; without the extension (or GLSL 1.30) they are plain names, so
    `flat varying` is a syntax error whose help names the extension."""
    found = [d for d in diagnostics(OFF + frag(f"{word} varying float x;", "")) if d.code == "S001"]
    assert found and "#extension GL_EXT_gpu_shader4 : enable" in (found[0].help or "")


def test_a_syntax_error_after_an_ordinary_name_gets_no_extension_help():
    found = [d for d in diagnostics(OFF + frag("foo varying float x;", "")) if d.code == "S001"]
    assert found and "GL_EXT_gpu_shader4" not in (found[0].help or "")
