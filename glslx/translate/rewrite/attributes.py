"""``attribute`` -> ``in`` with an explicit location, and the built-in
vertex attributes (``gl_Vertex`` ...) -> declared inputs.

GLSL 1.30 §4.3.4: "the attribute keyword is deprecated ... Vertex shader
inputs are declared with in"; GLSL 3.30 §4.3.8.1: "Vertex shader inputs can
specify the location ... layout(location = 3) in vec4 normal;".  GLSL 1.10
§7.3's built-in attributes are gone from the core profile (1.40), so each
one read becomes ``layout(location = N) in TYPE glx_<name>``.

Locations are explicit so that the interface manifest is a contract: the
built-ins take the slots of the conventional aliasing (gl_Vertex 0,
gl_Normal 2, gl_Color 3, gl_SecondaryColor 4, gl_FogCoord 5,
gl_MultiTexCoordN 8+N), user attributes the lowest free slots in declaration
order (a matN takes N slots).
"""

from __future__ import annotations

from ...ast import nodes as ast
from ...builtins.variables import lookup_variable
from ...types import MatrixType
from ..context import ProgramContext, StageContext
from ..manifest import InterfaceEntry

SLOTS: dict[str, int] = {
    "gl_Vertex": 0, "gl_Normal": 2, "gl_Color": 3, "gl_SecondaryColor": 4, "gl_FogCoord": 5,
    **{f"gl_MultiTexCoord{i}": 8 + i for i in range(8)},
}


def _slots(t) -> int:
    return t.cols if isinstance(t, MatrixType) else 1


def _attribute_declarations(stage: StageContext):
    for decl in stage.unit.declarations:
        if isinstance(decl, ast.VariableDeclaration) and "attribute" in decl.type.words:
            yield decl


def locations(stage: StageContext) -> dict[str, int]:
    """Location of every vertex input (built-in or user), by legacy name,
    over all the vertex shaders of the program: shaders of one stage that
    are linked together share their inputs (one name, one location) and no
    two inputs share a slot.  Computed once per program."""
    program = stage.program
    cached = program.plan.locations
    if cached is not None:
        return cached
    vertex_stages = [s for s in program.of("vertex")] or [stage]
    table: dict[str, int] = {}
    used: set[int] = set()
    for name, slot in SLOTS.items():
        if any(s.uses(name) for s in vertex_stages):
            table[name] = slot
            used.add(slot)
    for each in vertex_stages:
        for decl in _attribute_declarations(each):
            for declarator in decl.declarators:
                if declarator.name in table:
                    continue
                symbol = each.analysis.symbol_of.get(declarator)
                width = _slots(symbol.type) if symbol is not None else 1
                slot = 0
                while any(s in used for s in range(slot, slot + width)):
                    slot += 1
                table[declarator.name] = slot
                used.update(range(slot, slot + width))
    program.plan.locations = table
    return table


def builtin_attributes(stage: StageContext, program: ProgramContext) -> None:
    if stage.stage != "vertex":
        return
    table = locations(stage)
    for name in SLOTS:
        if name not in table:
            continue
        row = lookup_variable(name, stage.source_version, "vertex") or lookup_variable(name, _V110, "vertex")
        new = program.fresh("glx_" + name[3:])
        stage.declare(f"layout(location = {table[name]}) in {row.type} {new};", "in")
        stage.token(name, new)
        symbol = stage.builtin(name)
        for use in symbol.uses if symbol else ():
            stage.replace(use.span, new, token=name)
        stage.add_interface("input", InterfaceEntry(name=new, kind="input", type=str(row.type),
                                      location=table[name], builtin=name, legacy=row.legacy))


def attribute_to_in(stage: StageContext, program: ProgramContext) -> None:
    if stage.stage != "vertex":
        return
    table = locations(stage)
    renamed = {e.old: e.new for e in program.renamed}
    for decl in _attribute_declarations(stage):
        qualifier = next(q for q in decl.type.qualifiers if isinstance(q, ast.Qualifier) and q.word == "attribute")
        for declarator in decl.declarators:
            symbol = stage.analysis.symbol_of.get(declarator)
            stage.add_interface("input", InterfaceEntry(
                name=renamed.get(declarator.name, declarator.name), kind="input",
                type=str(symbol.type) if symbol else None,
                location=None if qualifier.span.expansion else table[declarator.name]))
        if qualifier.span.expansion is not None:
            stage.replace(qualifier.span, "in", token="attribute")
            stage.token("attribute", "in")
            continue
        if len(decl.declarators) == 1:
            stage.replace(qualifier.span, f"layout(location = {table[decl.declarators[0].name]}) in")
            continue
        # one declaration per name, so that each gets its own location
        words = " ".join("in" if w == "attribute" else w for w in decl.type.words)
        # (GL_EXT_gpu_shader4's `unsigned int` is spelled `uint` in the target)
        kind = "uint" if decl.type.specifier.name == "unsigned int" else stage.slice(decl.type.specifier.span)
        parts = []
        for declarator in decl.declarators:
            name = renamed.get(declarator.name, declarator.name)
            rest = stage.slice(declarator.span)[len(declarator.name):]
            parts.append(f"layout(location = {table[declarator.name]}) {words} {kind} {name}{rest};")
        end = decl.span.end
        if stage.text[end - 1:end] != ";":
            semicolon = stage.text.find(";", end)
            end = semicolon + 1 if semicolon >= 0 else end
        from ...source import Span
        stage.replace(Span(decl.span.start, end), " ".join(parts))


from ...version import GLSL_110 as _V110  # noqa: E402
