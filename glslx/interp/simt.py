"""Statements under execution masks (SIMT).

All invocations run every statement together; ``ctx.mask`` says which of
them are active.  The rules, after GLSL 1.10 §6:

* ``if``: "If the expression evaluates to true, then the first statement is
  executed.  If it evaluates to false and there is an else part then the
  second statement is executed" -- both run, each under its half of the
  mask; afterwards the mask is the union of what is left of both halves;
* loops run "until the condition expression evaluates to false", here until
  no invocation is active; ``break`` and ``continue`` take the active lanes
  out of the mask and remember them (``continue`` lanes come back for the
  next iteration, ``break`` lanes when the loop is left);
* ``return`` takes the active lanes out until the function returns;
  ``discard`` (§6.4: "the fragment ... is discarded and no updates to any
  buffers will occur") takes them out for the rest of the invocation.

A statement whose mask is empty is skipped.  A loop stops after
:data:`MAX_ITERATIONS` iterations (an infinite loop is a shader bug; the
interpreter must still finish).
"""

from __future__ import annotations

import numpy as np

from ..ast import nodes as ast

MAX_ITERATIONS = 4096


class InterpreterLimit(Exception):
    """A loop ran past :data:`MAX_ITERATIONS`."""


def compile_statement(c, node):
    """``node`` as a closure ``run(ctx)`` (``c`` is the shader compiler)."""
    method = _STATEMENTS.get(type(node))
    if method is None:
        raise NotImplementedError(f"statement {type(node).__name__}")
    return method(c, node)


def _block(c, node: ast.CompoundStatement):
    steps = [compile_statement(c, s) for s in node.statements]

    def run(ctx):
        for step in steps:
            if not ctx.mask.any():
                return
            step(ctx)
    return run


def _expression(c, node: ast.ExpressionStatement):
    expr = c.expr(node.expression)

    def run(ctx):
        expr(ctx)
    return run


def _empty(c, node):
    return lambda ctx: None


def _declaration(c, node: ast.DeclarationStatement):
    return c.declaration(node.declaration)


def _if(c, node: ast.IfStatement):
    condition = c.expr(node.condition)
    then = compile_statement(c, node.then_statement)
    otherwise = compile_statement(c, node.else_statement) if node.else_statement else None

    def run(ctx):
        entry = ctx.mask
        taken = condition(ctx)
        taken = np.broadcast_to(taken, entry.shape)
        ctx.mask = entry & taken
        if ctx.mask.any():
            then(ctx)
        after_then = ctx.mask
        ctx.mask = entry & ~taken
        if otherwise is not None and ctx.mask.any():
            otherwise(ctx)
        ctx.mask = after_then | ctx.mask
    return run


def _loop(c, init, condition, step, body, test_first=True):
    """The shared loop: ``init; while (condition) { body; step; }``."""

    def run(ctx):
        saved_break, saved_continue = ctx.break_mask, ctx.continue_mask
        if init is not None:
            init(ctx)
        active = ctx.mask
        exited = np.zeros_like(active)
        ctx.break_mask = np.zeros_like(active)
        first = True
        for _ in range(MAX_ITERATIONS):
            ctx.mask = active
            if condition is not None and (test_first or not first):
                going = np.broadcast_to(condition(ctx), active.shape)
                exited = exited | (active & ~going)
                active = active & going
                ctx.mask = active
            first = False
            if not active.any():
                break
            ctx.continue_mask = np.zeros_like(active)
            body(ctx)
            active = ctx.mask | ctx.continue_mask
            ctx.mask = active
            if step is not None and active.any():
                step(ctx)
        else:
            raise InterpreterLimit(f"a loop ran more than {MAX_ITERATIONS} iterations")
        ctx.mask = exited | ctx.break_mask
        ctx.break_mask, ctx.continue_mask = saved_break, saved_continue
    return run


def _condition(c, condition):
    if condition is None:
        return None
    if isinstance(condition, ast.ConditionDeclaration):
        return c.condition_declaration(condition)
    return c.expr(condition)


def _for(c, node: ast.ForStatement):
    init = compile_statement(c, node.init) if node.init is not None else None
    step_expr = c.expr(node.step) if node.step is not None else None
    return _loop(c, init, _condition(c, node.condition), step_expr,
                 compile_statement(c, node.body))


def _while(c, node: ast.WhileStatement):
    return _loop(c, None, _condition(c, node.condition), None, compile_statement(c, node.body))


def _do_while(c, node: ast.DoWhileStatement):
    return _loop(c, None, c.expr(node.condition), None, compile_statement(c, node.body),
                 test_first=False)


def _break(c, node):
    def run(ctx):
        ctx.break_mask = ctx.break_mask | ctx.mask
        ctx.mask = np.zeros_like(ctx.mask)
    return run


def _continue(c, node):
    def run(ctx):
        ctx.continue_mask = ctx.continue_mask | ctx.mask
        ctx.mask = np.zeros_like(ctx.mask)
    return run


def _discard(c, node):
    def run(ctx):
        ctx.discarded = ctx.discarded | ctx.mask
        ctx.mask = np.zeros_like(ctx.mask)
    return run


def _return(c, node: ast.ReturnStatement):
    value = c.expr(node.value) if node.value is not None else None
    convert = c.converter(node.value, c.current_return_type) if node.value is not None else None

    def run(ctx):
        if value is not None:
            result = convert(value(ctx))
            ctx.return_value = c.select(ctx.mask, result, ctx.return_value)
        ctx.mask = np.zeros_like(ctx.mask)
    return run


def _switch(c, node: ast.SwitchStatement):
    """GLSL 1.30 §6.2: control "jumps to the matching case label ... and
    continues through the following statements until a break"."""
    selector = c.expr(node.selector)
    parts = []  # (label values or None for default, statement closures)
    for s in node.statements:
        if isinstance(s, ast.CaseLabel):
            parts.append((None if s.value is None else c.constant_int(s.value), []))
        elif parts:
            parts[-1][1].append(compile_statement(c, s))

    def run(ctx):
        saved_break = ctx.break_mask
        ctx.break_mask = np.zeros_like(ctx.mask)
        entry = ctx.mask
        value = selector(ctx)
        matched = np.zeros_like(entry)
        for label, _ in parts:
            if label is not None:
                matched = matched | (value == label)
        falling = np.zeros_like(entry)
        for label, steps in parts:
            hit = ~matched if label is None else (value == label)
            falling = falling | (entry & hit)
            ctx.mask = falling
            for step in steps:
                if ctx.mask.any():
                    step(ctx)
            falling = ctx.mask
        ctx.mask = falling | ctx.break_mask
        ctx.break_mask = saved_break
    return run


_STATEMENTS = {
    ast.CompoundStatement: _block,
    ast.ExpressionStatement: _expression,
    ast.EmptyStatement: _empty,
    ast.DeclarationStatement: _declaration,
    ast.IfStatement: _if,
    ast.ForStatement: _for,
    ast.WhileStatement: _while,
    ast.DoWhileStatement: _do_while,
    ast.BreakStatement: _break,
    ast.ContinueStatement: _continue,
    ast.DiscardStatement: _discard,
    ast.ReturnStatement: _return,
    ast.SwitchStatement: _switch,
}
