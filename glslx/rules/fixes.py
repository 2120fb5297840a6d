"""The fixes of the lint rules (a helper module, not a rule category).

Each function returns a :class:`glslx.diagnostics.Fix` or None where no
mechanical fix is right (a macro expansion, an operand whose text cannot be
repeated safely).  The rule modules only attach the result, so their
detection code stays as it is.
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..diagnostics import Applicability, Edit, Fix
from ..fix.edits import editable, needs_brackets, parents, replace, safe, unsafe, wrap
from ..source import Span
from .context import RuleContext

#: Expressions whose text can stand as an operand of `*` or `/` unbracketed.
_PRIMARY = (ast.Identifier, ast.Call, ast.Constructor, ast.FieldAccess, ast.Index, ast.IntLiteral,
            ast.FloatLiteral, ast.BoolLiteral, ast.MethodCall)


def _parents(ctx: RuleContext) -> dict:
    cached = getattr(ctx, "_fix_parents", None)
    if cached is None or cached[0] is not ctx.unit:
        cached = (ctx.unit, parents(ctx.unit))
        object.__setattr__(ctx, "_fix_parents", cached)
    return cached[1]


def operand_text(ctx: RuleContext, node) -> str:
    """The text of ``node`` as an operand of ``*``, ``/`` or ``.``: bracketed
    unless it is a primary expression or its text is bracketed already (the
    span of ``(a * b)`` holds its brackets)."""
    text = ctx.source.slice(node.span)
    return text if isinstance(node, _PRIMARY) or is_bracketed(text) else f"({text})"


def is_bracketed(text: str) -> bool:
    """Whether ``text`` is one bracketed expression: ``(a * b)``, not ``(a) * (b)``."""
    if not (text.startswith("(") and text.endswith(")")):
        return False
    depth = 0
    for position, char in enumerate(text):
        depth += (char == "(") - (char == ")")
        if depth == 0:
            return position == len(text) - 1
    return False


def _in_lambert_only(ctx: RuleContext, operand) -> bool:
    """Whether every ``dot()`` that has ``operand`` as an argument is a Lambert
    cosine (a normal and a light direction), where only the angle matters."""
    from .lecture._common import shader_flow

    if ctx.analysis is None:
        return False
    uses = [use for use in shader_flow(ctx).dots if any(arg is operand for arg in use.node.arguments)]
    return bool(uses) and all(use.is_lambert for use in uses)


def normalize(ctx: RuleContext, operand) -> Fix | None:
    """W004: ``dot(l, n)`` -> ``dot(normalize(l), n)`` (an argument: no brackets needed).
    Safe in a Lambert cosine, which is meant as the cosine of the angle;
    unsafe in another dot product (a projection ``t - n * dot(n, t)`` needs
    the length of ``t``)."""
    if not editable(operand):
        return None
    make = safe if _in_lambert_only(ctx, operand) else unsafe
    return make(wrap(operand, "normalize(", ")"), f"wrap `{ctx.source.slice(operand.span)}` in normalize()")


def clamp_at_zero(ctx: RuleContext, node) -> Fix | None:
    """W005: ``dot(L, N)`` -> ``max(0.0, dot(L, N))``."""
    if not editable(node):
        return None
    return safe(wrap(node, "max(0.0, ", ")"), "clamp the cosine with max(0.0, ...)")


def divide_by_w(ctx: RuleContext, node, base) -> Fix | None:
    """W002: ``p.xyz`` -> ``p.xyz / p.w``; safe when ``p`` is a name (its
    text is repeated), unsafe for another expression (evaluated twice)."""
    if not editable(node) or not editable(base):
        return None
    parent = _parents(ctx).get(id(node))
    if isinstance(parent, ast.Assignment) and parent.target is node:
        return None
    if isinstance(parent, (ast.UnaryOp, ast.PostfixOp)) and parent.op in ("++", "--"):
        return None
    text = f"{ctx.source.slice(node.span)} / {operand_text(ctx, base)}.w"
    if needs_brackets(node, _parents(ctx)):
        text = f"({text})"
    make = safe if isinstance(base, ast.Identifier) else unsafe
    return make([replace(node, text)], "divide by w")


def _is_zero(ctx: RuleContext, node) -> bool:
    return isinstance(node, (ast.FloatLiteral, ast.IntLiteral)) and node.value == 0


def normal_matrix(ctx: RuleContext, product, states) -> Fix | None:
    """W003: ``M * n`` -> ``gl_NormalMatrix * n`` (``vec4(gl_NormalMatrix * n, 0.0)``
    for ``M * vec4(n, 0.0)``).  Safe for the model-view itself, unsafe for a
    variant that was only inverted or only transposed (the author may have
    meant something else)."""
    node = product.node
    operand = node.left if product.vector_first else node.right
    if not editable(node) or not editable(operand):
        return None
    types = ctx.analysis.types if ctx.analysis is not None else {}
    operand_type = str(types.get(operand, ""))
    if operand_type == "vec3":
        text = f"gl_NormalMatrix * {operand_text(ctx, operand)}"
    elif (operand_type == "vec4" and isinstance(operand, ast.Constructor) and len(operand.arguments) == 2
          and str(types.get(operand.arguments[0], "")) == "vec3" and _is_zero(ctx, operand.arguments[1])):
        inner, w = operand.arguments
        text = f"vec4(gl_NormalMatrix * {operand_text(ctx, inner)}, {ctx.source.slice(w.span)})"
    else:
        return None
    if needs_brackets(node, _parents(ctx)) and text.startswith("gl_NormalMatrix"):
        text = f"({text})"
    make = safe if set(states) == {(False, False)} else unsafe
    return make([replace(node, text)], "use gl_NormalMatrix")


def bool_uniform_note(ctx: RuleContext, declarator) -> Fix:
    """W007: nothing to change in the shader; the fix only shows the
    suppression to add once the application sets it with glUniform*i."""
    line, _ = ctx.source.physical_line_col(declarator.name_span.start)
    text = ctx.source.line_text(line)
    edits: tuple[Edit, ...] = ()
    if "//" not in text and "/*" not in text and declarator.name_span.expansion is None:
        end = ctx.source.line_starts[line - 1] + len(text)
        edits = (Edit(Span(end, end), " // glslx: ignore[bool-uniform]"),)
    return Fix(edits, Applicability.DISPLAY_ONLY,
               "set it with glUniform1i (glUniform{2,3,4}i for bvecs) in the application, then suppress the warning")
