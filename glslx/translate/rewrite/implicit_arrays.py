"""ES: an implicitly sized array gets the size its uses imply.

GLSL 1.10 §4.1.9: "If an array is indexed with an expression that is not
an integral constant expression or passed as an argument to a function,
then its size must be declared before any such uses.  It is legal to
declare an array without a size and then later re-declare the same name
as an array of the same type and specify a size"; until then the array is
as large as the largest constant index used plus one.  GLSL ES 3.00 §4.1.9
has no implicit sizing (an array without a size takes it from its
initializer, glslang: "array size required"), so ``float a[];`` indexed up
to ``a[5]`` becomes ``float a[6];``.  A redeclared built-in
(``gl_TexCoord[]``) is the varyings rewrite's.  A uniform or varying shared by several stages
takes the largest size any stage implies, so that the interfaces match.
"""

from __future__ import annotations

from ...ast import nodes as ast
from ...semantic.analysis import VARIABLE
from ...types import ArrayType
from ..context import ProgramContext, StageContext


def _unsized(stage: StageContext, symbol) -> ast.ArraySpecifier | None:
    """The ``[]`` of ``symbol``'s declaration, when it has no size and no initializer."""
    declarator = symbol.declaration
    if not isinstance(declarator, ast.Declarator) or declarator.initializer is not None:
        return None
    array = declarator.array
    if array is None:
        parent = stage.parent(declarator)
        array = parent.type.specifier.array if isinstance(parent, ast.VariableDeclaration) else None
    if array is None or (array.sizes and array.sizes[0] is not None) or array.span.expansion is not None:
        return None
    return array


def implied_size(stage: StageContext, symbol) -> int:
    """Largest constant index ``symbol`` is used with, plus one (1 when unused)."""
    top = 0
    for use in symbol.uses:
        parent = stage.parent(use.node)
        if isinstance(parent, ast.Index) and parent.base is use.node:
            index = stage.constant_int(parent.index)
            if index is not None:
                top = max(top, index + 1)
    return max(top, 1)


def _interface_sizes(program: ProgramContext) -> dict[str, int]:
    """Per uniform or varying name, the largest size any stage implies."""
    cached = program.plan.implicit_array_sizes
    if cached is not None:
        return cached
    sizes: dict[str, int] = {}
    for stage in program.stages:
        for symbol in stage.analysis.symbols:
            if symbol.kind == VARIABLE and symbol.is_global and symbol.storage in ("uniform", "varying") \
                    and isinstance(symbol.type, ArrayType):
                size = symbol.type.size or implied_size(stage, symbol)
                sizes[symbol.name] = max(sizes.get(symbol.name, 0), size)
    program.plan.implicit_array_sizes = sizes
    return sizes


def implicit_array_sizes(stage: StageContext, program: ProgramContext) -> None:
    if program.target.IMPLICIT_ARRAY_SIZES or not stage.language.IMPLICIT_ARRAY_SIZES:
        return  # ES 1.00 has no implicit sizing either
    for symbol in stage.analysis.symbols:
        if symbol.kind != VARIABLE or not isinstance(symbol.type, ArrayType) or symbol.name.startswith("gl_"):
            continue
        array = _unsized(stage, symbol)
        if array is None:
            continue
        size = symbol.type.size or implied_size(stage, symbol)
        if symbol.is_global and symbol.storage in ("uniform", "varying"):
            size = max(size, _interface_sizes(program).get(symbol.name, 0))
        stage.replace(array.span, f"[{size}]")
