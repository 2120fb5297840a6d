"""The run-time LALR driver parses exactly as lark's own parser does.

:func:`glslx.syntax.parser.parse` runs lark's tables without lark
(:mod:`glslx.syntax.lalr_runtime`); :func:`~glslx.syntax.reference.parse_reference`
runs lark's LALR parser and contextual lexer with the same AST callbacks,
postlexer policy and error recovery.  Both must give the same AST (spans
included) and the same diagnostics (codes, spans, messages) on every piglit
shader, on shaders cut at random token boundaries, and on shaders with a
token dropped or a stray token inserted.  The generated tables must match the
grammar.
"""

from __future__ import annotations

import random
import re
import sys

import pytest
from test_parser import PIGLIT, piglit_sources

from glslx.ast.nodes import Node
from glslx.resources import grammar_bytes
from glslx.source import SourceFile
from glslx.syntax import lalr_runtime
from glslx.syntax.parser import parse
from glslx.syntax.preprocess import preprocess
from glslx.syntax.reference import parse_reference
from glslx.syntax.tables_build import grammar_digest

_TOKEN = re.compile(r"\s+|//[^\n]*|/\*.*?\*/|[A-Za-z_]\w*|\d[\w.]*|\S", re.DOTALL)
_STRAYS = ("}", "{", ";", ")", "(", "]", "float", "=", ",", "@", "else", "1.0", "$")


def _same_tree(a, b) -> bool:
    """Equal node classes, field values and spans (iterative)."""
    stack = [(a, b)]
    while stack:
        x, y = stack.pop()
        if isinstance(x, Node):
            if type(x) is not type(y):
                return False
            stack.extend((getattr(x, name), getattr(y, name)) for name in type(x)._fields)
        elif isinstance(x, (list, tuple)):
            if type(x) is not type(y) or len(x) != len(y):
                return False
            stack.extend(zip(x, y))
        elif type(x) is not type(y) or x != y:
            return False
    return True


def _diagnostics(result) -> list[tuple]:
    return [(d.code, d.severity, d.span, d.message) for d in result.diagnostics]


def _check(name: str, text: str, version) -> None:
    source = SourceFile(name, text)
    pp = preprocess(source) if version is None else preprocess(source, default_version=version)
    fast = parse(pp)
    slow = parse_reference(pp)
    assert _diagnostics(fast) == _diagnostics(slow), name
    assert (fast.unit is None) == (slow.unit is None), name
    if fast.unit is not None:
        assert _same_tree(fast.unit, slow.unit), name


def _variants(text: str, rng: random.Random):
    """Cut at a token boundary, one token dropped, one stray token inserted."""
    bounds = [m.start() for m in _TOKEN.finditer(text)]
    if len(bounds) < 2:
        return
    yield text[: rng.choice(bounds)]
    i = rng.randrange(len(bounds) - 1)
    yield text[: bounds[i]] + text[bounds[i + 1] :]
    at = rng.choice(bounds)
    yield text[:at] + " " + rng.choice(_STRAYS) + " " + text[at:]


@pytest.mark.piglit
@pytest.mark.slow
@pytest.mark.parametrize("tree", ["glsl-1.10", "glsl-1.20", "glsl-es-1.00"])
def test_runtime_matches_lark_on_piglit(tree):
    if not (PIGLIT / "tests" / "spec" / tree).is_dir():
        pytest.fail("piglit is not installed (run scripts/setup, or set GLSLX_PIGLIT)")
    rng = random.Random(f"glslx-{tree}")
    count = 0
    for name, text, version in piglit_sources(tree):
        _check(name, text, version)
        if count % 4 == 0:
            for index, variant in enumerate(_variants(text, rng)):
                _check(f"{name}~{index}", variant, version)
        count += 1
    assert count > 0


_EDGE_CASES = [
    "",
    "   ",
    "void main() {",
    "void main() { float x = ; }",
    "void main() { } }",
    "}}}}",
    "{{{{",
    "void main() { x = 1 +; y = 2; }\nfloat f(",
    "float a @@ b; void main() { $ }",
    "@",
    "void main() { if (x) { } else }",
    "struct S { float x; } ; S s; void main() { S[2] a; a[0].x = 1.0; }",
    "#version 120\nuniform float class; void main() { int x = 09; float y = 1.0f; }",
    "#version 100\nprecision highp float; void main() { for (int i = 0; i < 3; i++) { break } }",
    "void main() {" + "(" * 300 + ")" * 300 + "}",
    "void main() {" + " x ) ;" * 60 + "}",
    ";" * 20 + "int",
    "int x = 1 } float",
]


@pytest.mark.parametrize("text", _EDGE_CASES)
def test_runtime_matches_lark_on_edge_cases(text):
    _check("<edge>", text, None)


def test_generated_tables_match_the_grammar():
    from glslx.syntax import _tables

    assert _tables.GRAMMAR_SHA256 == grammar_digest(grammar_bytes()), (
        "glslx/syntax/_tables.py is stale: run python -m glslx.syntax.tables_build"
    )


def test_generated_tables_are_what_lark_builds():
    from glslx.syntax import _tables
    from glslx.syntax.tables_build import build_tables

    built = build_tables()
    assert built["states"] == _tables.STATES, "run python -m glslx.syntax.tables_build"
    assert built["rules"] == _tables.RULES, "run python -m glslx.syntax.tables_build"
    assert built["lexers"] == _tables.LEXERS, "run python -m glslx.syntax.tables_build"


def test_fast_path_does_not_import_lark():
    import subprocess

    code = (
        "import sys\n"
        "from glslx.syntax.parser import parse_text\n"
        "r = parse_text('void main() { gl_FragColor = vec4(1.0); }')\n"
        "assert r.unit is not None\n"
        "print('lark' in sys.modules)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_stale_tables_fall_back_to_lark(monkeypatch):
    monkeypatch.setattr(lalr_runtime, "_generated_tables", lambda grammar: None)
    tables = lalr_runtime.load_tables()
    from glslx.syntax import _tables

    assert len(tables.actions) == len(_tables.STATES)


def test_tables_that_need_a_lexer_per_state_are_refused():
    """The runtime has one lexer: tables_build refuses a grammar whose
    contextual lexer differs between states, and the runtime refuses such
    tables if they are given anyway."""
    from glslx.syntax import _tables
    from glslx.syntax.tables_build import refuse_several_lexers

    refuse_several_lexers((0, 0, 0), 0)
    with pytest.raises(ValueError, match="lexer of their own"):
        refuse_several_lexers((0, 1, 0), 0)
    data = lalr_runtime._generated_tables(grammar_bytes())
    data["lexers"] = data["lexers"] + data["lexers"]
    data["state_lexers"] = (1,) + tuple(data["state_lexers"][1:])
    with pytest.raises(ValueError, match="different lexers"):
        lalr_runtime.Tables(data)
    assert len(set(_tables.STATE_LEXERS)) == 1


def test_one_feed_loop_parses_token_by_token():
    """ParserState.feed is the whole shift/reduce loop: tokens fed one by
    one, then the end, give the unit the parser gives."""
    from glslx.syntax.parser import _new_session
    from glslx.syntax.to_ast import AstBuilder

    pp = preprocess(SourceFile("t.frag", "void main() { float x = 1.0 + 2.0 * 3.0; gl_FragColor = vec4(x); }\n"))
    tables = lalr_runtime.load_tables()
    builder = AstBuilder()
    session = _new_session(pp)
    builder.begin(pp, session.sink)
    try:
        state = lalr_runtime.ParserState(tables, tables.bind(builder))
        results = []
        for kind, word, start, end in tables.lexer.tokens(pp.text):
            if kind in tables.ignore:
                continue
            kind = session.table.get(word, kind) if kind == "IDENTIFIER" else kind
            results.append(state.feed((kind, word, start, end)))
        assert set(results) == {lalr_runtime.SHIFTED}
        assert state.feed((lalr_runtime.END, "", 0, 0), is_end=True) == lalr_runtime.ACCEPTED
        unit = state.values[-1]
    finally:
        builder.end()
    assert _same_tree(unit, parse(pp).unit)
    assert state.feed(("SEMICOLON", ";", 0, 1)) == lalr_runtime.NO_ACTION


def test_unsigned_int_joins_alike_in_the_runtime_and_lark():
    # GL_EXT_gpu_shader4 "unsigned int": the lexer joins the two words into
    # one type word in both parsers; a lone `unsigned` stays reserved.
    head = "#version 110\n#extension GL_EXT_gpu_shader4 : enable\n"
    for body in ("uniform unsigned int w;\nvoid main() { unsigned /* c */ int u = unsigned int(1.0) + w; }\n",
                 "void main() { unsigned x = 1u; }\n", "unsigned", "void main() { unsigned\n"):
        _check("gpu4.frag", head + body, None)


def test_lexer_tokens_skip_spaces_and_name_one_character_terminals():
    """The lexer folds spaces into the next match and reads one-character
    terminals from one character set: the tokens are still lark's terminals,
    at their own offsets, with trailing spaces and a bad character kept."""
    lexer = lalr_runtime.load_tables().lexer
    tokens = [token for token in lexer.tokens("x = a[.5]; b.y @ \n ") if token[0] != "WHITESPACE"]
    assert tokens == [
        ("IDENTIFIER", "x", 0, 1), ("EQUAL", "=", 2, 3), ("IDENTIFIER", "a", 4, 5), ("LSQB", "[", 5, 6),
        ("FLOATCONSTANT", ".5", 6, 8), ("RSQB", "]", 8, 9), ("SEMICOLON", ";", 9, 10), ("IDENTIFIER", "b", 11, 12),
        ("DOT", ".", 12, 13), ("IDENTIFIER", "y", 13, 14), (lalr_runtime.BAD_CHARACTER, "@", 15, 16),
    ]
