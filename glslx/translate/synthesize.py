"""Stages the program lacks, written as legacy GLSL and translated with it.

A fragment-only program ran with fixed-function vertex processing: GL 2.1
§2.11-2.14 transforms the vertex by the model-view and projection matrices,
passes the current colour (lighting off), transforms each texture
coordinate set by its texture matrix, and takes the fog coordinate from the
eye-space depth (GL_FOG_COORD_SRC = GL_FRAGMENT_DEPTH, approximated by |z_e|
as §3.10 allows).  The generated vertex shader does exactly what the
fragment stage reads.  A vertex-only program ran with fixed-function
fragment processing, which (texturing off) writes the primary colour; the
generated fragment shader writes gl_Color.

Both are produced as GLSL 1.10 text and go through the same rewrites as the
user's stages, so they match the program's interface by construction.
"""

from __future__ import annotations

from ..ast import nodes as ast


def _texcoord_indices(front) -> list[int] | None:
    """The constant gl_TexCoord indices a fragment stage reads (None: dynamic)."""
    info = front.analysis
    symbol = next((s for s in info.builtin_symbols if s.name == "gl_TexCoord" and s.uses), None)
    if symbol is None:
        return []
    from ..ast.visit import iter_children, walk
    parents = {}
    for n in walk(front.unit):
        for c in iter_children(n):
            parents[c] = n
    out = set()
    for use in symbol.uses:
        parent = parents.get(use.node)
        if not isinstance(parent, ast.Index):
            return None
        value = info.constants.get(parent.index)
        if value is None and isinstance(parent.index, ast.IntLiteral):
            value = parent.index.value
        if not isinstance(value, int) or isinstance(value, bool):
            return None
        out.add(value)
    return sorted(out)


def vertex_for(fragments: list) -> str:
    reads: set[str] = set()
    indices: set[int] = set()
    dynamic = False
    for front in fragments:
        reads |= front.analysis.builtins_read
        found = _texcoord_indices(front)
        if found is None:
            dynamic = True
        else:
            indices.update(found)
    if dynamic:
        indices = set(range(8))
    body = ["    gl_Position = ftransform();"]
    if "gl_Color" in reads:
        body.append("    gl_FrontColor = gl_Color;")
    if "gl_SecondaryColor" in reads:
        body.append("    gl_FrontSecondaryColor = gl_SecondaryColor;")
    for i in sorted(indices):
        body.append(f"    gl_TexCoord[{i}] = gl_TextureMatrix[{i}] * gl_MultiTexCoord{i};")
    if "gl_FogFragCoord" in reads:
        body.append("    gl_FogFragCoord = abs((gl_ModelViewMatrix * gl_Vertex).z);")
    return ("// Generated: the fixed-function vertex processing the fragment stage reads.\n"
            "#version 110\n\nvoid main()\n{\n" + "\n".join(body) + "\n}\n")


def fragment_for(vertices: list) -> str:
    return ("// Generated: fixed-function fragment processing (the primary colour).\n"
            "#version 110\n\nvoid main()\n{\n    gl_FragColor = gl_Color;\n}\n")
