"""Rename user identifiers that are keywords or built-ins in the target.

GLSL 1.30 §3.6 makes ``smooth flat noperspective switch case default uint
layout ...`` keywords (``sample patch precise`` in 4.00), and GLSL 1.30 §8
adds built-in functions such as ``texture`` and ``round``; GLSL 1.30 §6.1:
"... it is an error to redeclare or overload a built-in function" from
then on.  A legacy shader may use any of these as its own names (a
``uniform sampler2D texture;``), so each such name becomes ``glx_<name>``
(with a suffix if the user already spells that), everywhere: declaration,
every use, macro bodies, and every stage of the program, so that interface
names (uniforms, varyings) still match.  Each rename goes into the
manifest's ``renamed`` list.
"""

from __future__ import annotations

import re

from ..ast import nodes as ast
from ..semantic.analysis import BUILTIN, FUNCTION, PARAMETER, STRUCT
from ..source import Span
from ..types import StructType
from .context import ProgramContext, StageContext
from .manifest import Renamed


def _name_span(stage: StageContext, span: Span, name: str, *, last: bool = True) -> Span | None:
    if span.expansion is not None:
        return None
    text = stage.slice(span)
    if text == name:
        return span
    hits = [m.start() for m in re.finditer(rf"\b{re.escape(name)}\b", text)]
    if not hits:
        return None
    at = span.start + (hits[-1] if last else hits[0])
    return Span(at, at + len(name))


def new_name(program: ProgramContext, name: str, kind: str, stage: str) -> str:
    new = program.fresh(f"glx_{name}")
    for entry in program.renamed:
        if entry.old == name:
            if stage not in entry.stages:
                entry.stages.append(stage)
            return new
    program.renamed.append(Renamed(name, new, kind, [stage]))
    return new


def rename_reserved(stage: StageContext, program: ProgramContext) -> None:
    reserved = program.target.reserved_words()
    info = stage.analysis
    structs: dict[str, str] = {}
    for symbol in info.symbols:
        if symbol.kind == BUILTIN or symbol.name not in reserved:
            continue
        kind = symbol.storage or symbol.kind
        new = new_name(program, symbol.name, kind, stage.stage)
        stage.token(symbol.name, new)
        if symbol.kind == FUNCTION:
            for function in info.functions:
                if function.symbol is symbol or function.name == symbol.name:
                    for proto in function.prototypes + ([function.definition.prototype] if function.definition else []):
                        stage.replace(proto.name_span, new)
        elif symbol.kind == STRUCT:
            spec = symbol.declaration
            span = _name_span(stage, spec.span, symbol.name, last=False) if spec is not None else None
            if span is not None:
                stage.replace(span, new)
            structs[symbol.name] = new
        elif symbol.span is not None:
            span = symbol.span if symbol.kind != PARAMETER else _name_span(stage, symbol.span, symbol.name)
            if span is not None:
                stage.replace(span, new, token=symbol.name)
        for use in symbol.uses:
            stage.replace(use.span, new, token=symbol.name)
    # struct names used as types (the checker records only constructor uses)
    if structs:
        for spec in stage.nodes(ast.TypeSpecifier):
            if spec.name in structs and spec.struct is None:
                span = _name_span(stage, spec.span, spec.name, last=False)
                if span is not None:
                    stage.replace(span, structs[spec.name])
    _rename_fields(stage, program, reserved)


def _rename_fields(stage: StageContext, program: ProgramContext, reserved: frozenset[str]) -> None:
    """Struct members named like a target keyword (``float sample;``)."""
    members: dict[tuple[str, str], str] = {}
    for spec in stage.nodes(ast.StructSpecifier):
        for member in spec.members:
            for declarator in member.declarators:
                if declarator.name in reserved:
                    new = new_name(program, declarator.name, "struct member", stage.stage)
                    members[(spec.name or "", declarator.name)] = new
                    stage.replace(declarator.name_span, new)
    if not members:
        return
    for access in stage.nodes(ast.FieldAccess):
        base_type = stage.analysis.types.get(access.base)
        if isinstance(base_type, StructType) and (base_type.name, access.field) in members:
            if access.span.expansion is None:
                end = access.span.end
                stage.replace(Span(end - len(access.field), end), members[(base_type.name, access.field)])
