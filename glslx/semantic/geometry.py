"""The geometry stage of GL_EXT_geometry_shader4: ``varying in`` / ``varying out``.

GL_EXT_geometry_shader4 adds a geometry stage to GLSL 1.10/1.20, enabled
in the shader with ``#extension GL_EXT_geometry_shader4 : enable`` ("A new
preprocessor #define is added to the OpenGL Shading Language: #define
GL_EXT_geometry_shader4 1").  Its language additions, as the checker reads
them:

* "Geometry shaders ... use the storage qualifiers ``varying in`` and
  ``varying out``": ``varying in`` declares a per-vertex input, written by
  the vertex shader, ``varying out`` an output read by the fragment shader.
  They exist only in a geometry shader; in a vertex or fragment shader (or
  without the extension) they are errors (E430, E433).
* "Since a geometry shader operates on a set of vertices, each input varying
  variable needs to be declared as an array" (E431), "declared with a size
  of gl_VerticesIn or left unsized", and every such array has
  gl_VerticesIn elements: gl_VerticesIn is 1 (points), 2 (lines), 4 (lines
  with adjacency), 3 (triangles) or 6 (triangles with adjacency), the input
  primitive type the application sets with ``glProgramParameteriEXT``, so a
  literal size must be one of those and the same for every input (E432).
  An unsized input is "implicitly sized by gl_VerticesIn": it may be
  indexed with a variable, as the built-in ``gl_PositionIn[]`` ... may.
* Inputs are read-only (E105, as a fragment shader's varyings are).
* A plain ``varying`` in a geometry shader says neither direction; glslx
  reads it as ``varying out`` and warns (E435).
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..diagnostics import Label
from ..source import Span
from ..types import ERROR_TYPE, ArrayType, Type

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

EXTENSION = "GL_EXT_geometry_shader4"

#: gl_VerticesIn for each input primitive type (EXT_geometry_shader4, table
#: "Geometry shader input primitive types": POINTS 1, LINES 2,
#: LINES_ADJACENCY_EXT 4, TRIANGLES 3, TRIANGLES_ADJACENCY_EXT 6).
VERTICES_IN = {"points": 1, "lines": 2, "lines_adjacency": 4, "triangles": 3, "triangles_adjacency": 6}


def is_geometry_varying(words: tuple[str, ...]) -> Optional[str]:
    """``"in"`` / ``"out"`` for ``varying in`` / ``varying out`` qualifiers, else None."""
    if "varying" not in words:
        return None
    if "in" in words:
        return "in"
    if "out" in words:
        return "out"
    return None


def is_per_vertex_symbol(symbol, declarators=()) -> bool:
    """A geometry input array (``varying in`` or a built-in ``gl_*In[]``),
    or an array sized by gl_VerticesIn (its declarator in ``declarators``)."""
    if symbol is None:
        return False
    row = getattr(symbol, "row", None)
    if row is not None and getattr(row, "max_size", None) == "gl_VerticesIn":
        return True
    if getattr(symbol, "declaration", None) in declarators:
        return True
    qualifiers = getattr(symbol, "qualifiers", ()) or ()
    return "varying" in qualifiers and "in" in qualifiers


def geometry4_in_force(stage: str, extensions: frozenset) -> bool:
    """Whether a ``stage`` shader with ``extensions`` enabled is a geometry
    shader with GL_EXT_geometry_shader4 in force."""
    return stage == "geometry" and EXTENSION in extensions


class GeometryChecks:
    """Mixin of :class:`~glslx.semantic.checker.Checker`."""

    #: Declarators of arrays implicitly sized by gl_VerticesIn.
    per_vertex_declarators: set
    #: Whether this is a geometry shader with GL_EXT_geometry_shader4 in
    #: force (set once by the checker: :func:`geometry4_in_force`).
    geometry4: bool

    def geometry_varying_words(self, full: ast.FullySpecifiedType, words: tuple[str, ...]) -> bool:
        """Check ``varying in`` / ``varying out``; True when the pair is
        accepted (so the two storage words are no conflict, E040)."""
        direction = is_geometry_varying(words)
        if direction is None:
            return False
        word = f"varying {direction}"
        span = full.qualifiers[words.index(direction)].span if full.qualifiers else full.span
        if self.stage == "geometry":
            if EXTENSION in self.extensions:
                self.extension_used(EXTENSION, span, f"`{word}`")
                return True
            if self.at_least(150, None):
                return False  # GLSL 1.50 has in/out; `varying in` is E040 there
            self.error("E430", span, f"`{word}` is a feature of {EXTENSION}, which is not enabled",
                       help=f"add `#extension {EXTENSION} : enable` after the #version line")
            return True
        if direction == "out" and self.stage in ("vertex", "fragment") and "GL_EXT_gpu_shader4" in self.extensions:
            return False  # EXT_gpu_shader4's fragment outputs (E402 in a vertex shader): its own checks
        self.error("E433", span, f"`{word}` is not allowed in a {self.stage} shader",
                   help=f"`{word}` declares geometry-shader {'inputs' if direction == 'in' else 'outputs'}; "
                        f"write `varying` in a {self.stage} shader")
        return True

    def check_plain_geometry_varying(self, full: ast.FullySpecifiedType, words: tuple[str, ...]) -> None:
        """E435: ``varying`` alone in a geometry shader."""
        if self.geometry4 and "varying" in words and is_geometry_varying(words) is None:
            self.warning("E435", full.span, "`varying` alone in a geometry shader is read as `varying out`",
                         help="write `varying out` for an output, or `varying in name[]` for a per-vertex input")

    def geometry_input_type(self, declarator: ast.Declarator, words: tuple[str, ...], base: Type) -> Optional[Type]:
        """The type of a ``varying in`` declarator in a geometry shader
        (E431, E432), or of any array sized ``[gl_VerticesIn]`` there; None
        when the declarator is neither.

        A per-vertex input may itself be an array, one dimension more than
        the vertex shader's output: ``varying in float x[][2];`` reads the
        vertex shader's ``varying float x[2];`` (piglit's
        arb_geometry_shader4 ``2darray-basic``); GLSL 4.30 writes the same
        as ``in float x[][2];`` (arrays of arrays), which the translation to
        450 core emits."""
        if base.is_error:
            return None
        if not self.geometry4:
            sizes = declarator.array.sizes if declarator.array is not None else []
            if (self.stage == "geometry" and self.at_least(430, None) and words == ("in",) and len(sizes) == 2
                    and not isinstance(base, ArrayType)):
                inner = self.array_type(base, ast.ArraySpecifier(sizes[1:], declarator.array.span),
                                        allow_unsized=False)
                outer = self.constant_int(sizes[0], "an array size") if sizes[0] is not None else None
                return ERROR_TYPE if inner.is_error else ArrayType(inner, outer)
            return None
        is_input = is_geometry_varying(words) == "in"
        sizes = declarator.array.sizes if declarator.array is not None else []
        by_vertices = bool(sizes) and isinstance(sizes[0], ast.Identifier) and sizes[0].name == "gl_VerticesIn"
        if not is_input and not by_vertices:
            return None
        if isinstance(base, ArrayType) or declarator.array is None:
            if isinstance(base, ArrayType):
                return None  # `varying in vec4[3] x;` goes through the ordinary array checks
            self.error("E431", declarator.name_span, f"geometry input `{declarator.name}` must be an array",
                       help=f"declare `varying in {base} {declarator.name}[];` (one element per input vertex)")
            return ArrayType(base, None)
        element = base
        if len(sizes) == 2 and is_input:
            inner = self.array_type(base, ast.ArraySpecifier(sizes[1:], declarator.array.span),
                                    allow_unsized=False)
            if inner.is_error:
                return ERROR_TYPE
            element = inner
        elif len(sizes) > 2 or (len(sizes) == 2 and not is_input):
            return None  # arrays of arrays: the ordinary checks report them
        self.per_vertex_declarators.add(declarator)
        size_expr = sizes[0] if sizes else None
        if size_expr is None:
            return ArrayType(element, None)
        if by_vertices:
            self.expr(size_expr)
            return ArrayType(element, None)
        base = element
        size = self.constant_int(size_expr, "an array size")
        if size is None:
            return ArrayType(base, None)
        if size not in VERTICES_IN.values():
            self.error("E432", size_expr.span,
                       f"no input primitive has {size} vertices: `{declarator.name}` cannot have {size} elements",
                       help="size geometry inputs with `gl_VerticesIn`, leave them unsized, or use 1, 2, 3, 4 or 6")
            return ArrayType(base, None)
        first = getattr(self, "_geometry_input_size", None)
        if first is not None and first[0] != size:
            self.error("E432", size_expr.span,
                       f"`{declarator.name}` has {size} elements but an earlier geometry input has {first[0]}",
                       help="every geometry input has gl_VerticesIn elements: give them one size, or `[]`",
                       labels=[Label(first[1], f"sized {first[0]} here")])
        elif first is None:
            self._geometry_input_size = (size, size_expr.span)
        return ArrayType(base, size)

    def per_vertex_index(self, base: ast.Expr) -> bool:
        """Whether ``base`` (indexed with a variable) is a geometry input
        array, implicitly sized by gl_VerticesIn."""
        while isinstance(base, ast.Index):
            base = base.base
        if not isinstance(base, ast.Identifier):
            return False
        symbol = self.analysis.symbol_of.get(base)
        if self.stage == "geometry" and getattr(symbol, "is_global", False) and getattr(symbol, "storage", None) == "in":
            # GLSL 1.50 §4.3.4: geometry inputs are arrays sized by the input
            # layout ("in float foo[]; // size unknown until the input layout")
            return True
        return is_per_vertex_symbol(symbol, self.per_vertex_declarators)

    def geometry_input_written(self, symbol, node: ast.Identifier) -> Optional[tuple[str, Span, str, str]]:
        """E105 for a write to a ``varying in``."""
        qualifiers = symbol.qualifiers or ()
        if self.stage == "geometry" and "varying" in qualifiers and "in" in qualifiers:
            return ("E105", node.span, f"geometry input `{symbol.name}` is read-only",
                    "copy it into a local variable and modify the copy")
        return None

    def geometry_layout_declaration(self, decl: ast.QualifierDeclaration, words: list[str]) -> bool:
        """GLSL 1.50 §4.3.8: a geometry shader's "layout(triangles) in;" and
        "layout(triangle_strip, max_vertices = 60) out;" declare the
        primitive types and vertex count (what GL_EXT_geometry_shader4 takes
        from the API); glslx accepts them and does not check their values."""
        if self.stage != "geometry" or not self.at_least(150, 320) or decl.names:
            return False
        layouts = [q for q in decl.qualifiers if isinstance(q, ast.LayoutQualifier)]
        return bool(layouts) and words in (["in"], ["out"]) and len(layouts) + 1 == len(decl.qualifiers)

    def geometry_builtin_without_extension(self, node: ast.Identifier, rows) -> bool:
        """E430 for a GL_EXT_geometry_shader4 built-in used in a geometry
        shader that does not enable the extension."""
        if self.stage != "geometry":
            return False
        if not any(r.extension == EXTENSION and r.in_version(self.version) for r in rows):
            return False
        self.error("E430", node.span, f"`{node.name}` is a built-in of {EXTENSION}, which is not enabled",
                   help=f"add `#extension {EXTENSION} : enable` after the #version line")
        return True
