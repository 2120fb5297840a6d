"""Targets without implicit conversions (ES 3.00): the conversions GLSL
1.20 made implicitly are written out.

GLSL 1.20 §4.1.10: "an int can be implicitly converted to a float", an
``ivecN`` to a ``vecN``, where an operator, an initializer, an assignment, a
function argument, a return value or a constructor of an array or a struct
expects the float type.  GLSL ES 3.00 §4.1.10: "There are no implicit
conversions between types", so ``float f = 8;``, ``1 == 1.0`` and
``float[2](1, 2.0)`` must read ``float(8)``, ``float(1) == 1.0`` and
``float[2](float(1), 2.0)``.  The conversion is an insertion around the
operand (``float(`` before, ``)`` after), so edits inside it stay; an
operand that comes from a macro cannot be wrapped and is reported (M004),
and an ``out`` argument converted on return has no expression to wrap
(M018).
"""

from __future__ import annotations

from ...ast import nodes as ast
from ...ast.visit import walk
from ...types import ArrayType, ScalarKind, StructType, Type
from ..context import ProgramContext, StageContext
from ..edits import insertion

_CONVERTING_OPS = {"+", "-", "*", "/", "<", ">", "<=", ">=", "==", "!="}


def _float_name(t: Type) -> str | None:
    """``float`` / ``vecN`` for an int scalar / ivecN, else None."""
    if t is None or t.base is not ScalarKind.INT or t.is_array or t.is_matrix:
        return None
    if t.is_scalar:
        return "float"
    return f"vec{t.components}" if t.is_vector else None


def _wants_float(t: Type | None) -> bool:
    return t is not None and t.base is ScalarKind.FLOAT and not t.is_array


def explicit_conversions(stage: StageContext, program: ProgramContext) -> None:
    if program.target.IMPLICIT_CONVERSIONS:
        return
    if not stage.language.IMPLICIT_CONVERSIONS:
        return  # 1.10 and ES 1.00 have no implicit conversions either
    analysis = stage.analysis
    type_of = analysis.type_of
    done: set[int] = set()

    def convert(expr: ast.Expr, expected: Type | None) -> None:
        name = _float_name(type_of(expr))
        if name is None or not _wants_float(expected) or id(expr) in done:
            return
        done.add(id(expr))
        if expr.span.expansion is not None:
            stage.error("M004", expr.span, f"{program.target.name} has no implicit int-to-float conversion "
                        "and this operand comes from a macro", help=f"write `{name}(...)` around it")
            return
        stage.edits.append(insertion(expr.span.start, f"{name}("))
        stage.edits.append(insertion(expr.span.end, ")"))

    returns: dict[int, Type] = {}
    for info in analysis.functions:
        if info.definition is not None:
            for node in walk(info.definition.body):
                if isinstance(node, ast.ReturnStatement) and node.value is not None:
                    returns[id(node)] = info.return_type
    for node in walk(stage.unit):
        if isinstance(node, ast.BinaryOp) and node.op in _CONVERTING_OPS:
            lt, rt = type_of(node.left), type_of(node.right)
            if lt is not None and rt is not None:
                convert(node.left, rt if rt.base is ScalarKind.FLOAT else None)
                convert(node.right, lt if lt.base is ScalarKind.FLOAT else None)
        elif isinstance(node, ast.Assignment):
            convert(node.value, type_of(node.target))
        elif isinstance(node, ast.Declarator) and node.initializer is not None:
            symbol = analysis.symbol_of.get(node)
            if symbol is not None:
                convert(node.initializer, symbol.type)
        elif isinstance(node, ast.ReturnStatement) and id(node) in returns:
            convert(node.value, returns[id(node)])
        elif isinstance(node, ast.Conditional):
            tt, ft = type_of(node.if_true), type_of(node.if_false)
            if tt is not None and ft is not None:
                convert(node.if_true, ft)
                convert(node.if_false, tt)
        elif isinstance(node, (ast.Call, ast.Constructor)):
            _arguments(node, analysis, convert)
            if isinstance(node, ast.Call):
                _out_arguments(stage, program, node, analysis)


def _out_arguments(stage: StageContext, program: ProgramContext, call: ast.Call, analysis) -> None:
    """``void f(out int n); float x; f(x);``: GLSL 1.20 converts the int to
    float on the way back; there is no expression to wrap (M018)."""
    target = analysis.callee_of.get(call)
    parameters = getattr(target, "parameters", None) or ()
    for argument, parameter in zip(call.arguments, parameters):
        if getattr(parameter, "qualifier", "in") not in ("out", "inout"):
            continue
        wanted, actual = parameter.type, analysis.type_of(argument)
        if _float_name(wanted) is not None and _wants_float(actual) and wanted.components == actual.components:
            stage.error("M018", argument.span,
                        f"this `{parameter.qualifier}` argument is `{actual}` and the parameter `{wanted}`: GLSL "
                        f"1.20 converts it on return, {program.target.name} has no implicit conversions",
                        help=f"pass a `{wanted}` variable and convert it after the call")


def _arguments(node, analysis, convert) -> None:
    target = analysis.callee_of.get(node) if isinstance(node, ast.Call) else None
    if target is not None:
        params = getattr(target, "parameter_types", None) or getattr(target, "param_types", ())
        qualifiers = [getattr(p, "qualifier", "in") for p in getattr(target, "parameters", None)
                      or getattr(target, "params", ())]
        for i, (arg, param) in enumerate(zip(node.arguments, params)):
            if i >= len(qualifiers) or qualifiers[i] in ("in", None, ""):
                convert(arg, param)
        return
    result = analysis.type_of(node)
    if isinstance(result, ArrayType):
        for arg in node.arguments:
            convert(arg, result.element)
    elif isinstance(result, StructType):
        for arg, f in zip(node.arguments, result.fields):
            convert(arg, f.type)
