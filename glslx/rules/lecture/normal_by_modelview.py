"""## What it does
Flags a normal (`gl_Normal`, or an input used as one) multiplied by the
model-view matrix -- `gl_ModelViewMatrix`, `mat3(gl_ModelViewMatrix)`, or a
variant that is only inverted or only transposed -- instead of the normal
matrix.

## Why is this bad?
The lecture: "To find the proper transformation matrix, we begin with the
3x3 matrix consisting of all but the right-hand column and bottom row of the
model/view matrix. Then we find the transpose of the inverse of this matrix.
The result is the normal matrix."  The model-view matrix itself keeps a
normal perpendicular to its surface only for rotations and uniform scaling;
a non-uniform scale or a shear tilts it, and the lighting goes wrong.  "In a
GLSL shader, we do not need to compute the normal matrix ourselves. It is in
the predefined variable gl_NormalMatrix."

Accepted as the normal matrix: `gl_NormalMatrix`,
`gl_ModelViewMatrixInverseTranspose`, `transpose(inverse(M))` and
`inverse(transpose(M))` of the model-view (or its `mat3`), and `n * Minv`
(a row vector times the inverse is the inverse transpose times the column
vector).  User matrices (`uniform mat4 modelView`) are unknown and not
flagged.  When the stages are linked, a varying the vertex shader wrote as
a normal (`vNormal = gl_Normal;`) is one in the fragment shader too, so
`mat3(gl_ModelViewMatrix) * vNormal` per fragment is flagged, with the
write in the vertex shader labelled.

## Example
```glsl
vec3 n = normalize(mat3(gl_ModelViewMatrix) * gl_Normal);
```

## Use instead
```glsl
vec3 n = normalize(gl_NormalMatrix * gl_Normal);
```

## Fix safety
`M * n` becomes `gl_NormalMatrix * n`, and `M * vec4(n, 0.0)` becomes
`vec4(gl_NormalMatrix * n, 0.0)`.  Safe when `M` is the model-view itself
(for a rotation the two matrices are equal, otherwise the normal matrix is
the correction); unsafe when `M` was only inverted or only transposed, since
the author may have meant another matrix.  No fix for other operand forms
or inside macro expansions.
"""

from __future__ import annotations

from .. import fixes
from ..context import RuleContext
from ..dataflow import NORMAL
from ..upstream import upstream_of
from ._common import once, shader_flow, text_of

CODE = "W003"
NAME = "normal-by-modelview"

_NORMAL_MATRIX = (True, True)
_DESCRIBE = {
    (False, False): "the model-view matrix",
    (True, False): "the inverse of the model-view matrix (not transposed)",
    (False, True): "the transpose of the model-view matrix (not inverted)",
}


def check(ctx: RuleContext) -> None:
    flow = shader_flow(ctx)
    if flow is None:
        return
    wrong: dict = {}
    vector_first: dict = {}
    right: set = set()
    for product in flow.products:
        states = product.states
        if NORMAL not in product.vector or not states:
            continue
        if _NORMAL_MATRIX in states:
            right.add(product.node)
        else:
            wrong.setdefault(product.node, set()).update(states)
            vector_first[product.node] = product
    upstream = upstream_of(ctx)
    for node in once(n for n in wrong if n not in right):
        operand = node.left if vector_first[node].vector_first else node.right
        what = " or ".join(sorted(_DESCRIBE[s] for s in wrong[node]))
        ctx.report(
            node.span,
            f"normal `{text_of(ctx, operand)}` is transformed by {what}: use gl_NormalMatrix",
            help=_normal_matrix_help(ctx.version),
            labels=upstream.labels(vector_first[node].vector, frozenset({NORMAL})) if upstream else [],
        )
        ctx.diagnostics[-1].fix = fixes.normal_matrix(ctx, vector_first[node], wrong[node])


def _normal_matrix_help(version) -> str:
    """Only what the version has: ``gl_NormalMatrix`` exists in desktop GLSL
    1.10-1.30 (and compatibility profiles), ``inverse()`` only from 1.40
    (``transpose()`` from 1.20); GLSL ES 1.00 has neither built-in."""
    text = "the normal matrix is the transpose of the inverse of the model-view's upper-left 3x3"
    if version is not None and version.is_es:
        return f"{text}: compute it in the application and pass it as a `uniform mat3`"
    if version is None or version.number < 140:
        return f"{text}: write `gl_NormalMatrix * n`"
    return f"{text}: `gl_NormalMatrix * n`, or `transpose(inverse(mat3(M))) * n`"
