"""Expressions that select part of a value: struct fields, swizzles,
indexing and ``.length()``.

GLSL 1.10 §5.5 (vector components), §5.6 (matrix components), §5.7
(structure and array operations); 1.20 §5.7 adds ``.length()`` of arrays.
A mixin of :class:`~glslx.semantic.checker.Checker`, beside
:class:`~glslx.semantic.exprs.ExpressionChecks`.
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..ast.visit import selected_from
from ..source import Span
from ..types import ERROR_TYPE, INT, ArrayType, StructType, Type, vector_of
from .exprs import _MAX_REMEMBERED, _describe

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

_SWIZZLE_SETS = ("xyzw", "rgba", "stpq")
#: Swizzle name -> (component indices, the largest index), for names of one
#: component set and at most four letters (valid on a vector that large).
_SWIZZLES: dict[str, tuple[tuple[int, ...], int]] = {}


class AccessChecks:
    """Mixin of :class:`~glslx.semantic.checker.Checker`."""

    def expr_FieldAccess(self, node: ast.FieldAccess) -> Type:
        base = self.expr(node.base)
        if base.is_error:
            return ERROR_TYPE
        name = node.field
        if isinstance(base, StructType):
            # 1.10 §5.5: "The fields of a structure are accessed using the period."
            field = base.field_type(name)
            if field is None:
                help, fix = self.field_help(node, base)
                self.error("E108", node.span, f"struct `{base.name}` has no field `{name}`", help=help, fix=fix)
                return ERROR_TYPE
            if node.base in self.constant_nodes:
                value = self.value_of(node.base)
                if value is not None:
                    self.fold(node, "fold_field", value, name)
                else:
                    self.constant_nodes.add(node)
            return field
        if base.is_vector or (base.is_scalar and self.at_least(420, None)):
            return self.swizzle(node, base, name)
        if base.is_array and name == "length":
            self.error("E077", node.span, "`length` is a method: write `.length()`",
                       help="add the parentheses")
            return ERROR_TYPE
        self.error("E109", node.span, f"{_describe(base)} has no fields; `.{name}` needs a struct or a vector",
                   help="index matrices and arrays with `[]`; swizzles work on vectors only")
        return ERROR_TYPE

    def swizzle(self, node: ast.FieldAccess, base: Type, name: str) -> Type:
        """1.10 §5.5: "The component names x, y, z, w [r, g, b, a / s, t, p,
        q] ... The component names can be used to select up to 4 components
        ... it is illegal to mix component names from different sets ... It
        is illegal to use a component beyond the vector's size."""
        known = _SWIZZLES.get(name)
        if known is not None and known[1] < base.components:
            indices = known[0]
        else:
            indices = self.swizzle_indices(node, base, name)
            if indices is None:
                return ERROR_TYPE
        result = vector_of(base.base, len(indices))
        if node.base in self.constant_nodes:
            value = self.value_of(node.base)
            if value is not None:
                self.fold(node, "fold_swizzle", value, indices, result)
            else:
                self.constant_nodes.add(node)
        return result

    def swizzle_indices(self, node: ast.FieldAccess, base: Type, name: str) -> Optional[tuple[int, ...]]:
        """The component indices of swizzle ``name`` on ``base``, or ``None``
        after reporting why it is none (E107)."""
        letters = next((s for s in _SWIZZLE_SETS if name and all(ch in s for ch in name)), None)
        if letters is None:
            mixed = all(any(ch in s for s in _SWIZZLE_SETS) for ch in name)
            self.error("E107", node.span,
                       f"`.{name}` mixes component sets" if mixed else f"`.{name}` is not a swizzle of a {base}",
                       help="use components from one set: xyzw, rgba or stpq")
            return None
        if len(name) > 4:
            self.error("E107", node.span, f"swizzle `.{name}` selects more than 4 components",
                       help="select at most 4 components, or use a constructor")
            return None
        indices = tuple(letters.index(ch) for ch in name)
        if len(_SWIZZLES) < _MAX_REMEMBERED:
            _SWIZZLES[name] = (indices, max(indices))
        size = base.components
        if max(indices) >= size:
            bad = name[[i >= size for i in indices].index(True)]
            help, fix = self.swizzle_help(node, base, name, letters)
            self.error("E107", node.span, f"component `{bad}` is outside a {base}", help=help, fix=fix)
            return None
        return indices

    def expr_Index(self, node: ast.Index) -> Type:
        """1.10 §5.7: arrays, vectors and matrices are indexed with "an
        integral expression"; "Indexing an array with a constant integral
        expression greater than or equal to its declared size is an error"
        (and "indexing with a negative constant expression")."""
        base = self.expr(node.base)
        index_type = self.expr(node.index)
        if base.is_error:
            return ERROR_TYPE
        if isinstance(base, ArrayType):
            result, size = base.element, base.size
        elif base.is_vector:
            result, size = base.component_type, base.components
        elif base.is_matrix:
            result, size = base.column_type, base.cols
        else:
            self.error("E110", node.span, f"{_describe(base)} cannot be indexed",
                       help="only arrays, vectors and matrices take `[]`")
            return ERROR_TYPE
        if index_type.is_error:
            return result
        if not (index_type.is_scalar and index_type.is_integer_based):
            self.error("E111", node.index.span, f"an index must be a scalar int, not {_describe(index_type)}",
                       help="convert the index with int(...)")
            return ERROR_TYPE
        constant = node.index in self.constant_nodes
        value = self.value_of(node.index) if constant else None
        index = None
        if value is not None:
            try:
                index = int(value.data[0])
            except (AttributeError, IndexError, TypeError, ValueError):
                index = None
        if index is not None:
            limit = size
            if isinstance(base, ArrayType) and size is None:
                limit = self.unsized_limit(node.base)
            if index < 0 or (limit is not None and index >= limit):
                self.error("E112", node.index.span, f"index {index} is out of range for a {base}"
                           if size is not None or limit is None else
                           f"index {index} is out of range: `{self.root_name(node.base)}` can have at most {limit} elements",
                           help=f"use an index from 0 to {limit - 1}" if limit else "use a non-negative index")
                return ERROR_TYPE
            if isinstance(base, ArrayType) and size is None:
                self.note_unsized_index(node.base, index, node.index.span)
        elif isinstance(base, ArrayType) and size is None and not constant and not self.per_vertex_index(node.base):
            # 1.10 §4.1.9: "If an array is indexed with an expression that is
            # not an integral constant expression ... then its size must be
            # declared before any such references."
            self.error("E031", node.span, f"`{self.root_name(node.base)}` has no size yet and is indexed with a variable",
                       help="declare the array with a size before indexing it with a non-constant expression")
            return ERROR_TYPE
        if not constant and base.is_array and base.element.contains_sampler and not (self.es and self.number == 100):
            # 1.30 §4.1.7: "Samplers aggregated into arrays within a shader ...
            # can only be indexed with integral constant expressions";
            # earlier versions leave it undefined (Mesa warns).  ES 1.00
            # allows loop indices too (Appendix A §5: E439, glslx.semantic.limitations).
            report = self.error if self.at_least(130, 300) else self.warning
            report("E116", node.index.span, "sampler arrays should be indexed with constant expressions",
                         help="use a constant index; dynamic sampler indexing is not portable")
        if node.base in self.constant_nodes and constant:
            bv = self.value_of(node.base)
            if bv is not None and index is not None:
                self.fold(node, "fold_index", bv, index)
            else:
                self.constant_nodes.add(node)
        return result

    def root_name(self, node: ast.Expr) -> str:
        return getattr(selected_from(node), "name", "array")

    def unsized_limit(self, base: ast.Expr) -> Optional[int]:
        """The bound of an unsized built-in array (gl_TexCoord: "at most
        gl_MaxTextureCoords")."""
        if isinstance(base, ast.Identifier):
            symbol = self.analysis.symbol_of.get(base)
            row = getattr(symbol, "row", None)
            if row is not None and getattr(row, "max_size", None):
                from .scope import unsized_builtin_bound
                return unsized_builtin_bound(row, self.version)
        return None

    def note_unsized_index(self, base: ast.Expr, index: int, span: Span) -> None:
        if isinstance(base, ast.Identifier):
            symbol = self.analysis.symbol_of.get(base)
            if symbol is not None:
                old = self.max_index.get(symbol)
                if old is None or index > old[0]:
                    self.max_index[symbol] = (index, span)

    def expr_MethodCall(self, node: ast.MethodCall) -> Type:
        """1.20 §5.9? / §4.1.9: "The length of an array can be obtained with
        the length method: a.length()" - an int constant; GLSL 1.10 and ES
        1.00 have no methods."""
        base = self.expr(node.base)
        for arg in node.arguments:
            self.expr(arg)
        if base.is_error:
            return ERROR_TYPE
        if node.method != "length" or node.arguments:
            self.error("E077", node.span, f"`.{node.method}()` is not a method",
                       help="the only method is `.length()` on arrays")
            return ERROR_TYPE
        if not base.is_array:
            self.error("E077", node.span, f"`.length()` needs an array, not {_describe(base)}",
                       help="vectors and matrices have a fixed size; write it as a literal")
            return ERROR_TYPE
        if not self.at_least(120, 300):
            self.error("E077", node.span, f"`.length()` needs GLSL 1.20 (this is {self.version})",
                       help="write the array size as a constant")
            return ERROR_TYPE
        if base.size is None and self.per_vertex_index(node.base):
            # GL_EXT_geometry_shader4: a geometry input is implicitly sized by
            # gl_VerticesIn, a constant whose value the API sets
            self.constant_nodes.add(node)
            return INT
        if base.size is None:
            self.error("E031", node.span, "`.length()` of an array that has no size",
                       help="declare the array with a size")
            return ERROR_TYPE
        self.fold_literal(node, base.size, INT)
        return INT
