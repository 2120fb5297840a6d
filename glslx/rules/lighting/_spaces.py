"""The coordinate space of a vector: object or eye (not a rule).

GL 2.0 §2.11 ("Coordinate Transformations"): "Vertices, normals, and texture
coordinates are transformed before their coordinates are used to produce
an image ... object coordinates are transformed by the model-view matrix"
into eye coordinates, and normals by "the inverse transpose of the upper
leftmost 3x3 matrix taken from the model-view matrix" (``gl_NormalMatrix``).
§2.14.1: a light's position and spot direction are "transformed by the
model-view matrix" when they are specified, so ``gl_LightSource[i]`` holds
them in eye coordinates.

Known spaces: ``gl_Vertex`` and ``gl_Normal`` are in object space; a
product with the model-view matrix or with ``gl_NormalMatrix`` (its inverse
transpose) is in eye space, and so are ``gl_LightSource[i]``'s
``position``, ``spotDirection`` and ``halfVector``; a product with the
inverse (``gl_ModelViewMatrixInverse``) or the transpose takes eye
coordinates back to object space (piglit's ``norsetto-bumptbn_sh_fp.vert``
brings the light into object space this way).  Anything else (a user
uniform, an attribute, a varying, a product with a projection or user
matrix) is of unknown space: nothing is assumed about what the application
sends.
"""

from __future__ import annotations

from ...ast import nodes as ast
from ..dataflow import LIGHT_SOURCE, matrix_states

OBJECT, EYE = "object", "eye"
_OBJECT_BUILTINS = frozenset({"gl_Vertex", "gl_Normal"})
_EYE_LIGHT_FIELDS = frozenset({"position", "spotDirection", "halfVector"})
_SCALAR_RESULTS = frozenset({"dot", "length", "distance"})
#: Definitions followed at most this deep (the walk recurses): deeper is of unknown space.
_MAX_DEPTH = 150


class Spaces:
    def __init__(self, flow, trace, inputs=None):
        self.flow = flow
        self.trace = trace
        #: The space the previous stage of a linked program wrote each varying
        #: in, by name (:meth:`glslx.rules.upstream.Upstream.spaces`): a normal
        #: written as ``gl_Normal`` arrives in object space.
        self.inputs: dict[str, frozenset] = inputs or {}
        #: The inputs whose space came from :attr:`inputs`, by name.
        self.from_inputs: set[str] = set()
        self._input_symbols = set(trace.analysis.inputs) if self.inputs else set()
        self.memo: dict[int, frozenset] = {}
        self.active: set[int] = set()
        #: ``(node, left, right)`` of every difference of two vectors of different known spaces
        #: (a light or view vector between points of two spaces).
        self.mixes: list[tuple[ast.BinaryOp, frozenset, frozenset]] = []

    def of(self, node) -> frozenset:
        key = id(node)
        if key in self.memo:
            return self.memo[key]
        if key in self.active or len(self.active) >= _MAX_DEPTH:
            return frozenset()  # a cycle, or a chain too deep to follow: unknown space
        self.active.add(key)
        try:
            result = self._compute(node)
        finally:
            self.active.discard(key)
        self.memo[key] = result
        return result

    def _compute(self, node) -> frozenset:
        trace = self.trace
        if isinstance(node, ast.Identifier):
            symbol = trace.analysis.symbol_of.get(node)
            if symbol is not None and symbol.kind == "builtin":
                return frozenset({OBJECT}) if node.name in _OBJECT_BUILTINS else frozenset()
            if symbol is not None and symbol in self._input_symbols and symbol.name in self.inputs:
                self.from_inputs.add(symbol.name)
                return self.inputs[symbol.name]
            values = trace.definitions(node)
            return frozenset().union(*(self.of(v) for v in values)) if values else frozenset()
        if isinstance(node, ast.FieldAccess):
            base_type = trace.type(node.base)
            if base_type is not None and base_type.is_vector:
                return self.of(node.base)
            if LIGHT_SOURCE in self.flow.facts(node.base) and node.field in _EYE_LIGHT_FIELDS:
                return frozenset({EYE})
            return frozenset()
        if isinstance(node, (ast.UnaryOp, ast.PostfixOp)):
            return self.of(node.operand)
        if isinstance(node, ast.BinaryOp):
            return self._binary(node)
        if isinstance(node, ast.Conditional):
            return self.of(node.if_true) | self.of(node.if_false)
        if isinstance(node, ast.Constructor):
            return frozenset().union(*(self.of(a) for a in node.arguments)) if node.arguments else frozenset()
        if isinstance(node, ast.Call):
            from ...semantic.analysis import FunctionInfo

            callee = trace.analysis.callee_of.get(node)
            if isinstance(callee, FunctionInfo):
                returned = trace.returns.get(id(callee)) or []
                return frozenset().union(*(self.of(r) for r in returned)) if returned else frozenset()
            if node.callee.name in _SCALAR_RESULTS or node.callee.name.startswith(("texture", "shadow")):
                return frozenset()
            return frozenset().union(*(self.of(a) for a in node.arguments)) if node.arguments else frozenset()
        return frozenset()

    def _binary(self, node: ast.BinaryOp) -> frozenset:
        left_type, right_type = self.trace.type(node.left), self.trace.type(node.right)
        if left_type is None or right_type is None:
            return frozenset()
        if node.op == "*" and (left_type.is_matrix or right_type.is_matrix):
            matrix = node.left if left_type.is_matrix else node.right
            if left_type.is_matrix and right_type.is_matrix:
                return frozenset()
            states = matrix_states(self.flow.facts(matrix))
            if not left_type.is_matrix:  # v * M multiplies by the transpose
                states = {(inverted, not transposed) for inverted, transposed in states}
            # M and (M^-1)^T (gl_NormalMatrix) take object to eye coordinates;
            # M^-1 and M^T take eye coordinates back to object coordinates.
            spaces = {EYE if inverted == transposed else OBJECT for inverted, transposed in states}
            return frozenset(spaces) if len(spaces) == 1 else frozenset()
        if node.op in ("+", "-") and left_type.is_vector and right_type.is_vector:
            left, right = self.of(node.left), self.of(node.right)
            if node.op == "-" and len(left) == 1 and len(right) == 1 and left != right:
                self.mixes.append((node, left, right))
            return left | right
        if node.op in ("*", "/", "+", "-"):
            spaces = frozenset()
            if left_type.is_vector:
                spaces |= self.of(node.left)
            if right_type.is_vector and node.op != "/":
                spaces |= self.of(node.right)
            return spaces
        return frozenset()
