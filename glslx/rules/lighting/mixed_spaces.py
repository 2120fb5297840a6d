"""## What it does
Flags lighting vectors of different coordinate spaces combined with each
other: an object-space `gl_Vertex` or `gl_Normal` with an eye-space
position, normal or light (`gl_ModelViewMatrix * gl_Vertex`,
`gl_NormalMatrix * gl_Normal`, `gl_LightSource[i].position`), in a
difference (a light or view vector) or a `dot`.

## Why is this bad?
Lighting is computed in one space.  GL transforms a light's position by the
model-view matrix when it is set (GL 2.0 §2.14.1), so
`gl_LightSource[i].position` is in eye coordinates, like
`gl_NormalMatrix * gl_Normal` and `gl_ModelViewMatrix * gl_Vertex`, while
`gl_Vertex` and `gl_Normal` are in object coordinates.  A light vector
`lightpos - gl_Vertex.xyz` dotted with an eye-space normal is right only
while the model-view matrix is the identity: the lighting swims as soon as
the camera or the object moves.

The space is tracked through the data flow (locals, calls, `normalize`,
swizzles, constructors), for the lights of `gl_LightSource[i]` in a loop
whether directional or point (`position.w` tested).  Vectors the application sends (user uniforms,
attributes) are of unknown space and never flagged: the rule only reports
what the shader itself shows to be mixed.  When the stages are linked, a
varying has the space of what the vertex shader wrote to it (`vNormal =
gl_Normal;` is object space in the fragment shader too), and the finding
labels that write.

## Example
```glsl
vec3 n = normalize(gl_NormalMatrix * gl_Normal);
vec3 l = normalize(gl_LightSource[0].position.xyz - gl_Vertex.xyz);
```

## Use instead
```glsl
vec3 n = normalize(gl_NormalMatrix * gl_Normal);
vec4 p4 = gl_ModelViewMatrix * gl_Vertex;
vec3 l = normalize(gl_LightSource[0].position.xyz - p4.xyz / p4.w);
```

## Fix safety
No fix: which side to transform depends on the space the rest of the
shader works in.
"""

from __future__ import annotations

from ...ast import nodes as ast
from ...ast.visit import walk
from ..context import RuleContext
from ..dataflow import INPUT
from ..lecture._common import shader_flow, text_of
from ..upstream import upstream_of
from ._spaces import OBJECT, Spaces
from ._trace import trace_of

CODE = "W009"
NAME = "mixed-spaces"

_HELP = ("bring both into eye space: positions with `gl_ModelViewMatrix * gl_Vertex` (then `p4.xyz / p4.w`), "
         "normals with `gl_NormalMatrix * gl_Normal`; `gl_LightSource[i].position` already is in eye space")


def _describe(space: frozenset) -> str:
    return "object-space" if OBJECT in space else "eye-space"


def check(ctx: RuleContext) -> None:
    flow = shader_flow(ctx)
    if flow is None:
        return
    trace = trace_of(ctx.analysis, ctx.unit)
    upstream = upstream_of(ctx)
    spaces = Spaces(flow, trace, upstream.spaces() if upstream else None)
    findings: list[tuple[ast.Node, str]] = []
    for node in trace.nodes_of(ast.Call, ast.BinaryOp):
        if type(node) is ast.Call and node.callee.name == "dot" and len(node.arguments) == 2:
            left, right = (spaces.of(a) for a in node.arguments)
            if len(left) == 1 and len(right) == 1 and left != right:
                a, b = node.arguments
                findings.append((node, f"`{text_of(ctx, node)}` combines {_describe(left)} `{text_of(ctx, a)}` "
                                       f"with {_describe(right)} `{text_of(ctx, b)}`"))
        elif type(node) is ast.BinaryOp and node.op == "-":
            spaces.of(node)  # a difference of vectors of two spaces is recorded in spaces.mixes
    for node, left, right in spaces.mixes:
        findings.append((node, f"`{text_of(ctx, node)}` combines {_describe(left)} `{text_of(ctx, node.left)}` "
                               f"with {_describe(right)} `{text_of(ctx, node.right)}`"))
    seen: set[int] = set()
    for node, message in sorted(findings, key=lambda f: (f[0].span.start, f[0].span.end)):
        if id(node) in seen:
            continue
        seen.add(id(node))
        ctx.report(node.span, message, help=_HELP, labels=_upstream_labels(ctx, upstream, spaces, node))


def _upstream_labels(ctx: RuleContext, upstream, spaces: Spaces, node) -> list:
    """Where the previous stage wrote the varyings of ``node`` whose space it decided."""
    if upstream is None or not spaces.from_inputs:
        return []
    names = {n.name for n in walk(node) if isinstance(n, ast.Identifier)} & spaces.from_inputs
    facts = frozenset(f for f in ctx.analysis.inputs if f.name in names)
    return upstream.labels(frozenset((INPUT, symbol) for symbol in facts))
