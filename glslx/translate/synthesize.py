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

A user ``varying`` the fragment stage reads has no value from
fixed-function vertex processing (GLSL 1.10 §4.3.6: varyings are computed
by the vertex shader); its value in the original is undefined.  A modern
target does not link a fragment input without a matching vertex output,
so the generated vertex shader declares it and writes zero (a comment in
the generated source says so).  Arrays are not written this way: their
translation fails glslx's own link check (M015) instead.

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
    head = []
    extensions = set()
    for name, type_, interpolation in _user_varyings_read(fragments):
        # GL_EXT_gpu_shader4 varyings keep their interpolation qualifier
        # (an integer one must be `flat` in both stages)
        qualifiers = "".join(f"{w} " for w in interpolation)
        if qualifiers or type_.is_integer_based:
            extensions.add("GL_EXT_gpu_shader4")
        head.append(f"// `{name}`: no vertex stage wrote it (undefined in the original): zero\n"
                    f"{qualifiers}varying {type_} {name};\n")
        zero = "0" if type_.is_integer_based else "0.0"
        body.append(f"    {name} = {type_}({zero});")
    if "gl_Color" in reads:
        body.append("    gl_FrontColor = gl_Color;")
    if "gl_SecondaryColor" in reads:
        body.append("    gl_FrontSecondaryColor = gl_SecondaryColor;")
    for i in sorted(indices):
        body.append(f"    gl_TexCoord[{i}] = gl_TextureMatrix[{i}] * gl_MultiTexCoord{i};")
    if "gl_FogFragCoord" in reads:
        body.append("    gl_FogFragCoord = abs((gl_ModelViewMatrix * gl_Vertex).z);")
    directives = "".join(f"#extension {e} : enable\n" for e in sorted(extensions))
    return ("// Generated: the fixed-function vertex processing the fragment stage reads.\n"
            "#version 110\n" + directives + "\n" + "".join(head) + "void main()\n{\n" + "\n".join(body) + "\n}\n")


def _user_varyings_read(fragments: list) -> list:
    """(name, type, interpolation qualifiers) of each non-array user varying
    a fragment shader reads."""
    found = {}
    for front in fragments:
        for symbol in front.analysis.user_globals("varying"):
            if any(use.is_read for use in symbol.uses) and "[" not in str(symbol.type):
                interpolation = tuple(w for w in symbol.qualifiers if w in ("flat", "noperspective"))
                found.setdefault(symbol.name, (symbol.type, interpolation))
    return sorted((name, t, interp) for name, (t, interp) in found.items())


def fragment_for(vertices: list) -> str:
    return ("// Generated: fixed-function fragment processing (the primary colour).\n"
            "#version 110\n\nvoid main()\n{\n    gl_FragColor = gl_Color;\n}\n")
