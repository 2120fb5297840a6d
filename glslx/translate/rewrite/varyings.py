"""``varying`` -> ``out`` (vertex) / ``in`` (fragment).

GLSL 1.30 §4.3.4-4.3.6: "The varying keyword is deprecated"; a vertex
output is declared ``out``, the matching fragment input ``in``, and "the
names must match" as before (GLSL 1.50 §4.3.4), so declarations keep their
names and the stages stay matched.  ``centroid`` and ``invariant`` stay
where they were (``centroid varying`` -> ``centroid out``).
"""

from __future__ import annotations

from ...ast import nodes as ast
from ..context import ProgramContext, StageContext
from ..manifest import InterfaceEntry


def varying_to_in_out(stage: StageContext, program: ProgramContext) -> None:
    if stage.stage not in ("vertex", "fragment"):
        return
    word = "out" if stage.stage == "vertex" else "in"
    kind = "output" if stage.stage == "vertex" else "input"
    stage.token("varying", word)
    renamed = {e.old: e.new for e in program.renamed}
    for decl in stage.unit.declarations:
        if not isinstance(decl, ast.VariableDeclaration) or "varying" not in decl.type.words:
            continue
        if any(d.name.startswith("gl_") for d in decl.declarators):
            continue  # a redeclared built-in: see builtin_varyings
        for q in decl.type.qualifiers:
            if isinstance(q, ast.Qualifier) and q.word == "varying":
                stage.replace(q.span, word, token="varying")
        for declarator in decl.declarators:
            symbol = stage.analysis.symbol_of.get(declarator)
            stage.add_interface(kind, InterfaceEntry(name=renamed.get(declarator.name, declarator.name), kind=kind,
                                       type=str(symbol.type) if symbol else None))
