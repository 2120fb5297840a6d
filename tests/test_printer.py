"""Printer: identity one-liners, minimal parentheses, and deep trees."""

from __future__ import annotations

import pytest

from glslx.ast import nodes as n
from glslx.ast.compare import structurally_equal
from glslx.ast.printer import print_node, print_unit
from glslx.source import Span
from glslx.syntax.parser import parse_text


def _unit(text: str) -> n.TranslationUnit:
    result = parse_text(text)
    errors = [d for d in result.diagnostics if d.is_error]
    assert not errors, [(d.code, d.message) for d in errors]
    assert result.unit is not None
    return result.unit


def assert_identity(text: str, version: str | None = None) -> None:
    """``print(parse(text)) == text`` and ``parse(print(ast)) == ast``."""
    header = f"#version {version}\n" if version else ""
    unit = _unit(header + text)
    printed = print_unit(unit)
    assert printed == text + "\n"
    assert structurally_equal(_unit(header + printed), unit)


def assert_statement_identity(statement: str, version: str | None = None) -> None:
    body = "\n".join("    " + line for line in statement.splitlines())
    assert_identity(f"void main() {{\n{body}\n}}", version)


@pytest.mark.parametrize(
    "text",
    [
        "vec4 c = texture2D(s, uv);",
        "float a = 1.0, b[3], c;",
        "const float k = 2.0;",
        "attribute vec4 position;",
        "varying vec2 uv;",
        "uniform mat4 mvp;",
        "uniform sampler2D s;",
        "float f(in float x, out vec3 y[2], inout int z, const float w);",
        "void f(void);",
        "void f();",
        "void f(float, vec2);",
        "vec4 g(float x[3]);",
        "struct S {\n    float x;\n    vec3 y[2], z;\n};",
        "struct S {\n    float x;\n} s1, s2;",
        "struct {\n    float x;\n} anonymous;",
        "struct Outer {\n    struct Inner {\n        float v;\n    } inner;\n    float w;\n};",
        "S s;",
        "S s = S(1.0, vec2(0.0));",
        "int i = 0x1F + 017 + 42;",
        "float f = 1.5e3 + .5 + 2. + 1e-3;",
        "bool b = true && !false;",
        "float x = a ? b : c ? d : e;",
        "float x = (a ? b : c) ? d : e;",
        "int i = a - (b - c) - d;",
        "int i = (a + b) * c / (d % e);",
        "bool b = a < b == c > d;",
        "bool b = a ^^ b || c && d;",
        "bool b = (a || b) && c;",
        "int i = a << 2 >> b & c | d ^ e;",
        "int i = - -a + -(b + c) + ~c;",
        "float x = a.xyz.x + m[1][2] + v.length();",
        "float x = f(a, (b, c));",
        "vec4 v = vec4(1.0, vec3(0.0));",
        "mat2x3 m = mat2x3(1.0);",
        "void main() {\n}",
    ],
)
def test_identity_legacy(text):
    assert_identity(text)


@pytest.mark.parametrize(
    "text",
    [
        "float a[3] = float[3](1.0, 2.0, 3.0);",
        "float[3] a = float[](1.0, 2.0, 3.0);",
        "S[2] arr;",
        "S[2] arr = S[2](S(1.0), S(2.0));",
        "invariant gl_Position;",
        "invariant varying vec4 color;",
        "centroid varying vec2 uv;",
        "invariant centroid varying vec2 uv;",
        "int n = a.length();",
    ],
)
def test_identity_120(text):
    assert_identity(text, "120")


@pytest.mark.parametrize(
    "text",
    [
        "precision highp float;",
        "precision mediump int;",
        "uniform lowp vec4 color;",
        "varying mediump vec2 uv;",
        "highp float f(mediump float x);",
    ],
)
def test_identity_es100(text):
    assert_identity(text, "100")


@pytest.mark.parametrize(
    "text",
    [
        "in vec4 position;",
        "out vec4 fragColor;",
        "layout(location = 0) out vec4 fragColor;",
        "layout(std140, binding = 1) uniform Block {\n    vec4 a;\n    mat4 m[2];\n};",
        "uniform Block {\n    vec4 a;\n} inst;",
        "uniform Block {\n    vec4 a;\n} inst[2];",
        "layout(local_size_x = 8) in;",
        "flat out int id;",
        "smooth in vec3 n;",
        "noperspective out float d;",
        "uint u = 3u + 0x10U;",
        "uvec2 v = uvec2(1u);",
        "uniform sampler2DArray layers;",
        "uniform isampler2D ints;",
        "uniform usampler3D uints;",
        "uniform samplerCubeShadow shadow;",
        "sample in vec2 s;",
        "patch out vec4 p;",
        "precise out float q;",
        "float a[2][3];",
        "vec2 v = {1.0, 2.0};",
        "double d = 1.0lf;",
    ],
)
def test_identity_modern(text):
    assert_identity(text, "460")


@pytest.mark.parametrize(
    "statement",
    [
        "a = b;",
        "a += 1.0;",
        "a -= b *= c;",
        "a++;",
        "--a;",
        "i++ + ++j;",
        "a[2] = 1.0;",
        "a[i][j] = 1.0;",
        "s.x = 1.0;",
        "s.arr[1].y = 2.0;",
        "a, b, c;",
        ";",
        "discard;",
        "return;",
        "return a + b;",
        "S s;",
        "S s, t[2];",
        "vec4 v;",
        "float f = 1.0;",
        "struct S {\n    float x;\n} s;",
        "{\n    a = 1;\n}",
        "if (a)\n    b;",
        "if (a) {\n    b;\n} else {\n    c;\n}",
        "if (a)\n    b;\nelse if (c)\n    d;\nelse\n    e;",
        "if (a)\n    if (b)\n        c;\n    else\n        d;",
        "for (int i = 0; i < 10; i++) {\n    x += 1.0;\n}",
        "for (;;)\n    break;",
        "for (i = 0;;)\n    continue;",
        "for (; bool b = x;)\n    ;",
        "while (a < b)\n    a++;",
        "while (bool b = a > 0.0) {\n    a -= 1.0;\n}",
        "do {\n    a++;\n} while (a < 10);",
        "do\n    a++;\nwhile (a < 10);",
    ],
)
def test_identity_statements(statement):
    assert_statement_identity(statement)


def test_identity_switch():
    assert_statement_identity("switch (i) {\n    case 0:\n    a = 1;\n    break;\n    default:\n    a = 2;\n}", "130")


def test_identity_local_array_type_declaration():
    assert_statement_identity("S[2] arr;\nfloat[2] f;\nS[2](s, t);", "120")


def test_printer_adds_only_needed_parentheses():
    unit = _unit("float x = ((a)) + ((b * c));")
    assert print_unit(unit) == "float x = a + b * c;\n"


def test_printer_keeps_else_on_outer_if():
    # A synthesised tree: the inner `if` has no else, the outer one has.
    span = Span(0, 0)
    inner = n.IfStatement(n.Identifier("b", span), n.ExpressionStatement(n.Identifier("c", span), span), None, span)
    outer = n.IfStatement(n.Identifier("a", span), inner, n.ExpressionStatement(n.Identifier("d", span), span), span)
    text = print_node(outer)
    unit = _unit(f"void main() {{\n{text}\n}}")
    reparsed = unit.declarations[0].body.statements[0]
    assert reparsed.else_statement is not None
    assert isinstance(reparsed.then_statement, n.CompoundStatement)
    assert structurally_equal(reparsed.then_statement.statements[0], inner)


def test_printer_separates_signs():
    span = Span(0, 0)
    minus = n.UnaryOp("-", n.UnaryOp("-", n.Identifier("a", span), span), span)
    decrement = n.UnaryOp("-", n.UnaryOp("--", n.Identifier("a", span), span), span)
    assert print_node(minus) == "- -a"
    assert print_node(decrement) == "- --a"


def test_printer_literals_without_text():
    span = Span(0, 0)
    assert print_node(n.FloatLiteral(2.0, "", span)) == "2.0"
    assert print_node(n.IntLiteral(3, True, "", span)) == "3u"
    assert print_node(n.FieldAccess(n.IntLiteral(1, False, "1", span), "x", span)) == "(1).x"


def test_printer_deep_operator_chain():
    count = 20_000
    unit = _unit("float x = " + " + ".join(["a"] * count) + ";")
    printed = print_unit(unit)
    assert printed.count("+") == count - 1
    assert structurally_equal(_unit(printed), unit)


def test_printer_long_else_if_chain():
    chain = "\n".join(f"else if (a == {i}) b = {i};" for i in range(3000))
    unit = _unit(f"void main() {{ if (a == -1) b = 0; {chain} }}")
    printed = print_unit(unit)
    assert structurally_equal(_unit(printed), unit)
