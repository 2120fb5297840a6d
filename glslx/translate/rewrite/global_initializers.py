"""ES: a global initialised from a non-constant expression is assigned
first thing in ``main``.

GLSL ES 3.00 §4.3: "In declarations of global variables with no storage
qualifier or with a const qualifier, any initializer must be a constant
expression."  GLSL 1.10 lets a plain global be initialised from uniforms
and other globals (``vec4 c3 = c1 + c2;``), and nothing of the shader runs
before ``main`` but those initializers, in order, so the declaration keeps
its name and type and the initializer moves, in declaration order, to an
assignment at the start of ``main``.
The moved expression is the translated one (the other rewrites' edits and
macro respellings applied), so this rewrite runs last.
"""

from __future__ import annotations

import re

from ...ast import nodes as ast
from ...diagnostics import Edit
from ...source import Span
from ...types import ArrayType
from ..context import ProgramContext, StageContext
from ..edits import apply_edits
from ..finalise import respelled

_EQUALS = re.compile(r"\s*=\s*")

#: GLSL ES 3.00 §4.3 storage qualifiers (a declaration with one keeps its initializer)
STORAGE = {"const", "attribute", "varying", "uniform", "in", "out", "inout", "buffer", "shared"}


def global_initializers(stage: StageContext, program: ProgramContext) -> None:
    if program.target.NONCONSTANT_GLOBAL_INITIALIZERS or stage.language.MODERN_ES:
        return
    renamed = {e.old: e.new for e in program.renamed}
    for decl in stage.unit.declarations:
        if not isinstance(decl, ast.VariableDeclaration) or STORAGE & set(decl.type.words):
            continue
        for declarator in decl.declarators:
            init = declarator.initializer
            if init is None or init in stage.analysis.constants:
                continue
            moved = _moved_text(stage, declarator, init)
            if moved is None:
                stage.error("M004", init.span, f"`{declarator.name}` is initialised from a non-constant "
                            f"expression, which {program.target.name} does not allow at global scope, and the "
                            "initializer cannot be moved (a macro or a directive is part of the declaration)",
                            help="assign it at the start of main by hand")
                continue
            name = renamed.get(declarator.name, declarator.name)
            start = declarator.array.span.end if declarator.array is not None else declarator.name_span.end
            _keep_size(stage, declarator)
            stage.replace(Span(start, init.span.end), "")
            stage.prologue(f"{name} = {moved};")


def _moved_text(stage: StageContext, declarator: ast.Declarator, init: ast.Expr) -> str | None:
    """The initializer as translated; its edits are taken off the stage
    (the text moves).  None when the declaration comes from a macro or an
    edit reaches out of the initializer."""
    start, end = init.span.start, init.span.end
    before = declarator.array.span.end if declarator.array is not None else declarator.name_span.end
    if declarator.name_span.expansion is not None or not _EQUALS.fullmatch(stage.text, before, start):
        return None  # the declaration (or its ``=``) comes from a macro
    if "#" in stage.text[start:end]:
        return None
    inside = [e for e in stage.edits if start <= e.span.start and e.span.end <= end]
    if any(e.span.start < end and e.span.end > start and e not in inside for e in stage.edits):
        return None
    regions = {r for r in stage.regions if start <= r[0] and r[1] <= end}
    if any(r[0] < end and r[1] > start and r not in regions for r in stage.regions):
        return None
    local = inside + [e for r in sorted(regions) for e in respelled(stage, *r)]
    stage.edits = [e for e in stage.edits if not any(e is i for i in inside)]
    stage.regions -= regions
    shifted = [Edit(Span(e.span.start - start, e.span.end - start), e.replacement) for e in local]
    return apply_edits(stage.text[start:end], shifted)


def _keep_size(stage: StageContext, declarator: ast.Declarator) -> None:
    """``float a[] = float[](u, 1.0)`` keeps the size its initializer gave."""
    array = declarator.array
    if array is None or (array.sizes and array.sizes[0] is not None):
        return
    symbol = stage.analysis.symbol_of.get(declarator)
    size = symbol.type.size if symbol is not None and isinstance(symbol.type, ArrayType) else None
    if size is not None and array.span.expansion is None:
        stage.replace(array.span, f"[{size}]")
