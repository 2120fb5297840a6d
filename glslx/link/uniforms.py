"""Uniforms: one variable per name across the whole program.

GLSL 1.10 §4.3.5 ("Uniform"): "If multiple shaders are linked together,
then they will share a single global uniform name space.  Hence, types of
uniforms with the same name must match across all shaders that are linked
into a single executable." (piglit ``uniform-type-mismatch``).  Structs match by name and member list, unnamed
ones by member list (piglit ``glsl-link-unnamed-types``).

GLSL ES 1.00 §4.5.3: "The same uniform declared in different shaders that
are linked together must have the same precision qualification."  The
rule applies to a uniform used in both shaders (Mesa; piglit
``glsl-mismatched-uniform-precision-unused``).  The
precision is the one written on the declaration, else the default in effect
there (ES 1.00 §4.5.3: the vertex language predeclares ``precision highp
float; precision highp int;``, the fragment language ``precision mediump
int;``; both predeclare ``lowp`` for ``sampler2D`` and ``samplerCube``).
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..diagnostics import Diagnostic
from ..types import ArrayType, MatrixType, SamplerType, ScalarKind, ScalarType, VectorType
from .globals import check_shared
from .program import Declared, globals_by_name
from .report import error, label

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:  # the program model imports the link checks
    from typing import Optional

    from ..program import Program

PRECISIONS = ("lowp", "mediump", "highp")
DEFAULT_PRECISION = {
    "vertex": {"float": "highp", "int": "highp", "sampler2D": "lowp", "samplerCube": "lowp"},
    "fragment": {"int": "mediump", "sampler2D": "lowp", "samplerCube": "lowp"},
}


def check_uniforms(program: Program) -> list[Diagnostic]:
    shaders = [s for stage in program.stages for s in program.shaders_of(stage)]
    found: list[Diagnostic] = []
    for name, declarations in globals_by_name(shaders, "uniform").items():
        if len({id(d.shader) for d in declarations}) < 2:
            continue
        found += check_shared(name, declarations, type_code="L010", what="uniform")
        if program.is_es:
            found += _precisions(name, declarations)
    return found


def _precisions(name: str, declarations: list[Declared]) -> list[Diagnostic]:
    """L011 between declarations that are both used: the rule is about one
    uniform the program reads at two precisions, and Mesa (piglit
    ``glsl-mismatched-uniform-precision-unused`` / ``-used``) applies it
    only when the uniform is active in both shaders; a declaration no code
    reads does not reach the program."""
    declarations = [d for d in declarations if d.symbol.uses]
    if len({id(d.shader) for d in declarations}) < 2:
        return []
    first = declarations[0]
    first_precision = precision_of(first)
    found = []
    for other in declarations[1:]:
        precision = precision_of(other)
        if first_precision is None or precision is None or precision == first_precision:
            continue
        found.append(error(
            "L011", other.shader, other.span,
            f"uniform `{name}` is {precision} in the {other.stage} shader but {first_precision} "
            f"in the {first.stage} shader",
            labels=[label(first.shader, first.span, f"{first.stage} declaration ({first_precision})")],
            help=f"write the same precision on both declarations, e.g. `uniform {first_precision} ...`",
        ))
    return found


def precision_of(declared: Declared) -> Optional[str]:
    """The precision of a declaration: written, else the default in effect."""
    for word in declared.qualifiers:
        if word in PRECISIONS:
            return word
    base = _precision_type(declared.type)
    if base is None:
        return None
    precision = DEFAULT_PRECISION.get(declared.stage, {}).get(base)
    start = declared.span.start
    for declaration in declared.shader.unit.declarations:
        if declaration.span.start >= start:
            break
        if isinstance(declaration, ast.PrecisionDeclaration) and declaration.type.name == base:
            precision = declaration.precision
    return precision


def _precision_type(t) -> Optional[str]:
    """Which default precision applies to ``t``: ``float``, ``int``, a sampler name, or None."""
    while isinstance(t, ArrayType):
        t = t.element
    if isinstance(t, (ScalarType, VectorType, MatrixType)):
        kind = getattr(t, "kind", None)
        if kind is ScalarKind.FLOAT:
            return "float"
        if kind is ScalarKind.INT:
            return "int"
        return None
    if isinstance(t, SamplerType):
        return str(t)
    return None
