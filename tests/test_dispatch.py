"""Tree walks dispatch one way: ``glslx.ast.visit.method_for``."""

from __future__ import annotations

import re
from pathlib import Path

import glslx
from glslx.ast import nodes as ast
from glslx.ast.visit import NodeVisitor, method_for

ROOT = Path(glslx.__file__).parent

#: getattr("<prefix>" + class name) dispatch not yet moved onto method_for:
#: the interpreter's expression compiler (its package is being reworked).
NOT_YET = {"interp/compile.py"}

_NAME_DISPATCH = re.compile(r"getattr\([^,]+,\s*[\"'][A-Za-z_]*[\"']\s*\+[^,]*__name__")


class _Walker:
    def visit_Identifier(self, node):
        return "identifier"


class _Derived(_Walker):
    def visit_IntLiteral(self, node):
        return "int"


def test_method_for_finds_the_method_of_the_class_and_its_bases():
    assert method_for(_Derived, ast.Identifier, "visit_") is _Walker.visit_Identifier
    assert method_for(_Derived, ast.IntLiteral, "visit_") is _Derived.visit_IntLiteral
    assert method_for(_Walker, ast.IntLiteral, "visit_") is None


def test_node_visitor_falls_back_to_generic_visit():
    seen = []

    class Names(NodeVisitor):
        def visit_Identifier(self, node):
            seen.append(node.name)

    unit = glslx.parse("void main() { float a = 1.0; gl_FragColor = vec4(a); }", stage="fragment").unit
    Names().visit(unit)
    assert seen == ["gl_FragColor", "a"]


def test_no_walk_dispatches_by_name_outside_the_visitor():
    found = []
    for path in sorted(ROOT.rglob("*.py")):
        relative = path.relative_to(ROOT).as_posix()
        if relative == "ast/visit.py" or relative in NOT_YET:
            continue
        if _NAME_DISPATCH.search(path.read_text(encoding="utf-8")):
            found.append(relative)
    assert found == []


def test_the_not_yet_list_is_still_needed():
    for relative in NOT_YET:
        assert _NAME_DISPATCH.search((ROOT / relative).read_text(encoding="utf-8")), relative
