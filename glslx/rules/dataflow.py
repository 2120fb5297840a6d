"""What each value of a shader is derived from: the data flow behind the lecture rules.

The lecture's advice is about *kinds* of values, not spellings: "Store a
position in space as a vec3 unless you are gl_Vertex, gl_Position ...";
"we store a normal vector in a vec3, and we generally make sure it has length
1"; "the normal matrix" is "the transpose of the inverse" of the model/view
matrix's upper-left 3x3; "we do Lambertian illumination by multiplying the
surface color by the maximum of the Lambert cosine and zero".  This module
computes, for every expression, a set of abstract *facts* (:data:`NORMAL`,
:data:`LIGHT_DIRECTION`, :data:`NORMALIZED`, ...) and records the events the
rules judge (every ``dot``, every matrix-vector product, every ``.xyz`` of a
homogeneous position).

Choices, made to keep false positives low:

* **Flow-insensitive per variable.**  A local variable's facts are the union
  of the facts of every value assigned to it anywhere in its function
  (initialiser, ``=``, ``op=``, ``out`` arguments), iterated to a fixed
  point.  ``vec3 n = gl_Normal; n = normalize(n);`` makes ``n`` both
  :data:`NORMAL` and :data:`NORMALIZED`, so a ``dot`` on it is not flagged
  even where it comes before the ``normalize``: the rules only report what
  holds on every assignment.  Facts are "may" facts; the rules flag a
  missing fact (not normalised, not clamped, not divided) only when no
  assignment supplies it.
* **Context-sensitive calls.**  A call into a user function evaluates its
  body with the facts of the actual arguments (memoised by arguments; GLSL
  forbids recursion); the result is the union of its ``return`` values and
  ``out``/``inout`` parameters are written back to the argument variables.
  Functions that ``main`` never calls are evaluated once with unknown
  parameters.
* **Linear work.**  Each function is summarised once per pattern of
  argument facts, and a summary used at many call sites is merged into the
  shader's flow once (callers hold it by reference).  A summary is kept
  across the rounds of the global fixed point unless a global (or a seeded
  input) it reads, directly or through its callees, grew; the seeded
  second pass goes on from the first.  A work bound (``flow_eval._WORK_PER_NODE``
  expression evaluations per expression of the shader) ends the context
  sensitivity on pathological inputs: past it, a call reuses the callee's
  latest summary, no further round or local iteration starts, calls nested
  deeper than ``flow_eval._MAX_CALL_DEPTH`` are not followed, and the flow
  says it is :attr:`Flow.bounded` (the rules that flag a *missing* fact then
  stay quiet).  :attr:`Flow.nodes_evaluated` and :attr:`Flow.summaries`
  count the work.
* **Roles of user inputs are inferred in a first pass.**  A user
  ``attribute`` that flows into ``gl_Position`` is a position; an
  ``attribute`` (vertex) or ``varying`` (fragment) that is multiplied by
  ``gl_NormalMatrix`` or dotted with a light direction is a normal.  Only the
  input itself counts (:data:`DIRECT`: up to ``normalize``, a sign, a scale,
  a product of it with a matrix), not the inputs a matrix was built of
  (``mat3(t, b, n) * m``).  A second pass seeds those inputs with the role.
  Names are never looked at.
* **Across the stages.**  In a linked program the inputs of the fragment
  (or geometry) stage start with the facts the stage before wrote to the
  output of the same name (:mod:`glslx.rules.upstream`): roles, spaces
  and the form of a point, never unit length.
* **Struct members one by one.**  A write to ``s.n`` (or
  ``lights[i].position``) records facts for that member; a read of it sees
  those, not its siblings' (array elements are not told apart).  A whole
  struct read (passed to a function, returned, copied, written back through
  an ``out`` parameter) carries each written member's facts as a
  :data:`FIELDS` fact, so ``s.n`` inside the callee is still the normal and
  ``s.p`` still the point.
* **Directional lights.**  A uniform or constant ``vec3`` (facts at most
  :data:`NORMALIZED`) dotted with a normal is a light direction; a
  constant of length 1 is unit length.
* **Only built-in matrices are known.**  ``gl_ModelViewMatrix`` and its
  inverse/transpose variants and ``gl_NormalMatrix`` are tracked through
  ``mat3()``, ``inverse()``, ``transpose()`` and locals; a user
  ``uniform mat4`` is an unknown matrix (it might be a projection).
* **Not every vector is a direction.**  One component of a normal
  (``n.y``) or a vector moved by a scalar (``n * 0.5 + 0.5``) loses the
  role: a luminance or a colour is not lit as if it were a normal.
* **Interpolation.**  In the fragment stage every stage input carries
  :data:`INTERPOLATED` and never :data:`NORMALIZED`: "interpolate normals,
  and then do the lighting computations at the fragment level" -- a
  linear blend of unit vectors is shorter than 1.

Everything is iterative (statements with an explicit stack, expressions in
post-order), so deep operator chains do not recurse.
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..records import field, record
from ..semantic.analysis import Symbol

Facts = frozenset

#: A vec4 point in homogeneous form: ``gl_Vertex``, ``M * gl_Vertex``, ``ftransform()``.
POSITION_HOMOGENEOUS = "position-homogeneous"
#: The point came out of a product with a 4x4 matrix: its w need not be 1.
POSITION_W_UNKNOWN = "position-w-unknown"
#: The product was with a matrix that is not the model-view (projection,
#: texture matrix, a user matrix): a clip-space or projective coordinate.
PROJECTIVE = "projective"
#: The product was with a built-in projection (``gl_ProjectionMatrix``,
#: ``gl_ModelViewProjectionMatrix``, a texture matrix, their variants), or the
#: value is ``gl_Position`` or ``ftransform()``: a clip-space (or projective)
#: coordinate for certain.  A user ``uniform mat4`` may be a projection too,
#: but glslx cannot tell: a product with one is :data:`PROJECTIVE` only.
CLIP_SPACE = "clip-space"
#: A built-in matrix of :data:`CLIP_SPACE` products (a fact of the matrix, not carried).
CLIP_MATRIX = "clip-matrix"
#: ``p.xyz`` (or ``vec3(p)``) of a homogeneous point, not yet divided by ``p.w``.
POSITION_XYZ = "position-xyz"
#: A homogeneous point divided by its w in place or as a whole (``p /= p.w``,
#: ``p = p / p.w``, ``p.xyz /= p.w``, ``p.xyz = p.xyz / p.w``): facts are
#: per variable, so the ``.xyz`` of a variable that was divided so counts as
#: divided wherever it is read, as a ``normalize`` anywhere makes a
#: variable unit length.
DIVIDED_IN_PLACE = "divided-in-place"
#: ``p.w`` of a homogeneous point.
POSITION_W = "position-w"
#: ``1.0 / p.w``.
POSITION_W_RECIPROCAL = "position-w-reciprocal"
#: A point in ordinary (non-homogeneous) form: ``p.xyz / p.w``.
POSITION_DIVIDED = "position-divided"
#: A surface normal: ``gl_Normal``, or an input in the role of one.
NORMAL = "normal"
#: Unit length: ``normalize(v)``, ``v / length(v)``, ``v * inversesqrt(dot(v, v))``
#: (the forms §8.4 of GLSL 1.10 gives: ``length(x)`` is "sqrt(x[0]^2 + x[1]^2 + ...)",
#: ``normalize(x)`` "a vector in the same direction as x but with a length of 1").
NORMALIZED = "normalized"
#: Multiplied by the model-view matrix (or a wrong variant of its inverse/transpose).
TRANSFORMED_BY_MODELVIEW = "transformed-by-modelview"
#: Multiplied by the normal matrix (or an equivalent inverse transpose).
TRANSFORMED_BY_NORMAL_MATRIX = "transformed-by-normal-matrix"
#: A direction towards the light: ``gl_LightSource[i].position``, ``lightpos - vertexpos``,
#: or (a directional light) a uniform or constant vec3 dotted with a normal.
LIGHT_DIRECTION = "light-direction"
#: ``gl_LightSource[i]`` (the struct).
LIGHT_SOURCE = "light-source"
#: The result of ``length()`` or ``distance()``, or ``sqrt(dot(v, v))``.
LENGTH = "length"
#: ``dot(v, v)``: a squared length.
SQUARED_LENGTH = "squared-length"
#: ``inversesqrt(dot(v, v))`` or ``1.0 / length(v)``: multiplying by it normalises.
INVERSE_LENGTH = "inverse-length"
#: Read from a stage input of the fragment shader: interpolated across the primitive.
INTERPOLATED = "interpolated"
#: Went through a matrix-vector product somewhere (carried through everything).
THROUGH_MATRIX = "through-matrix"
#: A fragment input the previous stage wrote with the same value at every
#: vertex (made of uniforms and constants only, as a directional light's
#: direction): interpolation, whose weights sum to 1, gives that value back,
#: so it keeps :data:`NORMALIZED` (see :mod:`glslx.rules.upstream`).
SAME_AT_EVERY_VERTEX = "same-at-every-vertex"

_POSITIONS = frozenset({POSITION_HOMOGENEOUS, POSITION_XYZ, POSITION_DIVIDED})
_LENGTHS = frozenset({LENGTH, SQUARED_LENGTH, INVERSE_LENGTH})
_ROLE_FACTS = frozenset({NORMAL, LIGHT_DIRECTION, TRANSFORMED_BY_MODELVIEW, TRANSFORMED_BY_NORMAL_MATRIX})

#: Tagged facts (tuples) ride along with a value through every operation.
INPUT = "input"  # (INPUT, symbol): derived from this user stage input
#: (DIRECT, symbol): the user stage input itself, up to what keeps a direction
#: (``normalize``, a sign, a scale, a whole swizzle, a local): the roles of
#: inputs are inferred from these only, not from every value an input went into
#: (a normal made with a tangent-space matrix ``mat3(t, b, n) * m`` is no tangent).
DIRECT = "direct"
XYZ = "xyz"  # (XYZ, node): derived from this undivided ``p.xyz``
LAMBERT = "lambert"  # (LAMBERT, node): derived from this Lambert cosine ``dot(L, N)``
MATRIX = "matrix"  # (MATRIX, inverted, transposed): the model-view matrix, possibly inverted/transposed
MEMBER = "member"  # (MEMBER, symbol, path): a key of the facts written to one struct member
#: (FIELDS, path, facts): what was written to the member ``path`` of a whole
#: struct value (a struct passed to a function, returned, copied or written
#: back through ``out``), so its members keep their own facts in the callee.
FIELDS = "fields"

_CARRIED_TAGS = (INPUT, XYZ, LAMBERT)
#: The facts of a product with a matrix that need not be affine.
_PROJECTIVE_FACTS = frozenset({PROJECTIVE, CLIP_SPACE})
_NOT_A_POINT = _POSITIONS | {POSITION_W_UNKNOWN} | _PROJECTIVE_FACTS

#: The built-in model-view family as (inverted, transposed); the normal
#: matrix is the inverse transpose of its upper-left 3x3.
_MATRIX_STATE = {
    "gl_ModelViewMatrix": (False, False),
    "gl_ModelViewMatrixInverse": (True, False),
    "gl_ModelViewMatrixTranspose": (False, True),
    "gl_ModelViewMatrixInverseTranspose": (True, True),
    "gl_NormalMatrix": (True, True),
}
#: Built-in 4x4 matrices that make a clip-space or projective coordinate.
_PROJECTIVE_MATRICES = frozenset({
    "gl_ModelViewProjectionMatrix", "gl_ProjectionMatrix", "gl_TextureMatrix",
    "gl_ModelViewProjectionMatrixInverse", "gl_ModelViewProjectionMatrixTranspose",
    "gl_ModelViewProjectionMatrixInverseTranspose", "gl_ProjectionMatrixInverse",
})
def builtin_facts(name: str, stage: str) -> Facts:
    """The facts of a read of the built-in variable ``name``."""
    key = (name, stage)
    facts = _BUILTIN_FACTS.get(key)
    if facts is None:
        facts = _BUILTIN_FACTS[key] = _builtin_facts(name, stage)
    return facts


_BUILTIN_FACTS: dict = {}


def _builtin_facts(name: str, stage: str) -> Facts:
    if name == "gl_Vertex":
        return frozenset({POSITION_HOMOGENEOUS})
    if name == "gl_Normal":
        return frozenset({NORMAL})
    if name == "gl_Position" and stage == "vertex":
        return frozenset({POSITION_HOMOGENEOUS, POSITION_W_UNKNOWN, PROJECTIVE, CLIP_SPACE})
    if name == "gl_LightSource":
        return frozenset({LIGHT_SOURCE})
    if name in _MATRIX_STATE:
        return frozenset({(MATRIX, *_MATRIX_STATE[name])})
    if name in _PROJECTIVE_MATRICES:
        return frozenset({CLIP_MATRIX})
    return frozenset()


def carried(facts: Facts) -> Facts:
    """The facts that survive any operation: provenance and tags."""
    if not facts:
        return facts
    known = _CARRIED.get(facts)
    if known is None:
        if len(_CARRIED) > 4096:
            _CARRIED.clear()
        known = _CARRIED[facts] = frozenset(
            f for f in facts if (isinstance(f, tuple) and f[0] in _CARRIED_TAGS) or f in (INTERPOLATED, THROUGH_MATRIX))
    return known


_CARRIED: dict = {}
_EMPTY: Facts = frozenset()


def matrix_states(facts: Facts) -> set[tuple[bool, bool]]:
    """The (inverted, transposed) variants of the model-view matrix a value may be."""
    return {(f[1], f[2]) for f in facts if isinstance(f, tuple) and f[0] == MATRIX}


def inputs_of(facts: Facts) -> set[Symbol]:
    return {f[1] for f in facts if isinstance(f, tuple) and f[0] == INPUT}


def direct_inputs_of(facts: Facts) -> set[Symbol]:
    """The inputs a value *is* (see :data:`DIRECT`), not merely derives from."""
    return {f[1] for f in facts if isinstance(f, tuple) and f[0] == DIRECT}


def lamberts_of(facts: Facts) -> set[ast.Node]:
    return {f[1] for f in facts if isinstance(f, tuple) and f[0] == LAMBERT}


def is_position(facts: Facts) -> bool:
    return bool(facts & _POSITIONS)


def is_direction(facts: Facts) -> bool:
    """A normal or a light direction: a vector whose length the lighting equation assumes is 1."""
    return NORMAL in facts or LIGHT_DIRECTION in facts


# -- events the rules judge ---------------------------------------------------


@record(frozen=True)
class DotUse:
    """One evaluation of ``dot(left, right)`` with the operands' facts."""

    node: ast.Call
    left: Facts
    right: Facts

    @property
    def is_lambert(self) -> bool:
        """``dot(L, N)`` in either order: the Lambert cosine."""
        return ((NORMAL in self.left and LIGHT_DIRECTION in self.right)
                or (LIGHT_DIRECTION in self.left and NORMAL in self.right))


@record(frozen=True)
class MatrixProduct:
    """``M * v`` (``vector_first`` for ``v * M``, which multiplies by the transpose)."""

    node: ast.BinaryOp
    matrix: Facts
    vector: Facts
    vector_first: bool

    @property
    def states(self) -> set[tuple[bool, bool]]:
        """The model-view variants ``M`` may be, as applied to a column vector."""
        states = matrix_states(self.matrix)
        return {(inv, not tr) for inv, tr in states} if self.vector_first else states


@record
class Flow:
    """The data flow of one shader (see the module docstring)."""

    #: Facts of every expression, unioned over all evaluations.
    values: dict[ast.Node, Facts] = field(default_factory=dict)
    dots: list[DotUse] = field(default_factory=list)
    products: list[MatrixProduct] = field(default_factory=list)
    #: ``p.xyz``/``vec3(p)`` of a homogeneous point whose w may not be 1, with the point's facts.
    position_swizzles: dict[ast.Node, Facts] = field(default_factory=dict)
    #: The swizzles of :attr:`position_swizzles` whose value is divided by a ``.w`` somewhere.
    divided: set[ast.Node] = field(default_factory=set)
    #: The swizzles used as a direction from the eye (``normalize(p.xyz)``, the
    #: view vector ``-p.xyz``), which dividing by w > 0 would not change ...
    as_direction: set[ast.Node] = field(default_factory=set)
    #: ... and those used as a point (``lightPos - p.xyz``, ``length(p.xyz)``,
    #: ``dot(n, p.xyz)``, written to an output), where the w matters.
    as_point: set[ast.Node] = field(default_factory=set)
    #: Lambert ``dot`` nodes clamped (``max``, ``clamp``, ``abs``, ``smoothstep``) or compared with a constant.
    clamped: set[ast.Node] = field(default_factory=set)
    #: Facts of everything written to each global variable (varyings, outputs, built-ins).
    written: dict[Symbol, Facts] = field(default_factory=dict)
    #: Inferred roles of user inputs (first pass).
    position_inputs: set[Symbol] = field(default_factory=set)
    #: Position inputs written to ``gl_Position`` without a matrix: already in clip space.
    clip_space_inputs: set[Symbol] = field(default_factory=set)
    normal_inputs: set[Symbol] = field(default_factory=set)

    #: Work done computing this flow: expression nodes evaluated and function
    #: summaries computed (what the scaling tests count), and whether the
    #: work bound (``flow_eval._WORK_PER_NODE``) cut the context sensitivity short.
    nodes_evaluated: int = 0
    summaries: int = 0
    bounded: bool = False

    def merge(self, other: "Flow") -> None:
        for node, facts in other.values.items():
            self.values[node] = self.values.get(node, frozenset()) | facts
        self.dots += other.dots
        self.products += other.products
        for node, facts in other.position_swizzles.items():
            self.position_swizzles[node] = self.position_swizzles.get(node, frozenset()) | facts
        self.divided |= other.divided
        self.as_direction |= other.as_direction
        self.as_point |= other.as_point
        self.clamped |= other.clamped
        self.position_inputs |= other.position_inputs
        self.normal_inputs |= other.normal_inputs

    def include(self, summary: "Flow") -> None:
        """The events of a callee's summary, by reference: a summary used at
        many call sites is merged into the shader's flow once
        (:func:`_flatten`), in the order of its first call."""
        self.dots.append(summary)
        self.products.append(summary)

    def facts(self, node: ast.Node) -> Facts:
        return self.values.get(node, frozenset())
