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
the generated source says so).  GLSL 1.10 §4.3.6: "The varying qualifier
can be used only with the data types float, vec2, vec3, vec4, mat2, mat3,
and mat4, or arrays of these", so an array varying is declared with the
size the fragment stage gives it and zeroed element by element (GLSL 1.10
has no array constructors).  An array the fragment stage declares without a
size is as large as its largest constant index plus one (§4.1.9: "If an
array is indexed with an expression that is not an integral constant
expression or passed as an argument to a function, then its size must be
declared before any such uses"; assigning or comparing whole arrays is 1.20
and wants a size too), so a fragment stage that compiles implies the size.
The generated stage declares such an array without a size as well and
writes exactly that many elements, so it implies the same size: both
stages match as declared (``in vec3 d[];`` / ``out vec3 d[];`` in the
desktop targets, which size arrays implicitly), and the ES 3.00 rewrite
(:mod:`.rewrite.implicit_arrays`) sizes both alike.
A zero matrix is ``matN(0.0)`` (§5.4.2: "If there is a single scalar
parameter to a matrix constructor, it is used to initialize all the
components on the matrix's diagonal, with the remaining components
initialized to 0.0").

Both are produced as GLSL 1.10 text and go through the same rewrites as the
user's stages, so they match the program's interface by construction.
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..types import ArrayType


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
    for name, type_, size, implicit, interpolation in _user_varyings_read(fragments):
        # GL_EXT_gpu_shader4 varyings keep their interpolation qualifier
        # (an integer one must be `flat` in both stages)
        qualifiers = "".join(f"{w} " for w in interpolation)
        if qualifiers or type_.is_integer_based:
            extensions.add("GL_EXT_gpu_shader4")
        dims = "" if size is None else "[]" if implicit else f"[{size}]"
        head.append(f"// `{name}`: no vertex stage wrote it (undefined in the original): zero\n"
                    f"{qualifiers}varying {type_} {name}{dims};\n")
        zero = f"{type_}({'0' if type_.is_integer_based else '0.0'})"
        if size is None:
            body.append(f"    {name} = {zero};")
        else:
            body.extend(f"    {name}[{i}] = {zero};" for i in range(size))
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
    """(name, element type, array size or None, whether no fragment shader
    gives the array a size, interpolation qualifiers) of each user varying a
    fragment shader reads.  An array's size is the one a fragment shader
    declares, else the largest constant index any of them uses plus one
    (§4.1.9; the link check L024 holds the two together)."""
    found = {}
    sizes: dict[str, int] = {}
    declared: set[str] = set()
    for front in fragments:
        for symbol in front.analysis.user_globals("varying"):
            type_ = symbol.type
            if isinstance(type_, ArrayType):
                used = front.analysis.max_index.get(symbol)
                size = type_.size if type_.size is not None else (used[0] + 1 if used else 0)
                sizes[symbol.name] = max(sizes.get(symbol.name, 0), size)
                if type_.size is not None:
                    declared.add(symbol.name)
            if any(use.is_read for use in symbol.uses):
                interpolation = tuple(w for w in symbol.qualifiers if w in ("flat", "noperspective"))
                found.setdefault(symbol.name, (type_, interpolation))
    out = []
    for name, (type_, interpolation) in sorted(found.items()):
        if isinstance(type_, ArrayType):
            out.append((name, type_.element, max(sizes[name], 1), name not in declared, interpolation))
        else:
            out.append((name, type_, None, False, interpolation))
    return out


def fragment_for(vertices: list) -> str:
    return ("// Generated: fixed-function fragment processing (the primary colour).\n"
            "#version 110\n\nvoid main()\n{\n    gl_FragColor = gl_Color;\n}\n")
