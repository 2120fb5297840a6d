"""ES: a uniform's initializer becomes a value the application sets.

GLSL 1.20 §4.3.5: "The link time initial value is either the value of the
variable's initializer, if present, or 0 if no initializer is present."
GLSL ES 3.00 has no uniform initializers (§4.3.5: uniforms are "initialized
... through the API"; Mesa: "cannot initialize uniform ... in GLSL ES
3.00"), so for an ES target the initializer is removed and its folded value
goes into the manifest's ``uniform_values`` (``{"stage", "name", "type",
"value"}``, the value's components flattened in GL upload order: array
elements in turn, matrices column-major), which the application uploads once
after linking -- as the GL back end does.  Desktop targets (3.30 core and
later) keep the initializer.  A struct uniform's initializer, or one that is
not a constant expression, cannot be expressed that way: M017.
"""

from __future__ import annotations

from ...ast import nodes as ast
from ...source import Span
from ...types import ArrayType, StructType
from ..context import ProgramContext, StageContext
from ..plan import UniformValue
from .global_initializers import _EQUALS


def uniform_initializers(stage: StageContext, program: ProgramContext) -> None:
    if program.target.UNIFORM_INITIALIZERS:
        return
    renamed = {e.old: e.new for e in program.renamed}
    values = program.plan.uniform_values
    for decl in stage.unit.declarations:
        if not isinstance(decl, ast.VariableDeclaration) or "uniform" not in decl.type.words:
            continue
        for declarator in decl.declarators:
            init = declarator.initializer
            if init is None:
                continue
            value = stage.analysis.constants.get(init)
            symbol = stage.analysis.symbol_of.get(declarator)
            before = declarator.array.span.end if declarator.array is not None else declarator.name_span.end
            if value is None or symbol is None or _has_struct(symbol.type) or \
                    declarator.name_span.expansion is not None or \
                    not _EQUALS.fullmatch(stage.text, before, init.span.start):
                stage.error("M017", init.span, f"uniform `{declarator.name}` has an initializer, which "
                            f"{program.target.name} does not allow, and its value cannot be passed on",
                            help="remove the initializer and set the uniform from the application")
                continue
            stage.replace(Span(before, init.span.end), "")
            name = renamed.get(declarator.name, declarator.name)
            if not any(v.name == name for v in values):
                values.append(UniformValue(stage.stage, name, str(symbol.type), _flatten(value)))


def _has_struct(t) -> bool:
    while isinstance(t, ArrayType):
        t = t.element
    return isinstance(t, StructType)


def _flatten(value) -> list:
    if isinstance(value.type, ArrayType):
        return [x for element in value.data for x in _flatten(element)]
    return [float(x) if not isinstance(x, bool) else float(x) for x in value.data]
