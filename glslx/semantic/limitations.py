"""GLSL ES 1.00 Appendix A: the loops and indexing every ES 2.0 implementation must take.

Appendix A ("Limitations for ES 2.0") sets the minimum an implementation
must support; sections 4 and 5 are the ones code meets:

* §4 Control Flow: "for loops are supported but with the following
  restrictions": "There is one loop index", "The loop index has type int
  or float", "for_init_statement has the form: type_specifier identifier =
  constant_expression", "condition has the form loop_index
  relational_operator constant_expression" (one of ``> >= < <= == !=``),
  "expression has the form loop_index++, loop_index--, loop_index +=
  constant_expression, loop_index -= constant_expression", and "Within the
  body of the loop, the loop index is not statically assigned to nor is it
  used as the argument to a function out or inout parameter."  "Support for
  while and do-while loops is not mandated."
* §5 Indexing of Arrays, Vectors and Matrices: "constant-index-expressions
  are a superset of constant-expressions.  Constant-index-expressions can
  include loop indices as defined in Appendix A section 4"; "Uniforms
  (excluding samplers): In the vertex shader, support for all forms of
  array indexing is mandated.  In the fragment shader, support for indexing
  is only mandated for constant-index-expressions"; for attributes,
  varyings, variables and samplers "support for indexing with a
  constant-index-expression is mandated".

An ES 2.0 implementation may support more, so each finding is a warning
(E436-E439); WebGL 1 does not: its specification accepts only shaders
"which do not exceed the minimum functionality mandated in Sections 4 and
5 of Appendix A", and browsers reject the rest.  ``++i`` and ``--i`` are
taken as the step too (glslang and ANGLE accept them).
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..ast.visit import selected_from, walk
from ..source import Span
from ..types import FLOAT, INT
from .analysis import FunctionInfo

_RELATIONAL = frozenset({">", ">=", "<", "<=", "==", "!="})
_WEBGL = "WebGL rejects it"


def check_appendix_a(checker, unit: ast.TranslationUnit) -> None:
    """Report what ``unit`` (an ES 1.00 shader) uses beyond Appendix A §4 and §5."""
    loop_indices: set = set()
    for node in walk(unit):
        kind = type(node)
        if kind is ast.WhileStatement or kind is ast.DoWhileStatement:
            word = "while" if kind is ast.WhileStatement else "do-while"
            checker.warning("E436", _keyword_span(node, word), f"a `{word}` loop: GLSL ES 1.00 Appendix A §4 "
                            f"does not require ES 2.0 to support it, and {_WEBGL}",
                            help="write it as a `for` loop with a constant bound, "
                                 "e.g. `for (int i = 0; i < 16; i++) { if (done) break; ... }`")
        elif kind is ast.ForStatement:
            index = _loop_index(checker, node)
            if index is not None:
                loop_indices.add(index)
                _check_index_not_written(checker, node, index)
    for node in walk(unit):
        if type(node) is ast.Index and not _is_constant_index(checker, node.index, loop_indices):
            what = _indexing_not_mandated(checker, node)
            if what is not None:
                shown = checker.source.slice(node.span) if checker.source is not None else "the index"
                checker.warning(
                    "E439", node.index.span,
                    f"`{' '.join(shown.split())}`: {what} need only take constant-index-expressions "
                    f"(constants and loop indices) in GLSL ES 1.00 (Appendix A §5), and {_WEBGL}",
                    help="index with a constant or with the index of a `for` loop over the elements, "
                         "e.g. `for (int i = 0; i < N; i++) if (i == k) v = a[i];`")


def _keyword_span(node, word: str):
    return Span(node.span.start, node.span.start + len(word))


def _loop_index(checker, loop: ast.ForStatement):
    """The loop's index symbol when its header has the form of §4 (else None,
    with E437 reported)."""
    init = loop.init
    declarators = init.declaration.declarators if (
        isinstance(init, ast.DeclarationStatement) and isinstance(init.declaration, ast.VariableDeclaration)) else []
    if len(declarators) != 1 or declarators[0].initializer is None or declarators[0].array is not None:
        _form(checker, init.span if not isinstance(init, ast.EmptyStatement) else loop.span,
              "its initialiser must declare one loop index: `int i = constant` (or `float`)")
        return None
    declarator = declarators[0]
    index = checker.symbol_of.get(declarator)
    if index is None:
        return None
    if index.type not in (INT, FLOAT):
        _form(checker, declarator.name_span, f"the loop index `{index.name}` is a {index.type}, "
                                             "not an int or a float")
        return None
    if declarator.initializer not in checker.constant_nodes:
        _form(checker, declarator.initializer.span,
              f"the loop index `{index.name}` must start at a constant expression")
        return None
    condition = loop.condition
    if not (isinstance(condition, ast.BinaryOp) and condition.op in _RELATIONAL
            and _is_symbol(checker, condition.left, index) and condition.right in checker.constant_nodes):
        _form(checker, condition.span if condition is not None else loop.span,
              f"the condition must compare `{index.name}` with a constant expression (`{index.name} < N`)")
        return None
    step = loop.step
    if not _is_step(checker, step, index):
        _form(checker, step.span if step is not None else loop.span,
              f"the step must be `{index.name}++`, `{index.name}--`, or `{index.name} += constant` "
              f"(`-=`)")
        return None
    return index


def _form(checker, span, what: str) -> None:
    checker.warning("E437", span, f"a `for` loop outside the form of GLSL ES 1.00 Appendix A §4: {what}; {_WEBGL}",
                    help="write the loop as `for (int i = 0; i < N; i++)` with a constant N, "
                         "and leave early with `break`")


def _is_symbol(checker, node, symbol) -> bool:
    return type(node) is ast.Identifier and checker.symbol_of.get(node) is symbol


def _is_step(checker, step, index) -> bool:
    if isinstance(step, (ast.PostfixOp, ast.UnaryOp)):
        return step.op in ("++", "--") and _is_symbol(checker, step.operand, index)
    if isinstance(step, ast.Assignment):
        return (step.op in ("+=", "-=") and _is_symbol(checker, step.target, index)
                and step.value in checker.constant_nodes)
    return False


def _check_index_not_written(checker, loop: ast.ForStatement, index) -> None:
    """§4: "Within the body of the loop, the loop index is not statically
    assigned to nor is it used as the argument to a function out or inout
    parameter"."""
    for node in walk(loop.body):
        kind = type(node)
        written = None
        if kind is ast.Assignment and _is_symbol(checker, node.target, index):
            written = node.target
        elif (kind is ast.UnaryOp or kind is ast.PostfixOp) and node.op in ("++", "--") \
                and _is_symbol(checker, node.operand, index):
            written = node.operand
        elif kind is ast.Call:
            callee = checker.analysis.callee_of.get(node)
            if isinstance(callee, FunctionInfo):
                for parameter, argument in zip(callee.parameters, node.arguments):
                    if parameter.qualifier in ("out", "inout") and _is_symbol(checker, argument, index):
                        written = argument
        if written is not None:
            checker.warning("E438", written.span,
                            f"the loop index `{index.name}` is written in the loop's body: GLSL ES 1.00 "
                            f"Appendix A §4 requires it to change only in the step, and {_WEBGL}",
                            help="copy the index to another variable and change that one")


def _is_constant_index(checker, expression, loop_indices: set) -> bool:
    """A constant-index-expression: constant expressions, loop indices and
    expressions composed of both (§5); no call of a user function, no
    assignment."""
    for node in walk(expression):
        if node in checker.constant_nodes:
            continue
        kind = type(node)
        if kind is ast.Identifier:
            symbol = checker.symbol_of.get(node)  # None: a callee's name
            if symbol is not None and symbol not in loop_indices:
                return False
        elif kind is ast.Call:
            if isinstance(checker.analysis.callee_of.get(node), FunctionInfo):
                return False
        elif kind is ast.Assignment or kind is ast.Sequence:
            return False
        elif (kind is ast.UnaryOp or kind is ast.PostfixOp) and node.op in ("++", "--"):
            return False
    return True


def _indexing_not_mandated(checker, node: ast.Index):
    """What the indexed value is, where §5 mandates only
    constant-index-expressions (None: all forms are mandated, or not
    known)."""
    root = selected_from(node.base)
    symbol = checker.symbol_of.get(root) if type(root) is ast.Identifier else None
    indexed = checker.types.get(node.base)
    has_sampler = indexed is not None and indexed.contains_sampler
    if symbol is None:
        return None if not has_sampler else "samplers"
    storage = symbol.storage
    if has_sampler:
        return "arrays of samplers"
    if storage == "uniform":
        if checker.stage == "vertex":
            return None  # "In the vertex shader, support for all forms of array indexing is mandated"
        return "uniforms in a fragment shader"
    if storage in ("attribute", "varying"):
        return f"{storage}s"
    return "variables"
