"""``ftransform()`` -> ``glx_ModelViewProjectionMatrix * glx_Vertex``.

GLSL 1.10 §8.5: "ftransform() ... transforms the incoming vertex position in
a way that produces exactly the same result as would be produced by OpenGL's
fixed functionality transform", i.e. ``gl_ModelViewProjectionMatrix *
gl_Vertex`` (the spec's own example).  Core has no fixed function, so the
product is written out; the bit-exact invariance with fixed-function passes
that ftransform() promised is not guaranteed (the manifest says so).  Inside
a macro the call becomes a helper ``glx_ftransform()``.
"""

from __future__ import annotations

from ...ast import nodes as ast
from ...ast.printer import PRECEDENCE, precedence
from ...builtins.signatures import FunctionSignature
from ..context import ProgramContext, StageContext


def ftransform(stage: StageContext, program: ProgramContext) -> None:
    if stage.stage != "vertex":
        return
    calls = [c for c in stage.nodes(ast.Call) if c.callee.name == "ftransform"
             and isinstance(stage.analysis.callee_of.get(c), FunctionSignature)]
    if not calls:
        return
    stage.wanted.update({"gl_ModelViewProjectionMatrix", "gl_Vertex"})
    product = f"{program.fresh('glx_ModelViewProjectionMatrix')} * {program.fresh('glx_Vertex')}"
    program.note("ftransform() is written as ModelViewProjection * Vertex: invariance with "
                 "fixed-function transforms (GLSL 1.10 §8.5) is not guaranteed")
    for call in calls:
        if call.span.expansion is not None:
            name = program.fresh("glx_ftransform")
            stage.helper(f"vec4 {name}()\n{{\n    return {product};\n}}\n")
            stage.token("ftransform", name)
            stage.replace(call.span, name, token="ftransform")
            continue
        parent = stage.parent(call)
        tight = parent is not None and isinstance(parent, ast.Expr) and precedence(parent) >= PRECEDENCE["*"] \
            and not isinstance(parent, (ast.Call, ast.Constructor))
        stage.replace(call.span, f"({product})" if tight else product)
