"""## What it does
Flags a `uniform` that no code reachable from `main` reads: never read at
all, or read only in functions that `main` never calls.

## Why is this bad?
Compilers drop uniforms that do not affect the output, and then, as the
lecture says, "the return value of glGetUniformLocationARB is the location,
or -1 if there is no uniform variable with that name."  Setting location -1
is silently ignored (GL 2.0 §2.15.3), so the application's `glUniform*` call
does nothing and the mistake hides.  A uniform read only by a function that
is never called is dropped the same way.

Only reads are looked at: a uniform read into a value that is then unused
may still be dropped by the driver and is not flagged.  Interface-block
members are not checked.  When the stages are linked (`glslx check a.vert
a.frag`), a uniform that another shader of the program reads is not
flagged: uniforms belong to the program, and GL 2.0 §2.15.3 makes a
uniform active when "it is determined by the compiler and linker that the
uniform will actually be accessed when the executable code is executed" —
by any stage.  Sharing one declaration between the stages is normal and
the uniform keeps its location.  A shader checked alone (or with
`--no-link`) is judged on its own.

## Example
```glsl
uniform float brightness;
void main() { gl_FragColor = gl_Color; }
```

## Use instead
Use the uniform, or delete it and the application code that sets it:
```glsl
uniform float brightness;
void main() { gl_FragColor = brightness * gl_Color; }
```

## Fix safety
No fix: the application may still look the name up, and deleting a
declaration is a decision for the author.
"""

from __future__ import annotations

from ...ast.nodes import FunctionDefinition, VariableDeclaration
from ...ast.visit import walk
from ..context import RuleContext

CODE = "W006"
NAME = "unused-uniform"


def unread_uniforms(unit, analysis):
    """``(declarator, symbol, readers)`` of each uniform no code reachable from
    ``main`` reads; ``readers`` lists the (unreachable) functions that read it."""
    main = analysis.main
    reachable = {"main"} | {f.name for f in analysis.functions_called_from_main()} if main else None
    # Which function reads a uniform matters only when some function is unreachable.
    unreachable = reachable is not None and any(
        isinstance(d, FunctionDefinition) and d.prototype.name not in reachable for d in unit.declarations)
    function_of = _enclosing_functions(unit, reachable) if unreachable else {}
    for declaration in unit.declarations:
        if not isinstance(declaration, VariableDeclaration) or "uniform" not in declaration.type.words:
            continue
        for declarator in declaration.declarators:
            symbol = analysis.symbol_of.get(declarator)
            if symbol is None:
                continue
            readers = [function_of.get(id(use.node)) for use in symbol.uses if use.is_read]
            if not readers:
                yield declarator, symbol, []
            elif reachable is not None and not any(r is None or r in reachable for r in readers):
                yield declarator, symbol, sorted(set(readers))


def uniforms_read(front) -> set[str]:
    """Names of the uniforms that code reachable from ``main`` reads in one
    shader (a front-end result); empty when it has no analysis."""
    analysis = getattr(front, "analysis", None)
    if analysis is None or front.unit is None:
        return set()
    declared = {symbol.name for symbol in _declared_uniforms(front.unit, analysis)}
    unread = {symbol.name for _, symbol, _ in unread_uniforms(front.unit, analysis)}
    return declared - unread


def _declared_uniforms(unit, analysis):
    for declaration in unit.declarations:
        if isinstance(declaration, VariableDeclaration) and "uniform" in declaration.type.words:
            for declarator in declaration.declarators:
                symbol = analysis.symbol_of.get(declarator)
                if symbol is not None:
                    yield symbol


def check(ctx: RuleContext) -> None:
    analysis = ctx.analysis
    if analysis is None:
        return
    for declarator, symbol, readers in unread_uniforms(ctx.unit, analysis):
        if not readers:
            ctx.report(
                declarator.name_span,
                f"uniform `{symbol.name}` is never read in this {analysis.stage} shader: "
                f"unless another stage reads it, its location will be -1",
                help="drivers drop unused uniforms, so glGetUniformLocation returns -1 and glUniform* "
                     "calls on it are ignored; use it or remove it",
            )
        else:
            names = ", ".join(f"`{name}`" for name in readers)
            ctx.report(
                declarator.name_span,
                f"uniform `{symbol.name}` is read only in {names}, which `main` never calls: "
                f"its location will be -1",
                help="code not reachable from main is dropped with the uniforms it reads; "
                     "call the function from main or remove the uniform",
            )


def _enclosing_functions(unit, reachable: set[str]) -> dict[int, str]:
    """The name of the function each node is in (by node id), for the
    functions not in ``reachable`` (a node of a reachable function is left
    out, as a global initialiser's is: either way its reader is reachable)."""
    owner: dict[int, str] = {}
    for declaration in unit.declarations:
        if isinstance(declaration, FunctionDefinition) and declaration.prototype.name not in reachable:
            for node in walk(declaration.body):
                owner[id(node)] = declaration.prototype.name
    return owner
