"""The facts of operators, constructors and built-in calls, for the
data-flow evaluator of :mod:`glslx.rules.flow_eval` (not a rule).

:class:`OperatorFacts` is the half of the evaluator that says what one
node makes of the facts of its operands (a swizzle, a product with a
matrix, a sum, a ``dot``, ``normalize`` ...); the evaluator itself walks
statements, expressions, calls and struct members.
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..ast.compare import structurally_equal
from ..semantic.analysis import Symbol
from .dataflow import (
    _EMPTY,
    _LENGTHS,
    _POSITIONS,
    _PROJECTIVE_FACTS,
    _ROLE_FACTS,
    CLIP_MATRIX,
    CLIP_SPACE,
    DIRECT,
    DIVIDED_IN_PLACE,
    FIELDS,
    INTERPOLATED,
    INVERSE_LENGTH,
    LAMBERT,
    LENGTH,
    LIGHT_DIRECTION,
    LIGHT_SOURCE,
    MATRIX,
    NORMAL,
    NORMALIZED,
    POSITION_DIVIDED,
    POSITION_HOMOGENEOUS,
    POSITION_W,
    POSITION_W_RECIPROCAL,
    POSITION_W_UNKNOWN,
    POSITION_XYZ,
    PROJECTIVE,
    SQUARED_LENGTH,
    THROUGH_MATRIX,
    TRANSFORMED_BY_MODELVIEW,
    TRANSFORMED_BY_NORMAL_MATRIX,
    XYZ,
    DotUse,
    Facts,
    Flow,
    MatrixProduct,
    carried,
    direct_inputs_of,
    is_position,
    lamberts_of,
    matrix_states,
)

_CLAMPS_AT_ZERO = frozenset({"abs", "smoothstep"})
_TEXTURE_PREFIXES = ("texture", "shadow")


def _is_float_vector(symbol: Symbol, sizes=(3, 4)) -> bool:
    t = symbol.type
    return t.is_vector and t.is_float_based and getattr(t, "size", 0) in sizes


class OperatorFacts:
    """What operators, constructors and built-in calls make of their
    operands' facts; mixed into the evaluator, whose ``type``,
    ``constant``, ``seeds`` and bounds it reads."""

    def field(self, node: ast.FieldAccess, base: Facts, record: Flow) -> Facts:
        base_type = self.type(node.base)
        if base_type.is_struct:
            if LIGHT_SOURCE in base and node.field == "position":
                return carried(base) | {LIGHT_DIRECTION}
            return carried(base)
        if not base_type.is_vector:
            return carried(base)
        return self.swizzle(node, base, base_type.size, node.field, record)

    def swizzle(self, node, base: Facts, size: int, components: str, record: Flow) -> Facts:
        if not base:
            return _EMPTY
        count = len(components)
        # One component of a normal or a light direction is a number, not a
        # direction (``0.5 + 0.5 * n.y`` blends a hemisphere's colours).
        facts = set(carried(base)) | (base & _ROLE_FACTS if count >= 2 else _EMPTY)
        if count == size:
            facts |= base
        elif count >= 2:  # `p.xyz`, `uv.xy`: still the input's vector (one component is a number)
            facts |= _directs(base)
        if POSITION_HOMOGENEOUS in base and size == 4:
            if count >= 2 and not set(components) & set("wqa"):
                if DIVIDED_IN_PLACE in base:  # its xyz were divided by its w: a point in ordinary form
                    facts = (facts - {POSITION_HOMOGENEOUS, POSITION_W_UNKNOWN, DIVIDED_IN_PLACE}) | {POSITION_DIVIDED}
                    return frozenset(facts - _PROJECTIVE_FACTS)
                facts |= {POSITION_XYZ, (XYZ, node)} | (base & _PROJECTIVE_FACTS)
                if POSITION_W_UNKNOWN in base and id(node) not in self.written_only:  # a read, not `p.xyz = ...`
                    record.position_swizzles[node] = record.position_swizzles.get(node, frozenset()) | base
            elif components in ("w", "a", "q"):
                facts.add(POSITION_W)
        elif POSITION_XYZ in base and count == size:
            facts.add(POSITION_XYZ)
        return frozenset(facts)

    # -- operators --------------------------------------------------------
    def binary(self, node: ast.BinaryOp, left: Facts, right: Facts, record: Flow) -> Facts:
        op = node.op
        if not left and not right and op != "*":
            return _EMPTY  # what every branch below gives: only a product with a matrix records an event
        tags = carried(left) | carried(right)
        if op in ("<", ">", "<=", ">="):
            # A comparison of a Lambert cosine with a constant guards it
            # (``if (d > 0.0)``, ``d < 0.0 ? 0.0 : d``).
            for value, other in ((left, node.right), (right, node.left)):
                if self.constant(other) is not None:
                    record.clamped |= lamberts_of(value)
            return frozenset()
        if op in ("==", "!=", "&&", "||", "^^"):
            return frozenset()
        left_type, right_type = self.type(node.left), self.type(node.right)
        if op == "*":
            if left_type.is_matrix and right_type.is_vector:
                return self.product(node, left, right, left_type, vector_first=False, record=record)
            if left_type.is_vector and right_type.is_matrix:
                return self.product(node, right, left, right_type, vector_first=True, record=record)
            if left_type.is_matrix or right_type.is_matrix:
                if CLIP_MATRIX in left or CLIP_MATRIX in right:  # a product with a projection projects
                    return tags | {CLIP_MATRIX}
                return tags
            if POSITION_W_RECIPROCAL in left | right and POSITION_XYZ in left | right:
                return self.divide_position(left | right, tags, record)
            for vector, vector_type, scale in ((left, left_type, right), (right, right_type, left)):
                if vector_type.is_vector and INVERSE_LENGTH in scale:
                    return (vector - _LENGTHS - {POSITION_W_RECIPROCAL}) | carried(scale) | {NORMALIZED}
            return _arithmetic(left, right, left_type, right_type)
        if op == "/":
            if POSITION_W in right:
                if POSITION_XYZ in left or _xyz_of(left):
                    return self.divide_position(left, tags, record)
                if POSITION_HOMOGENEOUS in left:
                    return (left - {POSITION_W_UNKNOWN}) | {DIVIDED_IN_PLACE}
                return tags | {POSITION_W_RECIPROCAL}
            if LENGTH in right:
                if not left_type.is_vector:
                    value = self.constant(node.left)
                    return tags | {INVERSE_LENGTH} if value == 1.0 else tags
                return (left - _LENGTHS) | {NORMALIZED}
            return (left - {NORMALIZED} - _scalar_positions(left_type, right_type)) | carried(right)
        if op in ("+", "-"):
            if left_type.is_vector and right_type.is_vector:
                for value in (left, right):
                    if POSITION_XYZ in value:  # the point itself, combined with another vector
                        record.as_point |= _xyz_of(value)
            if op == "-" and left_type.is_vector and self.points_away(left, right, node.right):
                return (tags | (left & {LIGHT_DIRECTION})) | {LIGHT_DIRECTION}
            if op == "-" and is_position(left) and is_position(right):
                return tags
            both = _arithmetic(left, right, left_type, right_type)
            if left_type.is_vector and right_type.is_vector and is_position(left) != is_position(right):
                # A point moved by a vector is a point: ``p + n * h`` displaces
                # the vertex along its normal (or biases a shadow lookup), and
                # the sum is no normal nor light direction.
                point = left if is_position(left) else right
                return both - (_ROLE_FACTS - point)
            if left_type.is_scalar or right_type.is_scalar:
                # A vector moved along (1, 1, 1) is no longer a direction:
                # ``n * 0.5 + 0.5`` is a colour made from a normal.
                both -= _ROLE_FACTS
            return both
        return tags

    def points_away(self, left: Facts, right: Facts, right_node: ast.Expr) -> bool:
        """``lightpos - vertexpos``: a fixed point minus the surface point (the
        caller has made sure the left operand is a vector: ``1.0 - v`` is a
        complement, no point minus the surface point)."""
        if is_position(left) or INTERPOLATED in left or NORMAL in right or LIGHT_DIRECTION in right:
            return False
        if is_position(right) and PROJECTIVE not in right:
            return True
        # Fragment stage: the surface point arrives as an interpolated vec3/vec4.
        right_type = self.type(right_node)
        return (self.stage == "fragment" and INTERPOLATED in right and right_type.is_vector
                and right_type.is_float_based and right_type.size in (3, 4)
                and not any(isinstance(f, tuple) and f[0] == LAMBERT for f in right))

    def divide_position(self, value: Facts, tags: Facts, record: Flow) -> Facts:
        record.divided |= _xyz_of(value)
        return (value - {POSITION_XYZ, POSITION_W_RECIPROCAL, POSITION_W}) | tags | {POSITION_DIVIDED}

    def product(self, node, matrix: Facts, vector: Facts, matrix_type, *, vector_first: bool, record: Flow) -> Facts:
        event = MatrixProduct(node, matrix, vector, vector_first)
        record.products.append(event)
        facts = set(carried(matrix) | carried(vector)) | {THROUGH_MATRIX} | _directs(vector)
        states = event.states
        if (True, True) in states:
            facts |= {NORMAL, TRANSFORMED_BY_NORMAL_MATRIX}
            record.normal_inputs |= {s for s in direct_inputs_of(vector) if self.is_role_input(s)}
        if NORMAL in vector:
            facts.add(NORMAL)
            if states - {(True, True)}:
                facts.add(TRANSFORMED_BY_MODELVIEW)
        if LIGHT_DIRECTION in vector:
            facts.add(LIGHT_DIRECTION)
        if POSITION_HOMOGENEOUS in vector and matrix_type.cols == 4 and NORMAL not in vector:
            facts |= {POSITION_HOMOGENEOUS, POSITION_W_UNKNOWN} | (vector & _PROJECTIVE_FACTS)
            if states:
                facts.add(TRANSFORMED_BY_MODELVIEW)
            else:
                facts.add(PROJECTIVE)
                if CLIP_MATRIX in matrix:
                    facts.add(CLIP_SPACE)
        return frozenset(facts)

    def is_role_input(self, symbol: Symbol) -> bool:
        return symbol in self.inputs and _is_float_vector(symbol)

    # -- constructors and calls -----------------------------------------------
    def constructor(self, node: ast.Constructor, args: list[Facts], record: Flow) -> Facts:
        result_type = self.type(node)
        tags = frozenset().union(*(carried(a) for a in args)) if args else frozenset()
        if result_type.is_matrix:
            if len(args) == 1 and self.type(node.arguments[0]).is_matrix:
                return args[0]
            return tags
        if result_type.is_scalar:
            return args[0] if len(args) == 1 else tags
        if not result_type.is_vector or not args:
            return tags
        first_type = self.type(node.arguments[0])
        if len(args) == 1 and first_type.is_vector:
            if first_type.size == result_type.size:
                return args[0]
            if first_type.size > result_type.size:
                return self.swizzle(node, args[0], first_type.size, "xyzw"[: result_type.size], record)
        if len(args) == 1:
            return tags
        union = frozenset().union(*args)
        facts = set(tags) | (union & {NORMAL, LIGHT_DIRECTION, TRANSFORMED_BY_NORMAL_MATRIX, TRANSFORMED_BY_MODELVIEW})
        if (len(args) == 2 and result_type.size == 4 and first_type.is_vector and first_type.size == 3
                and args[0] & {POSITION_DIVIDED, POSITION_XYZ}):
            facts.add(POSITION_HOMOGENEOUS)  # vec4(p, 1.0): back to homogeneous form
        if result_type.size == 4 and first_type.is_vector:
            # vec4(p, 1.0), vec4(p.xy, 0.0, 1.0): the input p is the vector's point part (its role may be a position)
            facts |= _directs(args[0])
        return frozenset(facts)

    def builtin_call(self, node: ast.Call, name: str, args: list[Facts], tags: Facts, record: Flow) -> Facts:
        if name == "normalize" and args:
            if POSITION_XYZ in args[0]:
                # normalize(p.xyz) is the direction from the eye (the origin of
                # eye space) to the point: dividing by w > 0 would not change it.
                record.as_direction |= _xyz_of(args[0])
            return (args[0] - _POSITIONS - _PROJECTIVE_FACTS - {LENGTH, POSITION_W_UNKNOWN}) | {NORMALIZED}
        if name == "faceforward" and args:
            return args[0]
        if name in ("dot", "length", "distance"):
            for value in args:
                if POSITION_XYZ in value:  # a distance or a plane offset: the w matters
                    record.as_point |= _xyz_of(value)
        if name == "dot" and len(args) == 2:
            return self.dot(node, args[0], args[1], tags, record)
        if name in ("length", "distance"):
            return tags | {LENGTH}
        if name == "sqrt" and args and SQUARED_LENGTH in args[0]:
            return tags | {LENGTH}
        if name == "inversesqrt" and args and SQUARED_LENGTH in args[0]:
            return tags | {INVERSE_LENGTH}
        if name == "ftransform":
            return frozenset({POSITION_HOMOGENEOUS, POSITION_W_UNKNOWN, PROJECTIVE, CLIP_SPACE, THROUGH_MATRIX})
        if name in ("inverse", "transpose") and args:
            flip = (lambda inv, tr: (not inv, tr)) if name == "inverse" else (lambda inv, tr: (inv, not tr))
            return carried(args[0]) | {(MATRIX, *flip(inv, tr)) for inv, tr in matrix_states(args[0])}
        if name.startswith(_TEXTURE_PREFIXES):
            return frozenset()
        if name in ("max", "clamp") and len(args) >= 2:
            self.clamp(node, args, record)
            return frozenset().union(*args) - {NORMALIZED} - _matrices(frozenset().union(*args))
        if name in _CLAMPS_AT_ZERO and args:
            record.clamped |= lamberts_of(args[-1])
            return tags
        if name in ("min", "mix") and args:
            union = frozenset().union(*args)
            return (union & (_ROLE_FACTS | _POSITIONS)) | tags
        return tags

    def dot(self, node: ast.Call, left: Facts, right: Facts, tags: Facts, record: Flow) -> Facts:
        if structurally_equal(node.arguments[0], node.arguments[1]):
            record.dots.append(DotUse(node, left, right))
            return tags | {SQUARED_LENGTH}
        # A directional light: a normal dotted with a fixed direction (a
        # uniform or a constant vector, possibly normalised).
        if NORMAL in left and self.fixed_direction(right, node.arguments[1]):
            right = right | {LIGHT_DIRECTION} | self.unit_constant(node.arguments[1])
        elif NORMAL in right and self.fixed_direction(left, node.arguments[0]):
            left = left | {LIGHT_DIRECTION} | self.unit_constant(node.arguments[0])
        use = DotUse(node, left, right)
        record.dots.append(use)
        for one, other in ((left, right), (right, left)):
            if LIGHT_DIRECTION in one and LIGHT_DIRECTION not in other:
                record.normal_inputs |= {s for s in direct_inputs_of(other) if self.is_role_input(s)}
        return tags | {(LAMBERT, node)} if use.is_lambert else tags

    def fixed_direction(self, facts: Facts, node: ast.Expr) -> bool:
        """A vec3 the same for every vertex and fragment that went through no
        matrix and is not a point: a uniform or constant direction (its facts
        are at most :data:`NORMALIZED`)."""
        if facts - {NORMALIZED} or not facts <= {NORMALIZED}:
            return False
        t = self.type(node)
        return t.is_vector and t.is_float_based and getattr(t, "size", 0) == 3

    def unit_constant(self, node: ast.Expr) -> Facts:
        """{NORMALIZED} for a constant vector of length 1 (``vec3(0.0, 0.0, 1.0)``)."""
        value = self.analysis.constants.get(node)
        try:
            length = sum(float(x) * float(x) for x in value.data) ** 0.5 if value is not None else 0.0
        except (TypeError, ValueError, AttributeError):
            return _EMPTY
        return frozenset({NORMALIZED}) if abs(length - 1.0) < 1e-3 else _EMPTY

    def clamp(self, node: ast.Call, args: list[Facts], record: Flow) -> None:
        """``max(x, 0.)``/``max(0., x)``/``clamp(x, 0., 1.)``: clamping at (or above) zero."""
        name = node.callee.name
        if name == "clamp":
            low = self.constant(node.arguments[1])
            if low is not None and low >= 0.0:
                record.clamped |= lamberts_of(args[0])
            return
        for value, other in ((args[0], node.arguments[1]), (args[1], node.arguments[0])):
            bound = self.constant(other)
            if bound is not None and bound >= 0.0:
                record.clamped |= lamberts_of(value)



#: What a sum, difference or product no longer is: unit length, a ``.w`` or
#: its reciprocal, a length.
_NOT_KEPT_BY_ARITHMETIC = frozenset({NORMALIZED, POSITION_W, POSITION_W_RECIPROCAL}) | _LENGTHS
_NOT_KEPT_WITH_A_SCALAR = _NOT_KEPT_BY_ARITHMETIC | _POSITIONS | {POSITION_W_UNKNOWN, DIVIDED_IN_PLACE} | _PROJECTIVE_FACTS


def _arithmetic(left: Facts, right: Facts, left_type, right_type) -> Facts:
    """The facts of ``left + right``, ``left - right`` or ``left * right``
    (no matrix operand): the union, less what arithmetic does not keep
    (:func:`_scalar_positions`, the facts of ``_NOT_KEPT_BY_ARITHMETIC``) and
    less the model-view matrix tags."""
    if not left and not right:
        return _EMPTY
    key = (left, right, left_type.is_scalar or right_type.is_scalar)
    known = _ARITHMETIC.get(key)
    if known is None:
        if len(_ARITHMETIC) > 4096:
            _ARITHMETIC.clear()
        both = (left | right) - (_NOT_KEPT_WITH_A_SCALAR if key[2] else _NOT_KEPT_BY_ARITHMETIC)
        matrices = _matrices(both)
        known = _ARITHMETIC[key] = both - matrices if matrices else both
    return known


#: Memo of :func:`_arithmetic` by (left facts, right facts, whether an operand is a scalar).
_ARITHMETIC: dict[tuple, Facts] = {}


def _scalar_positions(left_type, right_type) -> frozenset:
    """Position facts lost in arithmetic with a scalar: ``(gl_Vertex + 1.0) / 2.0``
    is a texture coordinate or a colour made from a point, not a point."""
    if left_type.is_scalar or right_type.is_scalar:
        return _POSITIONS | {POSITION_W_UNKNOWN} | _PROJECTIVE_FACTS
    return frozenset()


def _fields(facts: Facts) -> frozenset:
    """The :data:`FIELDS` facts of a whole struct value."""
    if not facts:
        return _EMPTY
    known = _FIELDS_OF.get(facts)
    if known is None:
        if len(_FIELDS_OF) > 4096:
            _FIELDS_OF.clear()
        known = _FIELDS_OF[facts] = frozenset(f for f in facts if isinstance(f, tuple) and f[0] == FIELDS) or _EMPTY
    return known


#: Memo of :func:`_fields` (a value's facts are looked at for fields at every assignment).
_FIELDS_OF: dict[Facts, frozenset] = {}


def _directs(facts: Facts) -> set:
    """The :data:`DIRECT` tags of a vector, which a product with a matrix keeps
    (``M * n`` is the input ``n`` transformed; the matrix's inputs are not kept)."""
    return {f for f in facts if isinstance(f, tuple) and f[0] == DIRECT}


def _matrices(facts: Facts) -> set:
    return {f for f in facts if isinstance(f, tuple) and f[0] == MATRIX}


def _xyz_of(facts: Facts) -> set[ast.Node]:
    return {f[1] for f in facts if isinstance(f, tuple) and f[0] == XYZ}
