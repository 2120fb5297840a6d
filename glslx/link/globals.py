"""Globals shared by several shaders of one stage.

GLSL 1.10 §4.2 ("Scoping"): "Shared globals are global variables declared
with the same name in independently compiled units (shaders) of the same
language (vertex or fragment) that are linked together into a single
program.  Shared globals share the same namespace, and must be declared with
the same type. ... An array implicitly sized in one shader can be explicitly
sized by another shader. ... Structures must have the same name, sequence of
type names, and type definitions, and field names to be considered the same
type. ... All initializers for a shared global must have the same value, or a
link error will result."  Mesa
(and piglit ``global-initializer-*``) accepts a variable initialised in one
shader only, rejects differing constant initializers and rejects two
initializers that are not both constant expressions (piglit
``global-initializer-matched-expression``: even textually identical
non-constant expressions are an error).

Uniforms are compared program-wide in :mod:`.uniforms`.
"""

from __future__ import annotations

from ..diagnostics import Diagnostic
from ..types import ArrayType
from .program import Declared, globals_by_name
from .report import error, label
from .type_match import describe_pair, same_or_implicitly_sized

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:  # the program model imports the link checks
    from ..program import Program


def check_stage_globals(program: Program) -> list[Diagnostic]:
    found: list[Diagnostic] = []
    for stage in program.stages:
        shaders = program.shaders_of(stage)
        if len(shaders) < 2:
            continue
        for name, declarations in globals_by_name(shaders).items():
            if len({id(d.shader) for d in declarations}) < 2:
                continue
            found += _implicit_sizes(name, declarations)
            declarations = [d for d in declarations if d.symbol.storage != "uniform"]
            if len({id(d.shader) for d in declarations}) < 2:
                continue
            found += check_shared(name, declarations, type_code="L020", what="global variable")
            found += _auxiliary_qualifiers(name, declarations)
    return found


def _auxiliary_qualifiers(name: str, declarations: list[Declared]) -> list[Diagnostic]:
    """``invariant`` and ``centroid`` agree among the shaders of one stage:
    a shared global is one variable (§4.2), and 1.20 §4.3.6 makes "the type
    and presence of the invariant qualifiers" of a varying part of what must
    match (piglit ``glsl-1.20/linker/invariant-mismatched``,
    ``centroid-mismatched``: two vertex shaders, a link error)."""
    first = declarations[0]
    found: list[Diagnostic] = []
    for word, code in (("invariant", "L005"), ("centroid", "L006")):
        for other in declarations[1:]:
            if other.shader is first.shader or (word in first.qualifiers) == (word in other.qualifiers):
                continue
            here = "" if word in other.qualifiers else "not "
            there = "" if word in first.qualifiers else "not "
            found.append(error(
                code, other.shader, other.span,
                f"{_storage_words(other)} `{name}` is {here}`{word}` here but {there}`{word}` "
                f"in another {other.stage} shader",
                labels=[label(first.shader, first.span, f"{there}`{word}` here")],
                help=f"use `{word}` on every declaration of `{name}` in the stage, or on none",
            ))
            break
    return found


def _implicit_sizes(name: str, declarations: list[Declared]) -> list[Diagnostic]:
    """1.20 §4.1.9: "If an array is indexed with an expression that is not
    an integral constant expression, or if an array is passed as an argument
    to a function, then its size must be declared before any such use"; an
    array declared without a size takes the size another shader of the
    stage gives it (1.10 §4.2: "An array implicitly sized in one shader can
    be explicitly sized by another shader"), and then every constant index
    used on it must fit (piglit ``intrastage-unsized-array-mismatch``:
    ``color[3]`` in one shader, ``color[]`` indexed at 3 in another, a link
    error; indexed at 3 with ``color[4]``, success)."""
    sized = next((d for d in declarations if isinstance(d.type, ArrayType) and d.type.size is not None), None)
    if sized is None:
        return []
    found: list[Diagnostic] = []
    for other in declarations:
        if other.shader is sized.shader or not isinstance(other.type, ArrayType) or other.type.size is not None:
            continue
        used = other.shader.analysis.max_index.get(other.symbol)
        if used is None or used[0] < sized.type.size:
            continue
        index, span = used
        found.append(error(
            "L024", other.shader, span,
            f"`{name}` is indexed at {index} here, but another {sized.stage} shader declares it with "
            f"{sized.type.size} elements",
            labels=[label(sized.shader, sized.span, f"declared `{sized.type}` here"),
                    label(other.shader, other.span, "declared without a size here")],
            help=f"declare `{name}` with at least {index + 1} elements in every shader, or keep the index below "
                 f"{sized.type.size}",
        ))
    return found


def check_shared(name: str, declarations: list[Declared], *, type_code: str, what: str) -> list[Diagnostic]:
    """Type, storage and initializer agreement of one name's declarations."""
    first = declarations[0]
    found: list[Diagnostic] = []
    for other in declarations[1:]:
        if other.shader is first.shader:
            continue
        if _storage(first) != _storage(other):
            found.append(error(
                "L023", other.shader, other.span,
                f"{what} `{name}` is {_storage_words(other)} {_here(other, first)} but {_storage_words(first)} "
                f"{_there(first, other)}",
                labels=[label(first.shader, first.span, f"{_storage_words(first)} declaration")],
                help="declare the variable with the same qualifiers in every shader that shares it",
            ))
        elif not same_or_implicitly_sized(first.type, other.type):
            mine, theirs = describe_pair(other.type, first.type)
            found.append(error(
                type_code, other.shader, other.span,
                f"{what} `{name}` is {mine} {_here(other, first)} but {theirs} {_there(first, other)}",
                labels=[label(first.shader, first.span, f"{_where(first, other)} declaration ({theirs})")],
                help="shaders linked together share one variable per name: declare it with the same type everywhere",
            ))
    found += _initializers(name, declarations, what)
    return found


def _storage(declared: Declared) -> str:
    return declared.symbol.storage or ""


def _storage_words(declared: Declared) -> str:
    storage = _storage(declared)
    return f"`{storage}`" if storage else "a plain global"


def _here(declared: Declared, other: Declared) -> str:
    return f"in the {declared.stage} shader" if declared.stage != other.stage else "here"


def _there(declared: Declared, other: Declared) -> str:
    if declared.stage != other.stage:
        return f"in the {declared.stage} shader"
    return f"in another {declared.stage} shader"


def _where(declared: Declared, other: Declared) -> str:
    if declared.stage != other.stage:
        return f"{declared.stage} shader"
    return "other"


def _initializers(name: str, declarations: list[Declared], what: str) -> list[Diagnostic]:
    initialised = [d for d in declarations if getattr(d.declarator, "initializer", None) is not None]
    if len(initialised) < 2:
        return []
    first = initialised[0]
    first_value = _constant(first)
    found = []
    for other in initialised[1:]:
        if other.shader is first.shader:
            continue
        value = _constant(other)
        first_init, other_init = first.declarator.initializer, other.declarator.initializer
        if first_value is None or value is None:
            found.append(error(
                "L022", other.shader, other_init.span,
                f"{what} `{name}` is initialised in two shaders, and not both initializers are constant",
                labels=[label(first.shader, first_init.span, "other initializer")],
                help="initialise the variable in one shader only (declare it without an initializer in the others)",
            ))
        elif value != first_value:
            found.append(error(
                "L021", other.shader, other_init.span,
                f"{what} `{name}` is initialised to {_show(value)} {_here(other, first)} but to {_show(first_value)} "
                f"{_there(first, other)}",
                labels=[label(first.shader, first_init.span, f"initialised to {_show(first_value)}")],
                help="give every declaration the same initializer, or initialise it in one shader only",
            ))
    return found


def _constant(declared: Declared):
    initializer = declared.declarator.initializer
    return declared.shader.analysis.constants.get(initializer)


def _show(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)
