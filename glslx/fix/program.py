"""Fixes that span the stages of a program: W001 (vec4-position-varying).

A rule sees one stage; this step runs after linking, where the program's
stages are known, and attaches to each W001 diagnostic an unsafe fix that
changes the varying to ``vec3`` in every stage at once:

* the declarations ``varying vec4 v;`` become ``varying vec3 v;``;
* each write ``v = p;`` becomes ``v = p.xyz / p.w;`` (the lecture's
  conversion from homogeneous form);
* only where every reader can take a vec3: each read of ``v`` in any stage
  is a swizzle of the first three components (``v.xyz``, ``v.xy``, ``v.x``);
  a read of the whole vector or of ``.w`` means no fix.

Unsafe: the meaning of the varying changes (a point, not a homogeneous
vector), and the application or other programs may share the shaders.
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..ast.visit import walk
from ..builtins.signatures import FunctionSignature
from ..diagnostics import Applicability, Edit, Fix
from .edits import editable, parents

_FOURTH = set("wqa")
_SWIZZLE = set("xyzwrgbastpq")


def _declaration(unit, declarator):
    for declaration in unit.declarations:
        if isinstance(declaration, ast.VariableDeclaration) and declarator in declaration.declarators:
            return declaration
    return None


def _symbol(front, name: str, outputs: bool):
    analysis = getattr(front, "analysis", None)
    if analysis is None or front.unit is None:
        return None
    symbols = analysis.outputs if outputs else analysis.inputs
    return next((s for s in symbols if s.name == name), None)


def _pure(front, node) -> bool:
    """No assignment, increment or user function call in ``node`` (its text may be repeated)."""
    for inner in walk(node):
        if isinstance(inner, ast.Assignment):
            return False
        if isinstance(inner, (ast.UnaryOp, ast.PostfixOp)) and inner.op in ("++", "--"):
            return False
        if isinstance(inner, ast.Call) and not isinstance(front.analysis.callee_of.get(inner), FunctionSignature):
            return False  # a user function (or an unresolved call) may have side effects
    return True


def _declaration_edit(front, symbol) -> Edit | None:
    declarator = symbol.declaration
    declaration = _declaration(front.unit, declarator) if isinstance(declarator, ast.Declarator) else None
    if declaration is None or len(declaration.declarators) != 1 or declarator.array is not None:
        return None
    specifier = declaration.type.specifier
    if specifier.array is not None or not editable(specifier) or front.source.slice(specifier.span) != "vec4":
        return None
    return Edit(specifier.span, "vec3", front.source)


def _use_edits(front, symbol) -> list[Edit] | None:
    """The edits of the writes, or None when a use cannot take a vec3."""
    parent_of = parents(front.unit)
    edits: list[Edit] = []
    for use in symbol.uses:
        node = use.node
        parent = parent_of.get(id(node))
        if use.is_write:
            if use.is_read or not (isinstance(parent, ast.Assignment) and parent.op == "=" and parent.target is node):
                return None
            value = parent.value
            if not editable(value) or not _pure(front, value):
                return None
            text = front.source.slice(value.span)
            base = text if isinstance(value, ast.Identifier) else f"({text})"
            edits.append(Edit(value.span, f"{base}.xyz / {base}.w", front.source))
        elif use.is_read:
            if not (isinstance(parent, ast.FieldAccess) and parent.base is node and set(parent.field) <= _SWIZZLE
                    and not set(parent.field) & _FOURTH):
                return None
    return edits


def vec3_varying_fix(vertex, others, name: str) -> Fix | None:
    """The unsafe fix of W001 for varying ``name`` written by ``vertex``,
    read by the ``others`` stages of its program."""
    symbol = _symbol(vertex, name, outputs=True)
    if symbol is None:
        return None
    edits = [_declaration_edit(vertex, symbol)]
    writes = _use_edits(vertex, symbol)
    if writes is None or not writes:
        return None
    edits += writes
    for front in others:
        reader = _symbol(front, name, outputs=False)
        if reader is None:
            continue
        if front.stage != "fragment":
            return None
        edits.append(_declaration_edit(front, reader))
        reads = _use_edits(front, reader)
        if reads is None or reads:
            return None  # a reader that needs the vec4, or one that writes it
    if any(edit is None for edit in edits):
        return None
    return Fix(tuple(edits), Applicability.UNSAFE, f"pass `{name}` as a vec3 (`p.xyz / p.w`) in every stage")


def attach_program_fixes(programs, reports) -> None:
    """Attach the W001 fix to the W001 diagnostics of ``reports``; each
    entry of ``programs`` is a :class:`glslx.program.Program`."""
    by_source = {}
    for program in programs:
        for front in program.shaders:
            by_source[id(front.source)] = program.shaders
    for report in reports:
        for diagnostic in report.diagnostics:
            if diagnostic.code != "W001" or diagnostic.fix is not None:
                continue
            fronts = by_source.get(id(diagnostic.source))
            if not fronts:
                continue
            vertex = next(f for f in fronts if f.source is diagnostic.source)
            if vertex.stage != "vertex":
                continue
            name = diagnostic.source.slice(diagnostic.span)
            diagnostic.fix = vec3_varying_fix(vertex, [f for f in fronts if f is not vertex], name)
