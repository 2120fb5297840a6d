"""``varying`` -> ``out`` (vertex) / ``in`` (fragment).

GLSL 1.30 §4.3.4-4.3.6: "The varying keyword is deprecated"; a vertex
output is declared ``out``, the matching fragment input ``in``, and "the
names must match" as before (GLSL 1.50 §4.3.4), so declarations keep their
names and the stages stay matched.  ``centroid`` and ``invariant`` stay
where they were (``centroid varying`` -> ``centroid out``), except
``invariant`` on a fragment input in a target where "Only variables output
from a shader can be candidates for invariance.  ...  As only outputs can
be declared as invariant, an invariant output from one shader stage will
still match an input of a subsequent stage without the input being declared
as invariant" (GLSL ES 3.00 §4.6.1; GLSL 4.30 §4.6.1 says the same): there
it goes, from the declaration (``invariant varying vec3 n;`` -> ``in vec3
n;``) and as a statement (``invariant n;``), and the vertex output keeps it.
"""

from __future__ import annotations

from ...ast import nodes as ast
from ..context import ProgramContext, StageContext
from ..manifest import InterfaceEntry
from .gpu_shader4 import is_varying_out


def varying_to_in_out(stage: StageContext, program: ProgramContext) -> None:
    if stage.stage not in ("vertex", "fragment"):
        return
    word = "out" if stage.stage == "vertex" else "in"
    kind = "output" if stage.stage == "vertex" else "input"
    stage.token("varying", word)
    drop_invariant = stage.stage == "fragment" and not program.target.INVARIANT_INPUTS
    if drop_invariant:
        _drop_invariant_inputs(stage)
    renamed = {e.old: e.new for e in program.renamed}
    for decl in stage.unit.declarations:
        if not isinstance(decl, ast.VariableDeclaration) or "varying" not in decl.type.words:
            continue
        if is_varying_out(decl, stage.stage):
            continue  # a GL_EXT_gpu_shader4 fragment output: see gpu_shader4
        if any(d.name.startswith("gl_") for d in decl.declarators):
            continue  # a redeclared built-in: see builtin_varyings
        for q in decl.type.qualifiers:
            if isinstance(q, ast.Qualifier) and q.word == "varying":
                stage.replace(q.span, word, token="varying")
            elif isinstance(q, ast.Qualifier) and q.word == "invariant" and drop_invariant:
                _remove_word(stage, q.span)
        for declarator in decl.declarators:
            symbol = stage.analysis.symbol_of.get(declarator)
            stage.add_interface(kind, InterfaceEntry(name=renamed.get(declarator.name, declarator.name), kind=kind,
                                       type=str(symbol.type) if symbol else None))



_FRAGMENT_OUTPUTS = ("gl_FragColor", "gl_FragData", "gl_FragDepth")


def _drop_invariant_inputs(stage: StageContext) -> None:
    """``invariant NAME, ...;`` statements naming fragment inputs go (an
    ``invariant`` spelled by a macro too)."""
    stage.token("invariant", "")
    for decl in stage.unit.declarations:
        if not isinstance(decl, ast.QualifierDeclaration) or not decl.names:
            continue
        words = [q.word for q in decl.qualifiers if isinstance(q, ast.Qualifier)]
        if words != ["invariant"] or len(words) != len(decl.qualifiers):
            continue
        if any(n.name in _FRAGMENT_OUTPUTS for n in decl.names):
            continue
        stage.replace(decl.span, "")


def _remove_word(stage: StageContext, span) -> None:
    """Remove the qualifier at ``span`` and the blanks after it."""
    end = span.end
    text = stage.text
    if span.expansion is None:
        while end < len(text) and text[end] in " \t":
            end += 1
    stage.replace(type(span)(span.start, end) if span.expansion is None else span, "")
