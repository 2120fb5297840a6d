"""Parser: constructs, struct-name types, version keywords, spans, errors,
limits, and round trips over piglit.

Piglit is found through ``GLSLX_PIGLIT`` (default: the Debian install path);
those tests skip when it is absent.
"""

from __future__ import annotations

import random
import re
import time
from pathlib import Path

import pytest

from glslx.ast import nodes as n
from glslx.ast.compare import dump, structurally_equal
from glslx.ast.printer import print_unit
from glslx.ast.visit import NodeVisitor, iter_children, walk
from glslx.piglit import piglit_root
from glslx.source import SourceFile
from glslx.syntax import parser as parser_module
from glslx.syntax.parser import CODES, MAX_NESTING, parse, parse_text
from glslx.syntax.preprocess import preprocess
from glslx.version import Version

PIGLIT = piglit_root() or Path("piglit-not-installed")


def _parse(text: str):
    return parse_text(text)


def _errors(result):
    return [d for d in result.diagnostics if d.is_error]


def _ok(text: str) -> n.TranslationUnit:
    result = _parse(text)
    assert not _errors(result), [(d.code, d.message) for d in result.diagnostics]
    assert result.unit is not None
    return result.unit


def _main_statements(text: str, version: str = "") -> list[n.Stmt]:
    header = f"#version {version}\n" if version else ""
    unit = _ok(f"{header}void main() {{ {text} }}")
    return unit.declarations[0].body.statements


def _codes(text: str) -> list[str]:
    return [d.code for d in _parse(text).diagnostics]


# -- constructs -----------------------------------------------------------------


def test_translation_unit_of_each_declaration_kind():
    unit = _ok("#version 120\nuniform float u; void f(); void f() {} struct S { float x; }; invariant gl_Position;")
    kinds = [type(d) for d in unit.declarations]
    assert kinds == [n.VariableDeclaration, n.FunctionPrototype, n.FunctionDefinition, n.VariableDeclaration, n.QualifierDeclaration]


def test_empty_source():
    assert _ok("").declarations == []


def test_declaration_init_list():
    (declaration,) = _ok("float a = 1.0, b[3], c;").declarations
    assert [d.name for d in declaration.declarators] == ["a", "b", "c"]
    assert isinstance(declaration.declarators[0].initializer, n.FloatLiteral)
    assert declaration.declarators[1].array.sizes[0].value == 3


def test_qualifier_words_in_order():
    (declaration,) = _ok("#version 120\ninvariant centroid varying vec2 uv;").declarations
    assert declaration.type.words == ("invariant", "centroid", "varying")


def test_layout_items():
    (declaration,) = _ok("#version 330\nlayout(location = 2, std140) out vec4 c;").declarations
    items = declaration.type.layout_items
    assert [(i.name, i.value.value if i.value else None) for i in items] == [("location", 2), ("std140", None)]


def test_void_parameter_list_and_unnamed_parameters():
    f, g = _ok("void f(void); vec4 g(float, out vec3 v[2]);").declarations
    assert f.void_parameters and f.parameters == []
    assert g.parameters[0].name is None
    assert g.parameters[1].array.sizes[0].value == 2
    assert g.parameters[1].type.words == ("out",)


def test_struct_as_return_type_and_nested_struct():
    unit = _ok("struct S { struct T { float v; } t; } s; S make() { return S(T(1.0)); }")
    struct = unit.declarations[0].type.specifier.struct
    assert struct.members[0].type.specifier.struct.name == "T"
    assert unit.declarations[1].prototype.return_type.specifier.name == "S"


def test_struct_name_type_versus_expression():
    statements = _main_statements("S s; S t[2]; s.x = 1.0; a[2] = 1.0; S(1.0); a[1][2];", "120")
    assert isinstance(statements[0], n.DeclarationStatement)
    assert statements[0].declaration.type.specifier.name == "S"
    assert statements[1].declaration.declarators[0].array is not None
    assert isinstance(statements[2].expression.target, n.FieldAccess)
    assert isinstance(statements[3].expression.target, n.Index)
    call = statements[4].expression
    assert isinstance(call, n.Call) and call.callee.name == "S"
    nested = statements[5].expression
    assert isinstance(nested, n.Index) and isinstance(nested.base, n.Index)


def test_array_types_and_constructors_120():
    statements = _main_statements("S[2] a; float[3] b = float[3](1.0, 2.0, 3.0); S[2](x, y); float[](1.0);", "120")
    assert statements[0].declaration.type.specifier.array.sizes[0].value == 2
    constructor = statements[1].declaration.declarators[0].initializer
    assert isinstance(constructor, n.Constructor) and constructor.type.array.sizes[0].value == 3
    assert isinstance(statements[2].expression, n.Constructor)
    assert statements[3].expression.type.array.sizes == [None]


def test_bare_struct_name_statement_is_expression():
    (statement,) = _main_statements("S;")
    assert isinstance(statement, n.ExpressionStatement)


def test_length_method():
    (statement,) = _main_statements("int n = a.length();", "120")
    value = statement.declaration.declarators[0].initializer
    assert isinstance(value, n.MethodCall) and value.method == "length" and value.arguments == []


def test_precedence_and_associativity():
    (statement,) = _main_statements("x = a + b * c - d;")
    value = statement.expression.value
    assert value.op == "-" and value.left.op == "+" and value.left.right.op == "*"
    (statement,) = _main_statements("x = a || b ^^ c && d | e ^ f & g == h < i << j + k * l;")
    ops = []
    node = statement.expression.value
    while isinstance(node, n.BinaryOp):
        ops.append(node.op)
        node = node.right
    assert ops == ["||", "^^", "&&", "|", "^", "&", "==", "<", "<<", "+", "*"]


def test_assignment_and_conditional_are_right_associative():
    (statement,) = _main_statements("a = b += c ? d : e ? f : g;")
    assignment = statement.expression
    assert assignment.op == "=" and assignment.value.op == "+="
    conditional = assignment.value.value
    assert isinstance(conditional.if_false, n.Conditional)


def test_comma_operator_flat_and_parenthesized():
    (first, second) = _main_statements("a, b, c; (a, b), c;")
    assert len(first.expression.expressions) == 3
    assert isinstance(second.expression.expressions[0], n.Sequence)


def test_literals():
    (statement,) = _main_statements("x = 0x1F + 017 + 9 + 1.5e2 + .5 + 2. + 1e3;")
    values = [node.value for node in walk(statement) if isinstance(node, (n.IntLiteral, n.FloatLiteral))]
    assert values == [31, 15, 9, 150.0, 0.5, 2.0, 1000.0]
    (statement,) = _main_statements("x = 3u + 2.0f + 1.0lf;", "400")
    literals = [node for node in walk(statement) if isinstance(node, (n.IntLiteral, n.FloatLiteral))]
    assert literals[0].unsigned and literals[1].value == 2.0 and literals[2].text == "1.0lf"
    (statement,) = _main_statements("b = true || false;")
    assert [node.value for node in walk(statement) if isinstance(node, n.BoolLiteral)] == [True, False]


def test_statements():
    statements = _main_statements(
        "if (a) b; else c; for (int i = 0; i < 3; i++) {} for (;;) break; while (x) continue;"
        " do x++; while (x < 3); return; discard; ; {}"
    )
    kinds = [type(s) for s in statements]
    assert kinds == [
        n.IfStatement, n.ForStatement, n.ForStatement, n.WhileStatement, n.DoWhileStatement,
        n.ReturnStatement, n.DiscardStatement, n.EmptyStatement, n.CompoundStatement,
    ]
    assert isinstance(statements[1].init, n.DeclarationStatement)
    assert isinstance(statements[2].init, n.EmptyStatement) and statements[2].condition is None


def test_condition_declarations():
    for_statement, while_statement = _main_statements("for (; bool b = x;) ; while (S s = t) ;")
    assert isinstance(for_statement.condition, n.ConditionDeclaration)
    assert while_statement.condition.type.specifier.name == "S"


def test_dangling_else_binds_to_inner_if():
    (statement,) = _main_statements("if (a) if (b) c; else d;")
    assert statement.else_statement is None
    assert statement.then_statement.else_statement is not None


def test_switch():
    (statement,) = _main_statements("switch (i) { case 0: a = 1; break; default: a = 2; }", "130")
    labels = [s for s in statement.statements if isinstance(s, n.CaseLabel)]
    assert labels[0].value.value == 0 and labels[1].value is None


def test_interface_blocks():
    unit = _ok("#version 150\nuniform Block { vec4 a; } inst[2]; out Data { vec2 uv; };")
    block, anonymous = unit.declarations
    assert isinstance(block, n.InterfaceBlock) and block.instance == "inst" and block.array.sizes[0].value == 2
    assert anonymous.instance is None and anonymous.members[0].declarators[0].name == "uv"


def test_standalone_layout_and_qualifier_declarations():
    unit = _ok("#version 430\nlayout(local_size_x = 8) in; precise x, y;")
    layout, precise = unit.declarations
    assert isinstance(layout, n.QualifierDeclaration) and layout.names == []
    assert [name.name for name in precise.names] == ["x", "y"]


def test_no_lark_trees_leak():
    unit = _ok(
        "#version 460\nlayout(std140) uniform B { float x; } b; struct S { float a[2]; };"
        "void main() { S s[2]; float x = s[0].a[1] + float[2](1.0, 2.0)[0]; switch (1) { default: break; } }"
    )
    for node in walk(unit):
        assert isinstance(node, n.Node)
        for child in iter_children(node):
            assert isinstance(child, n.Node)


# -- version-dependent words --------------------------------------------------------


def test_later_keywords_are_identifiers_in_110():
    statements = _main_statements("float uint = 1.0; float flat, smooth, layout, sample, patch, case, texture;")
    names = [d.name for s in statements for d in s.declaration.declarators]
    assert names == ["uint", "flat", "smooth", "layout", "sample", "patch", "case", "texture"]


def test_invariant_and_centroid_are_identifiers_in_110():
    _ok("float invariant; float centroid;")


@pytest.mark.parametrize("word", ["class", "switch", "default", "double", "sampler3DRect", "goto", "union"])
def test_reserved_words_in_110(word):
    result = _parse(f"float {word};")
    assert "S003" in [d.code for d in result.diagnostics]


@pytest.mark.parametrize("word", ["lowp", "mediump", "highp", "precision"])
def test_precision_words_reserved_in_120(word):
    assert "S003" in _codes(f"#version 120\nfloat {word};")
    _ok(f"float {word};")  # 1.10 does not reserve them


def test_es100_keywords_and_reserved_words():
    _ok("#version 100\nprecision highp float; invariant varying lowp vec4 c;")
    assert "S003" in _codes("#version 100\nfloat flat;")
    assert "S003" in _codes("#version 100\nuniform sampler3D s;")
    _ok("#version 100\n#extension GL_OES_texture_3D : enable\nuniform sampler3D s;")


def test_modern_keywords():
    _ok("#version 130\nin vec4 p; flat out int i; uint u; void main() { switch (i) { default: break; } }")
    assert "S001" in _codes("#version 130\nfloat switch;")


def test_suffix_versions():
    assert "S004" in _codes("uint x = 1u;")
    assert "S004" in _codes("#version 100\nfloat x = 1.0f;")
    assert "S004" in _codes("#version 330\ndouble x = 1.0lf;")
    result = _parse("float x = 1.0f;")  # 1.10: drivers accept it; a warning
    assert [(d.code, d.is_error) for d in result.diagnostics] == [("S004", False)]
    _ok("#version 120\nfloat x = 1.0f;")


def test_invalid_octal():
    assert "S005" in _codes("int x = 09;")


# -- spans ---------------------------------------------------------------------------


def _span_text(source: str, node: n.Node) -> str:
    return source[node.span.start : node.span.end]


def test_spans_slice_original_text():
    source = "uniform vec4 c;\nvoid main() {\n    gl_FragColor = (c + vec4(1.0)) * 2.0;\n}\n"
    unit = _ok(source)
    declaration, function = unit.declarations
    assert _span_text(source, declaration) == "uniform vec4 c;"
    assert _span_text(source, declaration.declarators[0]) == "c"
    statement = function.body.statements[0]
    assert _span_text(source, statement) == "gl_FragColor = (c + vec4(1.0)) * 2.0;"
    product = statement.expression.value
    assert _span_text(source, product) == "(c + vec4(1.0)) * 2.0"
    assert _span_text(source, product.left) == "(c + vec4(1.0))"
    assert _span_text(source, product.left.right) == "vec4(1.0)"
    assert _span_text(source, function.prototype) == "void main()"
    assert _span_text(source, function.body).startswith("{") and _span_text(source, function.body).endswith("}")


def test_spans_through_comments_and_line_continuation():
    source = "float a /* note */ = 1.0 +\n  // comment\n  2.0;\nfloat lo\\\nngish = 3.0;\n"
    unit = _ok(source)
    first, second = unit.declarations
    assert _span_text(source, first.declarators[0].initializer) == "1.0 +\n  // comment\n  2.0"
    assert _span_text(source, first) == "float a /* note */ = 1.0 +\n  // comment\n  2.0;"
    assert second.declarators[0].name == "longish"
    assert _span_text(source, second.declarators[0].initializer) == "3.0"


def test_spans_of_macro_expansions():
    source = "#define ONE 1.0\nfloat a = ONE + 2.0;\n"
    unit = _ok(source)
    (declaration,) = unit.declarations
    value = declaration.declarators[0].initializer
    assert _span_text(source, value.left) == "ONE"
    assert value.left.span.expansion is not None
    assert _span_text(source, value) == "ONE + 2.0"


# -- errors and recovery ---------------------------------------------------------------


def test_syntax_error_names_token_and_expectations():
    result = _parse("float a = ;\n")
    (error,) = _errors(result)
    assert error.code == "S001"
    assert "`;`" in error.message and "expected" in error.message and "expression" in error.message
    assert result.unit is not None


def test_several_errors_are_reported():
    source = "float a = ;\nvoid main() {\n    b = * 2;\n    c = 1 +;\n    d = 2;\n}\nfloat e = );\nfloat f;\n"
    result = _parse(source)
    errors = _errors(result)
    assert len(errors) == 4
    lines = [source.count("\n", 0, e.span.start) + 1 for e in errors]
    assert lines == [1, 3, 4, 7]
    names = [d.declarators[0].name for d in result.unit.declarations if isinstance(d, n.VariableDeclaration)]
    assert "f" in names


def test_unexpected_end_of_input():
    result = _parse("void main() {")
    (error,) = _errors(result)
    assert error.code == "S001" and "end of input" in error.message


def test_invalid_characters_are_one_error():
    # The preprocessor reports (and drops) such characters; unpreprocessed text reaches the lexer.
    result = parse(parser_module.verbatim(SourceFile("<string>", "float a = 1.0 @@@ ;")))
    assert [d.code for d in _errors(result)][:1] == ["S002"]
    assert "@@@" in _errors(result)[0].message


def test_error_count_is_bounded():
    result = _parse("float a = ;\n" * 500)
    codes = [d.code for d in result.diagnostics]
    assert codes.count("S001") == parser_module.MAX_SYNTAX_ERRORS
    assert codes[-1] == "S006"
    assert result.unit is None


@pytest.mark.parametrize("seed", range(30))
def test_never_raises_on_garbage(seed):
    rng = random.Random(seed)
    alphabet = list("(){}[];,.=+-*/<>!?:&|^~#@$\\\"' \n\t0123456789xfeu") + [
        "float ", "struct ", "if ", "else ", "void ", "main", "uniform ", "S ", "layout", "switch",
    ]
    text = "".join(rng.choice(alphabet) for _ in range(rng.randint(1, 400)))
    result = parse_text(text)
    assert isinstance(result.diagnostics, list)


def test_all_codes_are_registered_names():
    for code, (name, summary) in CODES.items():
        assert re.fullmatch(r"S0\d\d", code)
        assert re.fullmatch(r"[a-z]+(-[a-z0-9]+)*", name) and summary


# -- limits -------------------------------------------------------------------------


def test_deep_parentheses_give_one_diagnostic_fast():
    text = "float a = " + "(" * 100_000 + "1.0" + ")" * 100_000 + ";"
    result = _parse(text)
    assert [d.code for d in result.diagnostics] == ["X004"]
    assert result.unit is None


def test_deepest_allowed_nesting_parses_prints_and_compares():
    depth = MAX_NESTING - 2  # `main() {` takes the other two levels... one each
    text = "void main() { x = " + "f(" * depth + "1.0" + ")" * depth + "; }"
    unit = _ok(text)
    printed = print_unit(unit)
    assert structurally_equal(_ok(printed), unit)
    assert dump(unit).count("Call") == depth
    assert sum(1 for _ in walk(unit)) > depth


def test_nesting_limit_is_exact():
    inside = MAX_NESTING - 1  # the body's `{` is one level
    ok = "void main() { x = " + "(" * inside + "1" + ")" * inside + "; }"
    _ok(ok)
    too_deep = "void main() { x = " + "(" * (inside + 1) + "1" + ")" * (inside + 1) + "; }"
    assert "X004" in _codes(too_deep)


def test_token_limit(monkeypatch):
    monkeypatch.setattr(parser_module, "MAX_TOKENS", 100)
    result = _parse("float a = 1.0;\n" * 50)
    assert [d.code for d in result.diagnostics] == ["X006"]
    assert result.unit is None


# -- visitors and compare ---------------------------------------------------------------


def test_visitor_dispatch_and_dump():
    unit = _ok("void main() { a = b + 1; }")

    class Names(NodeVisitor):
        def __init__(self):
            super().__init__()
            self.names = []

        def visit_Identifier(self, node):
            self.names.append(node.name)

    visitor = Names()
    visitor.visit(unit)
    assert visitor.names == ["a", "b"]
    text = dump(unit.declarations[0].body)
    assert "BinaryOp op='+'" in text and "span" not in text


def test_structurally_equal_ignores_spans_only():
    a = _ok("float x = a + 1.0;")
    b = _ok("float   x =   a+1.0 ;")
    c = _ok("float x = a - 1.0;")
    assert structurally_equal(a, b)
    assert not structurally_equal(a, c)


# -- piglit ---------------------------------------------------------------------------

_SHADER_SECTIONS = ("[vertex shader]", "[fragment shader]", "[geometry shader]")
_PIGLIT_TREES = {"glsl-1.10": Version(110), "glsl-1.20": Version(120), "glsl-es-1.00": Version(100, "es")}


def _required_version(text: str, default: Version) -> Version:
    match = re.search(r"^GLSL\s+(ES\s+)?>=\s*(\d+)\.(\d+)", text, re.MULTILINE)
    if not match:
        return default
    number = int(match.group(2)) * 100 + int(match.group(3))
    return Version(number, "es") if match.group(1) else Version(number)


def piglit_sources(tree: str):
    """(name, text, default version) of every shader piglit expects to compile."""
    default = _PIGLIT_TREES[tree]
    for root in (PIGLIT / "tests" / "spec" / tree, PIGLIT / "generated_tests" / "spec" / tree):
        if not root.is_dir():
            continue
        for path in sorted(root.rglob("*")):
            if path.suffix in (".vert", ".frag", ".geom"):
                text = path.read_text(errors="surrogateescape")
                match = re.search(r"expect_result:\s*(\w+)", text)
                if match and match.group(1) == "pass":
                    yield str(path), text, default
            elif path.suffix == ".shader_test":
                text = path.read_text(errors="surrogateescape")
                version = _required_version(text, default)
                section, lines, index = None, [], 0
                for line in text.splitlines(keepends=True) + ["[end]\n"]:
                    if line.startswith("["):
                        if section is not None:
                            yield f"{path}#{index}", "".join(lines), version
                            index += 1
                        section = line.strip() if line.strip() in _SHADER_SECTIONS else None
                        lines = []
                    elif section is not None:
                        lines.append(line)


def _round_trip_failures(tree: str) -> tuple[list[str], int, int, float]:
    failures: list[str] = []
    count = lines = 0
    elapsed = 0.0
    for name, text, version in piglit_sources(tree):
        pp = preprocess(SourceFile(name, text), default_version=version)
        if any(d.is_error for d in pp.diagnostics):
            continue  # the preprocessor's business (see test_preprocess_piglit)
        count += 1
        lines += text.count("\n") + 1
        start = time.perf_counter()
        result = parse(pp)
        elapsed += time.perf_counter() - start
        errors = [d for d in result.diagnostics if d.is_error]
        if errors or result.unit is None:
            failures.append(f"{name}: {[(d.code, d.message) for d in errors[:2]]}")
            continue
        printed = print_unit(result.unit)
        again = preprocess(SourceFile(name, printed), default_version=pp.version)
        again.version = pp.version
        again.extensions = pp.extensions
        reparsed = parse(again)
        if reparsed.unit is None or any(d.is_error for d in reparsed.diagnostics) or not structurally_equal(result.unit, reparsed.unit):
            failures.append(f"{name}: round trip differs")
    return failures, count, lines, elapsed


@pytest.mark.piglit
@pytest.mark.slow
@pytest.mark.parametrize("tree", ["glsl-1.10", "glsl-1.20", "glsl-es-1.00"])
def test_piglit_parses_and_round_trips(tree):
    if not (PIGLIT / "tests" / "spec" / tree).is_dir():
        pytest.fail("piglit is not installed (run scripts/setup, or set GLSLX_PIGLIT)")
    failures, count, lines, elapsed = _round_trip_failures(tree)
    assert count > 0
    print(f"{tree}: {count} shaders, {lines} lines, {lines / max(elapsed, 1e-9):.0f} lines/s")
    assert failures == []
