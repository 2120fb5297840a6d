"""Regressions for what the mutation fuzzer (tests/fuzz) found: inputs
that glslx checked clean and translated with exit 0, and that
``glslangValidator -l`` then rejected.  Each test checks the verdict of
``glslx check`` and, for the translator classes, that the translation of
every target compiles and links."""

from __future__ import annotations

import pytest

import glslx
from glslx.api import check
from glslx.translate.validate import glslang, validate

TARGETS = ("330 core", "410 core", "450 core", "300 es")


def _linked(sources: dict[str, str], target: str) -> dict[str, str]:
    if glslang() is None:
        pytest.fail("glslangValidator is not installed (run scripts/setup)")
    result = glslx.translate(sources, target)
    assert result.ok, [(d.code, d.message) for d in result.diagnostics]
    stages = [("vertex" if name.endswith(".vert") else "fragment", text) for name, text in result.sources.items()]
    verdict = validate(stages)
    assert verdict.ok, f"{target}:\n{verdict.detail}\n" + "\n".join(result.sources.values())
    return result.sources


def _codes(text: str, stage: str = "fragment") -> list[str]:
    return [d.code for d in check(text, stage=stage)]


# -- integer literals (GLSL 1.10 §4.1.3, 4.60 §4.1.3: 32 bits) ----------------------------------
@pytest.mark.parametrize("literal", ["0xFFFFFFFFFFFFFFFFF", "4294967296", "99999999999999999999", "0x100000000",
                                     "077777777777"])
def test_integer_literal_beyond_32_bits_is_an_error(literal):
    codes = _codes(f"void main() {{ int i = {literal}; gl_FragColor = vec4(1.0); }}")
    assert codes == ["S007"]


def test_array_index_beyond_32_bits_is_an_error():
    codes = _codes("uniform vec4 v[4];\nvoid main() { gl_FragColor = v[4294967296]; }")
    assert "S007" in codes


@pytest.mark.parametrize("literal", ["4294967295", "0xFFFFFFFF", "2147483648", "037777777777"])
def test_integer_literal_within_32_bits_is_accepted(literal):
    assert "S007" not in _codes(f"void main() {{ int i = {literal}; gl_FragColor = vec4(1.0); }}")


# -- qualifiers added to a declared name ---------------------------------------------------------
def test_storage_qualifier_on_a_declared_name_is_an_error():
    codes = _codes("uniform vec4 arg0;\nuniform arg0;\nvoid main() { gl_FragColor = arg0; }")
    assert codes == ["E049"]


def test_invariant_on_a_declared_varying_is_still_accepted():
    assert _codes("#version 120\ninvariant varying vec4 c;\nvarying vec4 d;\ninvariant d;\n"
                  "void main() { gl_Position = c + d; }", "vertex") == []


# -- the comma operator in constant expressions (1.10 §4.3.3 allows it, 1.20 and ES 3.00 do not) ---
@pytest.mark.parametrize("target", TARGETS)
def test_constant_sequence_translates_to_its_last_operand(target):
    src = ("const int n = (1, 2);\nfloat a[(3, 4)];\n"
           "void main() { a[1] = 0.5; gl_FragColor = vec4(float(n) * a[1]); }\n")
    assert _codes(src) == []
    out = _linked({"a.frag": src}, target)["a.frag"]
    assert "const int n = (2);" in out and "float a[(4)];" in out


# -- __VERSION__ tests after #version is rewritten ------------------------------------------------
@pytest.mark.parametrize("target", TARGETS)
def test_version_test_keeps_the_branch_the_source_compiled(target):
    src = ("#if __VERSION__ >= 130\n#error needs the legacy branch\n#else\n#define C vec4(1.0)\n#endif\n"
           "void main() { gl_FragColor = C; }\n")
    out = _linked({"a.frag": src}, target)["a.frag"]
    assert "#if 110 >= 130" in out


# -- extra tokens after #endif / #else / #ifdef NAME ------------------------------------------------
@pytest.mark.parametrize("target", TARGETS)
def test_junk_after_endif_becomes_a_comment(target):
    src = "#ifdef GL_ES junk\n#endif\n#if 1\n#define X 1.0\n#else stray\n#endif trailing words\n" \
          "void main() { gl_FragColor = vec4(X); }\n"
    assert _codes(src).count("P021") == 3
    out = _linked({"a.frag": src}, target)["a.frag"]
    assert "#endif // trailing words" in out and "#else // stray" in out


# -- backslash-newline (line continuation: GLSL 4.20 and ES 3.00 only) ------------------------------
CONTINUED = ("// a comment that goes on \\\nonto this line\n#define Y 1.0 \\\n    + 2.0\n"
             "void main() { gl_FragColor = vec4(Y); }\\\n\n/* block \\\n */\n")


@pytest.mark.parametrize("target", TARGETS)
def test_backslash_continuations_translate(target):
    out = _linked({"a.frag": CONTINUED}, target)["a.frag"]
    if target in ("330 core", "410 core"):
        assert "//onto this line" in out and "#define Y 1.0      + 2.0" in out
    # the lines after a continued directive keep their numbers
    assert out.count("\n") >= CONTINUED.count("\n")


def test_continued_line_comment_before_version_stays_before_it():
    out = _linked({"a.frag": "// header \\\n   still the header\nvoid main() { gl_FragColor = vec4(1.0); }\n"},
                  "330 core")["a.frag"]
    assert out.index("still the header") < out.index("#version")


# -- vertical tab and form feed --------------------------------------------------------------------
@pytest.mark.parametrize("target", TARGETS)
def test_vertical_tab_and_form_feed_become_spaces(target):
    src = "\x0bvoid main()\n{\x0c gl_FragColor = vec4(1.0); // \x0b in a comment\n}\n\x0c\n"
    assert _codes(src) == []
    out = _linked({"a.frag": src}, target)["a.frag"]
    assert "\x0c" not in out and out.count("\x0b") == 1


# -- byte-order mark -------------------------------------------------------------------------------
@pytest.mark.parametrize("target", TARGETS)
def test_byte_order_mark_translation_links(target):
    _linked({"a.frag": "\ufeffvoid main() { gl_FragColor = vec4(1.0); }\n"}, target)


# -- ES 3.00: no uniform initialisers, no implicit conversions ----------------------------------------
def test_es_uniform_initializer_moves_into_the_manifest():
    src = "#version 120\nuniform float gain = 2.0;\nvoid main() { gl_FragColor = vec4(gain); }\n"
    result = glslx.translate({"a.frag": src}, "300 es")
    assert not [d for d in result.diagnostics if d.is_error]
    assert "uniform float gain;" in result.sources["a.frag"]
    assert any(v["name"] == "gain" for v in result.manifest["uniform_values"])
    _linked({"a.frag": src}, "300 es")


def test_core_target_keeps_the_uniform_initializer():
    src = "#version 120\nuniform float gain = 2.0;\nvoid main() { gl_FragColor = vec4(gain); }\n"
    assert "uniform float gain = 2.0;" in _linked({"a.frag": src}, "330 core")["a.frag"]


IMPLICIT = """#version 120
struct S { float a; vec2 b; };
uniform int k;
float g(float x) { return 1.0; }
void main() {
  float f = 8;
  f += 2;
  f = k;
  bool b = 1 == 1.0;
  vec2 v = vec2(1, 2) * 2;
  v = v + ivec2(1, 2);
  float a[2] = float[2](1, 2.0);
  S s = S(1, ivec2(1));
  float c = b ? 1 : 2.0;
  f = g(1) + sin(2) + pow(2, 3);
  gl_FragColor = vec4(f, a[0], s.a, c);
}
"""


def test_es_output_writes_out_the_implicit_conversions_of_120():
    assert _codes(IMPLICIT) == []
    out = _linked({"a.frag": IMPLICIT}, "300 es")["a.frag"]
    for expected in ("float f = float(8);", "f += float(2);", "f = float(k);",
                     "float(1) == 1.0", "vec2(1, 2) * float(2)", "v + vec2(ivec2(1, 2))",
                     "float[2](float(1), 2.0)", "S(float(1), vec2(ivec2(1)))", "b ? float(1) : 2.0",
                     "g(float(1)) + sin(float(2)) + pow(float(2), float(3))"):
        assert expected in out, expected


def test_core_output_keeps_the_implicit_conversions():
    out = _linked({"a.frag": IMPLICIT}, "330 core")["a.frag"]
    assert "float f = 8;" in out


# -- macros defined by the source over the code the translation appends ------------------------------
@pytest.mark.parametrize("target", TARGETS)
def test_macro_named_main_does_not_capture_the_generated_main(target):
    src = ("void main()\n{\n\tif (gl_Vertex.x <= 20.0)\n\t\tgl_FrontColor = vec4(1.0, 0.0, 0.0, 0.0);\n"
           "#define main(a, b) ((a) + (b))\n\telse\n\t\tgl_FrontColor = vec4(0.0, 1.0, 0.0, 0.0);\n"
           "\tgl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n}\n")
    assert _codes(src, "vertex") == []
    out = _linked({"a.vert": src}, target)["a.vert"]
    assert "#undef main\nvoid main()" in out


# -- a non-void function without any return (glslang: "function does not return a value") ----------
def test_function_without_any_return_is_refused_before_translation():
    # Mesa and glslangValidator reject it; so does glslx's checker (E158), so
    # the translator never writes one (the fuzzer found it translated).
    src = ("bool f() { gl_FragColor = vec4(1.0); }\nvec2 g(float x) { if (x > 0.0) return vec2(x); }\n"
           "void main() { f(); g(1.0); }\n")
    assert "E158" in _codes(src)
    result = glslx.translate({"a.frag": src}, "330 core")
    assert not result.ok


# -- preprocessor: literals beyond 32 bits, GL_ES between desktop and ES ------------------------------
def test_if_with_a_literal_beyond_32_bits_is_an_error():
    codes = _codes("#if __VERSION__ >= 4294967296\n#error x\n#endif\nvoid main() { gl_FragColor = vec4(1.0); }\n")
    assert codes == ["P037"]


@pytest.mark.parametrize("target", TARGETS)
def test_literal_beyond_32_bits_in_a_skipped_group_is_neutralised(target):
    src = ("#if __VERSION__ >= 130\n#error too new\n#line 10 100000000000\n#endif\n"
           "void main() { gl_FragColor = vec4(1.0); }\n")
    assert _codes(src) == []
    assert "#line 11 0\n" in _linked({"a.frag": src}, target)["a.frag"]  # 10 + 1: the line rule of 3.30 and ES


@pytest.mark.parametrize("target", TARGETS)
def test_gl_es_tests_keep_the_branches_of_a_desktop_source(target):
    src = ("#ifdef GL_ES\nprecision mediump float; this is skipped on the desktop\n#endif\n"
           "#ifndef GL_ES\n#define P 1.0\n#endif\n#if defined(GL_ES) || !defined GL_ES\n#define Q 2.0\n#endif\n"
           "void main() { gl_FragColor = vec4(P, Q, 0.0, 1.0); }\n")
    out = _linked({"a.frag": src}, target)["a.frag"]
    if target == "300 es":
        assert "#if 0\nprecision" in out and "#if 1\n#define P" in out and "#if 0 || !0" in out
    else:
        assert "#ifdef GL_ES" in out


@pytest.mark.parametrize("target", ("330 core", "300 es"))
def test_gl_es_tests_keep_the_branches_of_an_es_source(target):
    src = ("#version 100\n#ifdef GL_ES\nprecision mediump float;\n#else\nthis is skipped in ES\n#endif\n"
           "void main() { gl_FragColor = vec4(1.0); }\n")
    out = _linked({"a.frag": src}, target)["a.frag"]
    assert ("#if 1\nprecision" in out) == (target == "330 core")


# -- a vertex shader that writes only the back colours ------------------------------------------------
@pytest.mark.parametrize("target", TARGETS)
def test_back_secondary_colour_alone_translates(target):
    vert = ("attribute vec4 vertex;\nvoid main() {\n    gl_Position = gl_ModelViewProjectionMatrix * vertex;\n"
            "    gl_BackSecondaryColor = vertex;\n    gl_BackColor = vertex;\n}\n")
    frag = "void main() { gl_FragColor = gl_Color + gl_SecondaryColor; }\n"
    _linked({"a.vert": vert, "a.frag": frag}, target)
    _linked({"a.vert": vert, "a.frag": "void main() { gl_FragColor = vec4(1.0); }\n"}, target)


@pytest.mark.parametrize("target", TARGETS)
def test_continued_version_line_keeps_the_header_off_it(target):
    src = "// a.frag\n#version 120\\\n\nvoid main()\n{\n    gl_FragColor = gl_Color;\n}\n"
    out = _linked({"a.frag": src}, target)["a.frag"]
    version_line = next(line for line in out.splitlines() if line.startswith("#version"))
    assert version_line.rstrip("\\").split()[1:] == target.split()


@pytest.mark.parametrize("declaration", ["varying vec4[3];", "float[2];", "uniform mat4[3];"])
def test_array_type_without_a_name_is_an_error(declaration):
    codes = _codes(f"{declaration}\nvoid main() {{ gl_FragColor = vec4(1.0); }}\n")
    assert codes == ["E032"]


def test_struct_declaration_without_a_name_is_still_accepted():
    assert _codes("struct S { float a; };\nvoid main() { S s = S(1.0); gl_FragColor = vec4(s.a); }\n") == []


@pytest.mark.parametrize("target", TARGETS)
def test_a_run_of_backslashes_ending_a_comment_line_translates(target):
    src = ("void main()\n{\n    gl_FragColor = vec4(1.0); // two \\\\\n    still a comment\n}\n"
           "/* gl_Vertex \\\\\n */\n")
    assert _codes(src) == []
    _linked({"a.frag": src}, target)


# -- malformed #pragma optimize / debug (GLSL 1.10 §3.3; Mesa ignores it, glslang rejects it) ----------
@pytest.mark.parametrize("pragma", ["optimize(off", "optimize(", "optimize", "debug(on", "optimize(on) extra"])
def test_malformed_optimize_or_debug_pragma_is_a_warning(pragma):
    assert _codes(f"#pragma {pragma}\nvoid main() {{ gl_FragColor = vec4(1.0); }}\n") == ["P090"]


@pytest.mark.parametrize("pragma", ["optimize(off)", "debug ( on )", "STDGL invariant(all)", "STDGL invariant(all",
                                    "once", "vendor_specific(("])
def test_well_formed_or_unknown_pragma_is_accepted(pragma):
    # "If an implementation does not recognize the tokens following #pragma,
    # then it will ignore that pragma" (GLSL 1.10 §3.3)
    assert _codes(f"#pragma {pragma}\nvoid main() {{ gl_FragColor = vec4(1.0); }}\n") == []


@pytest.mark.parametrize("target", TARGETS)
def test_malformed_pragma_becomes_a_comment_in_the_translation(target):
    src = "#pragma optimize(off\n#pragma optimize(off)\nvoid main() { gl_FragColor = vec4(1.0); }\n"
    out = _linked({"a.frag": src}, target)["a.frag"]
    assert "// #pragma optimize(off\n" in out and "\n#pragma optimize(off)\n" in out


# -- backslash-newline before #version (glslang does not splice there, even in 4.50) ---------------------
@pytest.mark.parametrize("target", TARGETS)
@pytest.mark.parametrize("src", [
    "\ufeff\\\n#version 120\nvoid main() { gl_FragColor = vec4(1.0); }\n",
    "\\\n#version 120\nvoid main() { gl_FragColor = vec4(1.0); }\n",
    "\ufeff// c\n\\\n\\\r\n#version 120\r\nvoid main() { gl_FragColor = vec4(1.0); }\r\n",
    "#version 110\\\n\nvoid main() { gl_FragColor = vec4(1.0); }\n",
], ids=["after-a-byte-order-mark", "first-line", "after-a-comment-crlf", "ending-the-version-line"])
def test_backslash_newline_before_or_ending_version_is_written_out(src, target):
    out = _linked({"a.frag": src}, target)["a.frag"]
    assert "\\" not in out


@pytest.mark.parametrize("target", TARGETS)
def test_backslash_newline_inside_version_translates(target):
    # the version rewrite and the splice of `#\` + newline used to overlap
    # (an internal error, M006, in 3.30 and 4.10)
    src = "\ufeff#\\\nversion 120\nvoid main()\n{ gl_FragColor = vec4(1.0); }\n"
    out = _linked({"a.frag": src}, target)["a.frag"]
    assert out.startswith(f"#version {target}\n") and "\\" not in out


# -- numbers glslang's scanner rejects outside active code (a macro body, a skipped group) -------------
@pytest.mark.parametrize("target", TARGETS)
@pytest.mark.parametrize("number", ["0x", "1e", "0xg", "08", "1.0e+", ".5e", "4294967296", "040000000000"])
def test_malformed_number_in_an_unused_macro_or_a_skipped_group_is_neutralised(number, target):
    src = (f"#define UNUSED {number} \\\n + 2\n#if 0\nint i = {number};\n#endif\n"
           "void main() { gl_FragColor = vec4(1.0); }\n")
    assert _codes(src) == []
    out = _linked({"a.frag": src}, target)["a.frag"]
    assert number not in out.replace("#version 300 es", "")


@pytest.mark.parametrize("target", TARGETS)
def test_valid_numbers_in_skipped_groups_and_macros_are_kept(target):
    src = ("#define A 0x1p\n#define B 09.5\n#if 0\nfloat f = 1.0e400 + 1.5f + 08e1; int i = 0xFFFFFFFF + 037777777777;\n#endif\n"
           "void main() { gl_FragColor = vec4(1.0); }\n")
    out = _linked({"a.frag": src}, target)["a.frag"]
    for number in ("0x1p", "09.5", "1.0e400", "1.5f", "08e1", "0xFFFFFFFF", "037777777777"):
        assert number in out, number


# -- invariant fragment inputs (ES 3.00 §4.6.1, GLSL 4.30 §4.6.1: only outputs can be invariant) -----
INVARIANT_VERT = ("#version 120\ninvariant varying vec3 normal;\nvarying vec2 uv;\ninvariant uv;\n"
                  "void main() { normal = gl_Normal; uv = gl_MultiTexCoord0.xy; gl_Position = ftransform(); }\n")
INVARIANT_FRAG = ("#version 120\ninvariant varying vec3 normal;\nvarying vec2 uv;\ninvariant uv;\n"
                  "void main() { gl_FragColor = vec4(normal, uv.x); }\n")


@pytest.mark.parametrize("target", TARGETS)
def test_invariant_fragment_inputs_translate(target):
    assert _codes(INVARIANT_VERT, "vertex") == [] and _codes(INVARIANT_FRAG) == []
    out = _linked({"a.vert": INVARIANT_VERT, "a.frag": INVARIANT_FRAG}, target)
    assert "invariant out vec3 normal;" in out["a.vert"] and "invariant uv;" in out["a.vert"]
    keeps = target in ("330 core", "410 core")
    assert ("invariant in vec3 normal;" in out["a.frag"]) == keeps
    assert ("invariant uv;" in out["a.frag"]) == keeps
    assert ("invariant" in out["a.frag"]) == keeps


def test_invariant_still_has_to_match_in_120():
    frag = INVARIANT_FRAG.replace("invariant varying", "varying")
    assert [d.code for d in check({"a.vert": INVARIANT_VERT, "a.frag": frag})] == ["L005"]


def test_invariant_statement_on_a_fragment_input_is_accepted_in_330():
    # the translation of `invariant uv;` (1.20) in a fragment shader; glslang
    # accepts it in 3.30 and 4.10, as the declaration form `invariant in`
    src = "#version 330\nin vec4 x;\ninvariant x;\nout vec4 c;\nvoid main() { c = x; }\n"
    assert _codes(src) == []


# -- a macro named `int` left defined at the end (glslangValidator's own text after the shader uses it) --
@pytest.mark.parametrize("target", TARGETS)
@pytest.mark.parametrize("epilogue", [False, True], ids=["plain", "with-generated-main"])
def test_macro_named_int_is_undefined_at_the_end_of_the_translation(target, epilogue):
    body = "gl_FrontColor = gl_Color; " if epilogue else ""
    src = (f"void main()\n{{\n  int i = 1;\n  {body}gl_Position = gl_Vertex * float(i);\n"
           "#define int 1 \\\n + 2\n}\n")
    assert _codes(src, "vertex") == []
    out = _linked({"a.vert": src, "a.frag": "void main() { gl_FragColor = gl_Color; }\n"}, target)["a.vert"]
    assert out.rstrip().endswith("}") if epilogue else out.rstrip().endswith("#undef int")
    assert "#undef int\n" in out


# -- a backslash before a lone carriage return (glslang: a line continuation, even in a comment) --------
@pytest.mark.parametrize("target", TARGETS)
def test_backslash_before_a_lone_carriage_return_in_a_comment_goes(target):
    src = ("\ufeffvarying vec4 color;\runiform vec4 arg0;\r/* a comment \\\r */\rvoid main()\r{\r"
           "  gl_Position = gl_Vertex;\r  color = arg0;\r}\r")
    assert not [d.code for d in check(src, stage="vertex", link=False) if d.is_error]
    out = _linked({"a.vert": src, "a.frag": "varying vec4 color;\nvoid main() { gl_FragColor = color; }\n"},
                  target)["a.vert"]
    assert ("\\" in out) == (target in ("450 core", "300 es"))  # where line continuation exists


# -- a lone carriage return ends a line comment and a directive (GLSL 1.10 §3.1, glslang) -------------------
@pytest.mark.parametrize("target", TARGETS)
def test_lone_carriage_return_ends_a_line_comment_and_a_directive(target):
    src = ("const vec4 v = vec4(0., 1., 0., 1.);\r\rvoid main()\r{\r\tgl_FragColor = v;\r"
           "\tif (gl_FragCoord.x >= 1.0)\r\t\treturn;  // every second pixel\r#define W vec4(1.0)\r"
           "\tgl_FragColor = W - v;\r}\r")
    assert _codes(src) == []
    out = _linked({"a.frag": src}, target)["a.frag"]
    assert "// every second pixel\r#define W vec4(1.0)\r" in out


def test_lone_carriage_returns_count_lines_in_diagnostics():
    src = "void main()\r{\r  gl_FragColor = vec4(1.0)\r}\r"
    (d,) = check(src, stage="fragment")
    assert d.code == "S001" and d.location().line == 4


@pytest.mark.parametrize("line", ["#\udcffpragma optimize(off)", "#\udcffpragma", "# \udcffdefine A 1"])
def test_invalid_character_between_the_hash_and_the_directive_name_is_an_error(line):
    """Found by a fuzz run on seed 21 (glslang: "invalid directive"): GLSL
    1.10 §3.3, the "#" "may also be followed by spaces and horizontal tabs,
    preceding the directive"; only a #pragma's, #error's and #include's
    own text is free."""
    assert "P001" in _codes("void main() { gl_Position = gl_Vertex; }\n" + line + "\n", "vertex")


def test_a_pragmas_own_text_may_hold_any_character():
    assert "P001" not in _codes("void main() { gl_Position = gl_Vertex; }\n#pragma note \udcff\n", "vertex")


@pytest.mark.parametrize("target", TARGETS)
def test_a_line_directive_keeps_the_line_numbers_of_a_desktop_source(target):
    """GLSL 1.10 §3.3: after `#line N` the next line is N + 1; from 3.30 (and
    in ES) it is N: the translation writes `#line N+1`."""
    src = "#line 10\nvoid main() { gl_FragColor = vec4(float(__LINE__ - 10) * 0.5); }\n"
    out = _linked({"a.frag": src}, target)["a.frag"]
    assert "#line 11\n" in out and "#line 10\n" not in out
    es = "#version 100\nprecision mediump float;\n#line 10\nvoid main() { gl_FragColor = vec4(float(__LINE__)); }\n"
    assert "#line 10\n" in _linked({"a.frag": es}, target)["a.frag"]
