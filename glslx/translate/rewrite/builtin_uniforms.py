"""Built-in uniform state -> explicit uniforms, only what the program uses.

GLSL 1.10 §7.5 lists the uniform state (matrices, ``gl_LightSource[]``,
materials, fog, clip planes, texture-generation planes ...); GLSL 1.30 §7.5
deprecates all of it but gl_DepthRange, and 1.40 removes it from the core
profile.  Each piece the program reads becomes a uniform the application
now sets (the manifest names the GL state it stands for):

* a matrix or other non-struct value: ``uniform mat4 glx_ModelViewMatrix``;
  an array (``gl_TextureMatrix[]``, ``gl_ClipPlane[]``) keeps its shape,
  sized by the highest constant index used (the legacy size when indexed
  dynamically);
* a struct (``gl_LightSource[0].diffuse``, ``gl_FrontMaterial.shininess``)
  indexed by constants and read field by field: one uniform per field read,
  ``glx_LightSource0_diffuse``;
* otherwise (a dynamic index, the whole struct passed on, a use inside a
  macro, the struct type named): a struct ``glx_LightSourceParameters``
  with the fields the program reads, and ``glx_LightSource[gl_MaxLights]``.
  The choice is made for the whole program so the stages agree.

gl_DepthRange is core (GLSL 1.40 §7.5) and stays.  The removed constants
(``gl_MaxLights gl_MaxClipPlanes gl_MaxTextureUnits gl_MaxTextureCoords
gl_MaxVaryingFloats``, compatibility only from 1.40) become ``const int``.
"""

from __future__ import annotations

from ...ast import nodes as ast
from ...builtins.constants import constant_value
from ...builtins.variables import STRUCT_FIELD_STATE, STRUCTS, lookup_variable, variable_rows
from ...types import StructType
from ...version import Version
from ..context import ProgramContext, StageContext
from ..manifest import InterfaceEntry
from ..plan import StructPlan

KEEP = {"gl_DepthRange"}


def _row(stage: StageContext, name: str):
    return lookup_variable(name, stage.source_version, stage.stage) or next(
        (r for r in variable_rows(name) if r.storage == "uniform"), None)


def _legacy_size(row) -> int:
    t = row.type_in(Version(130)) if row.type_in(Version(130)).size else row.type
    return t.size or 8


def _flat_use(stage: StageContext, use, is_array: bool):
    """(index, field, node to replace) for ``X[const].field`` / ``X.field``, else None."""
    node = use.node
    parent = stage.parent(node)
    index = None
    if is_array:
        if not (isinstance(parent, ast.Index) and parent.base is node and parent.span.expansion is None):
            return None
        index = stage.constant_int(parent.index)
        if index is None:
            return None
        node, parent = parent, stage.parent(parent)
    if isinstance(parent, ast.FieldAccess) and parent.base is node and parent.span.expansion is None:
        return index, parent.field, parent
    return None


def _struct_plan(program: ProgramContext) -> StructPlan:
    """Per built-in struct uniform: ``flat`` or ``struct``; per struct type:
    the fields read (all of them when the type is named or passed whole)."""
    if program.plan.structs is not None:
        return program.plan.structs
    modes: dict[str, str] = {}
    fields: dict[str, set[str]] = {}
    for stage in program.stages:
        named = {s.name for s in stage.nodes(ast.TypeSpecifier) if s.name in STRUCTS}
        for tname in named:
            fields.setdefault(tname, set()).update(f.name for f in STRUCTS[tname].fields)
        for symbol in stage.analysis.builtin_symbols:
            row = symbol.row
            if not symbol.uses or getattr(row, "storage", None) != "uniform" or symbol.name in KEEP:
                continue
            elem = row.element_type
            if not isinstance(elem, StructType):
                continue
            for use in symbol.uses:
                flat = _flat_use(stage, use, row.is_array)
                if flat is None:
                    modes[symbol.name] = "struct"
                    parent = stage.parent(use.node)
                    if isinstance(parent, ast.Index):
                        parent = stage.parent(parent)
                    if isinstance(parent, ast.FieldAccess):
                        fields.setdefault(elem.name, set()).add(parent.field)
                    else:
                        fields.setdefault(elem.name, set()).update(f.name for f in elem.fields)
                else:
                    modes.setdefault(symbol.name, "flat")
                    fields.setdefault(elem.name, set()).add(flat[1])
            if elem.name in named:
                modes[symbol.name] = "struct"
    plan = StructPlan(modes, fields)
    program.plan.structs = plan
    return plan


def _state(row, field: str | None, index: int | None, elem_name: str | None) -> str:
    base = row.legacy
    if field is not None and elem_name is not None:
        text = STRUCT_FIELD_STATE.get((elem_name, field), field)
        if "Back" in row.name:
            text = "back " + text
        elif "Front" in row.name:
            text = "front " + text
        base = text
    if index is not None:
        base = base.replace(" i ", f" {index} ").replace(" i)", f" {index})")
        if base.endswith(" i"):
            base = base[:-2] + f" {index}"
    return base


def builtin_uniforms(stage: StageContext, program: ProgramContext) -> None:
    plan = _struct_plan(program)
    prec = stage.precision()
    names = [s.name for s in stage.analysis.builtin_symbols if s.uses]
    names += sorted(n for n in stage.wanted if n not in names)
    for name in names:
        row = _row(stage, name)
        if row is None or row.storage != "uniform" or name in KEEP or not name.startswith("gl_"):
            continue
        if lookup_variable(name, program.target.version, stage.stage) is not None:
            continue  # still built in
        symbol = stage.builtin(name)
        uses = symbol.uses if symbol else []
        elem = row.element_type
        base = program.fresh("glx_" + name[3:])
        if isinstance(elem, StructType):
            if plan.modes.get(name) == "flat":
                for use in uses:
                    index, field, node = _flat_use(stage, use, row.is_array)
                    new = program.fresh(f"{base}{'' if index is None else index}_{field}")
                    ftype = elem.field_type(field)
                    stage.declare(f"uniform {prec}{ftype} {new};")
                    stage.replace(node.span, new)
                    stage.add_interface("uniform", InterfaceEntry(name=new, kind="uniform", type=str(ftype),
                                                    builtin=f"{name}{'' if index is None else f'[{index}]'}.{field}",
                                                    legacy=_state(row, field, index, elem.name)))
                continue
            tname = program.fresh("glx_" + elem.name[3:])
            chosen = plan.fields.get(elem.name) or {f.name for f in elem.fields}
            members = "".join(f"    {prec}{f.type} {f.name};\n" for f in elem.fields if f.name in chosen)
            stage.declare(f"struct {tname}\n{{\n{members}}};", "struct")
            dims = f"[{_legacy_size(row)}]" if row.is_array else ""
            stage.declare(f"uniform {tname} {base}{dims};")
            for f in elem.fields:
                if f.name in chosen:
                    stage.add_interface("uniform", InterfaceEntry(
                        name=f"{base}{'[i]' if dims else ''}.{f.name}", kind="uniform", type=str(f.type),
                        builtin=f"{name}{'[i]' if dims else ''}.{f.name}",
                        legacy=_state(row, f.name, None, elem.name)))
            _rename(stage, name, base, uses)
            continue
        if row.is_array:
            size = _array_size(stage, row, uses, program)
            stage.declare(f"uniform {prec}{elem} {base}[{size}];")
            stage.add_interface("uniform", InterfaceEntry(name=base, kind="uniform", type=f"{elem}[{size}]",
                                            builtin=name, legacy=row.legacy))
        else:
            stage.declare(f"uniform {prec}{elem} {base};")
            stage.add_interface("uniform", InterfaceEntry(name=base, kind="uniform", type=str(elem),
                                            builtin=name, legacy=row.legacy))
        _rename(stage, name, base, uses)
    # struct type names spelled by the user (``gl_LightSourceParameters l``)
    for spec in stage.nodes(ast.TypeSpecifier):
        if spec.name in STRUCTS and spec.struct is None:
            elem = STRUCTS[spec.name]
            tname = program.fresh("glx_" + spec.name[3:])
            members = "".join(f"    {prec}{f.type} {f.name};\n" for f in elem.fields
                              if f.name in plan.fields.get(spec.name, ()))
            stage.declare(f"struct {tname}\n{{\n{members}}};", "struct")
            text = stage.slice(spec.span)
            stage.replace(spec.span, text.replace(spec.name, tname, 1), token=spec.name)
            stage.token(spec.name, tname)


def _rename(stage: StageContext, name: str, new: str, uses) -> None:
    stage.token(name, new)
    for use in uses:
        stage.replace(use.span, new, token=name)


def _array_size(stage: StageContext, row, uses, program: ProgramContext) -> int:
    """Highest constant index + 1 over every stage (they must agree)."""
    if row.name == "gl_ClipPlane" and program.plan.clip_planes_full:
        return 8
    top = 0
    for other in program.stages:
        symbol = other.builtin(row.name)
        for use in symbol.uses if symbol else ():
            parent = other.parent(use.node)
            index = (other.constant_int(parent.index)
                     if isinstance(parent, ast.Index) and parent.base is use.node else None)
            if index is None:
                return _legacy_size(row)
            top = max(top, index + 1)
    return max(top, 1)


def removed_constants(stage: StageContext, program: ProgramContext) -> None:
    """Built-in constants the target lacks -> ``const int glx_Max... = value``
    (the minimum the source language guarantees)."""
    for symbol in stage.analysis.builtin_symbols:
        if not symbol.uses or symbol.storage != "const":
            continue
        if constant_value(symbol.name, program.target.version) is not None:
            continue
        value = constant_value(symbol.name, stage.source_version)
        if value is None:
            continue
        new = program.fresh("glx_" + symbol.name[3:])
        stage.declare(f"const int {new} = {value};", "const")
        program.note(f"{symbol.name} is not in {program.target.name}: {new} = {value}, "
                     f"the {stage.source_version} minimum")
        _rename(stage, symbol.name, new, symbol.uses)

