"""The grammar is LALR(1) without any conflict.

lark's ``strict=True`` turns every shift/reduce or reduce/reduce conflict
into an error.  No conflict is accepted: the dangling else, struct-name
types versus expressions and array types versus indexing are all resolved in
the grammar itself (see the header of grammar/glsl.lark).
"""

from __future__ import annotations

import lark
from lark.lexer import Lexer

from glslx.resources import grammar_bytes
from glslx.syntax.reference import build_parser


class _NoLexer(Lexer):
    """Stands in for the lexer so the LALR analysis runs without lexer checks."""

    def __init__(self, conf):
        pass

    def lex(self, lexer_state, parser_state):
        return iter(())


def test_lalr_table_has_no_conflicts():
    # Needs no optional dependency: strict LALR analysis with a dummy lexer.
    lark.Lark(grammar_bytes().decode("utf-8"), parser="lalr", lexer=_NoLexer, start="translation_unit", strict=True)


def test_strict_build_with_terminal_collision_checks():
    parser = build_parser(strict=True)
    assert parser.lark.options.strict


def test_lark_version_supports_strict():
    major, minor = (int(part) for part in lark.__version__.split(".")[:2])
    assert (major, minor) >= (1, 2)
