"""Compiling a stage's shaders once into closures over numpy arrays.

:class:`StageProgram` takes the front-end results of one stage (several
shaders may make up a stage: GLSL 1.10 §2.1 "a set of shaders ... linked
together"), compiles every expression to ``eval(ctx) -> value`` and every
statement to ``run(ctx)`` (:mod:`.simt`), and runs ``main`` for N
invocations at once.  Values follow :mod:`.values`.

Expression rules quoted from GLSL 1.10 §5: "the arithmetic binary operators
... operate component-wise" except matrix multiplication, which "does a
linear algebraic multiply"; integer division truncates (1.10 §4.1.3 leaves
it implementation-defined beyond "integers are ... at least 16 bits";
truncation toward zero is what GL drivers do).  ``&&``, ``||`` and ``?:``
evaluate their second operand only where the first requires it (§5.8),
here under a narrowed mask.
"""

from __future__ import annotations

import numpy as np

from ..ast import nodes as ast
from ..records import field, record
from ..types import ArrayType, MatrixType, StructType
from . import nonfinite
from . import values as V
from .builtins import BUILTINS, call_builtin
from .simt import compile_statement

_SWIZZLE_SETS = ("xyzw", "rgba", "stpq")


def swizzle_indices(name: str) -> list[int]:
    """GLSL 1.10 §5.5: "the component names ... x, y, z, w ... r, g, b, a
    ... s, t, p, q"."""
    for letters in _SWIZZLE_SETS:
        if all(ch in letters for ch in name):
            return [letters.index(ch) for ch in name]
    raise ValueError(f"not a swizzle: {name}")


@record(eq=False)
class Context:
    """The state of N invocations while a stage runs."""

    n: int
    mask: np.ndarray
    globals: dict
    float_dtype: object = np.float32
    frame: dict = field(default_factory=dict)
    discarded: np.ndarray | None = None
    break_mask: np.ndarray | None = None
    continue_mask: np.ndarray | None = None
    return_value: object = None
    #: Services of the pipeline: textures (unit -> Texture), derivatives.
    textures: dict = field(default_factory=dict)
    quads: bool = False
    is_fragment: bool = False


class Ref:
    """An lvalue resolved for this statement: ``get()`` and ``set(value)``;
    only the root applies the mask."""

    __slots__ = ("get", "set")

    def __init__(self, get, set_):
        self.get = get
        self.set = set_


class StageProgram:
    """One stage (vertex or fragment) of a linked program, compiled."""

    def __init__(self, shaders, stage: str, float_dtype=np.float32):
        self.stage = stage
        self.float_dtype = float_dtype
        self.shaders = [ShaderCompiler(self, fe.analysis, fe.unit) for fe in shaders]
        self.functions: dict[int, object] = {}
        self.definitions = {}
        for sc in self.shaders:
            for info in sc.analysis.functions:
                if info.definition is not None:
                    self.definitions[(info.name, tuple(map(str, info.parameter_types)))] = (sc, info)
        self.global_inits = [sc.global_initializers() for sc in self.shaders]
        main = self.definitions.get(("main", ()))
        if main is None:
            raise ValueError(f"the {stage} stage has no main()")
        self.main = main[0].function(main[1])
        self.globals_declared = {}
        for sc in self.shaders:
            for sym in sc.analysis.symbols:
                if sym.is_global and sym.kind in ("variable", "builtin"):
                    self.globals_declared.setdefault(sym.name, sym)

    def resolve(self, info):
        """The compiled function for a user FunctionInfo (defined in any shader of the stage)."""
        key = (info.name, tuple(map(str, info.parameter_types)))
        found = self.definitions.get(key)
        if found is None:
            raise ValueError(f"function {info.signature} is not defined")
        return found[0].function(found[1])

    def run(self, n: int, globals_: dict, **services) -> Context:
        """Run ``main`` for ``n`` invocations; ``globals_`` holds inputs and
        uniforms by name and receives the outputs."""
        ctx = Context(n, np.ones(n, bool), globals_, self.float_dtype, **services)
        ctx.discarded = np.zeros(n, bool)
        ctx.break_mask = np.zeros(n, bool)
        ctx.continue_mask = np.zeros(n, bool)
        for name, sym in self.globals_declared.items():
            if name not in globals_ and not sym.type.is_sampler:
                globals_[name] = V.shared_zeros(sym.type, n, self.float_dtype)
        for init in self.global_inits:
            init(ctx)
        self.main(ctx, [])
        return ctx


class ShaderCompiler:
    """Compiles the expressions and statements of one shader."""

    def __init__(self, program: StageProgram, analysis, unit):
        self.program = program
        self.analysis = analysis
        self.unit = unit
        self.unit_declarations = list(unit.declarations)
        self.float_dtype = program.float_dtype
        self.current_return_type = None
        self.symbol_by_declaration = {id(s.declaration): s for s in analysis.symbols
                                      if s.declaration is not None}
        self._compiled = {}
        self.select = V.select

    # -- functions --------------------------------------------------------
    def function(self, info):
        key = id(info)
        if key in self._compiled:
            return self._compiled[key]
        holder = []
        self._compiled[key] = lambda ctx, args: holder[0](ctx, args)
        definition = info.definition
        params = []
        for param in definition.prototype.parameters:
            sym = self.symbol_by_declaration.get(id(param))
            params.append(sym)
        saved = self.current_return_type
        self.current_return_type = info.return_type
        body = compile_statement(self, definition.body)
        self.current_return_type = saved
        return_type = info.return_type
        fd = self.float_dtype

        def call(ctx, args):
            saved_frame, entry = ctx.frame, ctx.mask
            saved_return = ctx.return_value
            ctx.frame = {}
            for sym, value in zip(params, args):
                if sym is not None:
                    ctx.frame[sym] = value
            ctx.return_value = None if return_type.is_void else V.shared_zeros(return_type, ctx.n, fd)
            body(ctx)
            result = ctx.return_value
            outs = [ctx.frame.get(sym) if sym is not None else None for sym in params]
            ctx.frame, ctx.return_value = saved_frame, saved_return
            ctx.mask = entry & ~ctx.discarded
            return result, outs
        holder.append(call)
        self._compiled[key] = call
        return call

    def global_initializers(self):
        steps = []
        for decl in self.unit_declarations:
            if isinstance(decl, ast.VariableDeclaration) and "uniform" not in decl.type.words:
                steps.append(self.declaration(decl, is_global=True))

        def run(ctx):
            for step in steps:
                step(ctx)
        return run

    # -- declarations -----------------------------------------------------
    def declaration(self, decl, is_global=False):
        if not isinstance(decl, ast.VariableDeclaration):
            return lambda ctx: None
        steps = []
        for d in decl.declarators:
            sym = self.symbol_by_declaration.get(id(d))
            if sym is None:
                continue
            if sym.type.is_sampler:
                continue
            init = self.expr(d.initializer) if d.initializer is not None else None
            conv = self.converter(d.initializer, sym.type) if d.initializer is not None else None
            steps.append((sym, init, conv))
        fd = self.float_dtype

        def run(ctx):
            for sym, init, conv in steps:
                key = sym.name if sym.is_global else sym
                store = ctx.globals if sym.is_global else ctx.frame
                if init is not None:
                    store[key] = V.broadcast_value(conv(init(ctx)), ctx.n)
                elif not sym.is_global or key not in store:
                    store[key] = V.shared_zeros(sym.type, ctx.n, fd)
        return run

    def condition_declaration(self, cond: ast.ConditionDeclaration):
        sym = self.symbol_by_declaration.get(id(cond))
        init = self.expr(cond.initializer)

        def run(ctx):
            value = init(ctx)
            if sym is not None:
                ctx.frame[sym] = value
            return value
        return run

    def constant_int(self, node):
        cv = self.analysis.constants.get(node)
        return int(cv.data[0]) if cv is not None else 0

    # -- conversions ------------------------------------------------------
    def converter(self, node, target):
        """Implicit conversion (GLSL 1.20 §4.1.10: int -> float) of ``node``'s value to ``target``."""
        source = self.analysis.types.get(node)
        if source is None or target is None or source == target or target.base is None \
                or source.base is None or source.base is target.base:
            return lambda v: v
        kind, fd = target.base, self.float_dtype
        return lambda v: V.convert(v, kind, fd)

    # -- expressions ------------------------------------------------------
    def expr(self, node):
        cv = self.analysis.constants.get(node)
        t = self.analysis.types.get(node)
        if cv is not None and t is not None and not t.is_sampler:
            one = V.from_constant(cv, 1, self.float_dtype)
            return lambda ctx: V.broadcast_value(one, ctx.n)
        method = getattr(self, "_" + type(node).__name__, None)
        if method is None:
            raise NotImplementedError(f"expression {type(node).__name__}")
        watch = nonfinite.ACTIVE
        return method(node) if watch is None else watch.wrap(method(node), node, self)

    def type_of(self, node):
        return self.analysis.types.get(node)

    def _IntLiteral(self, node):
        v = np.int32(node.value if node.value < 2**31 else node.value - 2**32)
        return lambda ctx: np.full(ctx.n, v)

    def _FloatLiteral(self, node):
        fd = self.float_dtype
        return lambda ctx: np.full(ctx.n, node.value, fd)

    def _BoolLiteral(self, node):
        return lambda ctx: np.full(ctx.n, node.value)

    def _Identifier(self, node):
        sym = self.analysis.symbol_of.get(node)
        if sym is None:
            raise ValueError(f"unresolved name {node.name}")
        if sym.type.is_sampler and not sym.is_global:
            return lambda ctx: ctx.frame[sym]
        if sym.is_global:
            name = sym.name
            return lambda ctx: ctx.globals[name]
        return lambda ctx: ctx.frame[sym]

    def _Sequence(self, node):
        parts = [self.expr(e) for e in node.expressions]

        def run(ctx):
            value = None
            for part in parts:
                value = part(ctx)
            return value
        return run

    def _Conditional(self, node):
        cond = self.expr(node.condition)
        t = self.type_of(node)
        if_true = self.expr(node.if_true)
        if_false = self.expr(node.if_false)
        conv_t = self.converter(node.if_true, t)
        conv_f = self.converter(node.if_false, t)

        def run(ctx):
            entry = ctx.mask
            c = np.broadcast_to(cond(ctx), entry.shape)
            ctx.mask = entry & c
            a = conv_t(if_true(ctx))
            ctx.mask = entry & ~c
            b = conv_f(if_false(ctx))
            ctx.mask = entry
            return V.select(c, a, b)
        return run

    def _FieldAccess(self, node):
        base_type = self.type_of(node.base)
        base = self.expr(node.base)
        if isinstance(base_type, StructType):
            name = node.field
            return lambda ctx: base(ctx)[name]
        indices = swizzle_indices(node.field)
        if base_type.is_scalar:
            return lambda ctx: base(ctx) if len(indices) == 1 else np.stack([base(ctx)] * len(indices), 1)
        if len(indices) == 1:
            i = indices[0]
            return lambda ctx: base(ctx)[:, i]
        return lambda ctx: base(ctx)[:, indices]

    def _Index(self, node):
        base_type = self.type_of(node.base)
        base = self.expr(node.base)
        size = _indexable_size(base_type)
        cv = self.analysis.constants.get(node.index)
        if cv is not None:
            i = min(max(int(cv.data[0]), 0), max(size - 1, 0))
            return lambda ctx: _const_index(base(ctx), i)
        index = self.expr(node.index)
        return lambda ctx: V.index_read(base(ctx), index(ctx), size)

    def _MethodCall(self, node):
        t = self.type_of(node.base)
        size = t.size if isinstance(t, ArrayType) else 0
        return lambda ctx: np.full(ctx.n, size, np.int32)

    # -- lvalues ----------------------------------------------------------
    def lvalue(self, node):
        """``resolve(ctx) -> Ref`` for an assignable expression."""
        if isinstance(node, ast.Identifier):
            sym = self.analysis.symbol_of[node]
            is_global, key = sym.is_global, (sym.name if sym.is_global else sym)

            def resolve(ctx):
                store = ctx.globals if is_global else ctx.frame

                def set_(value):
                    store[key] = V.select(ctx.mask, value, store[key])
                return Ref(lambda: store[key], set_)
            return resolve
        if isinstance(node, ast.FieldAccess):
            parent = self.lvalue(node.base)
            base_type = self.type_of(node.base)
            if isinstance(base_type, StructType):
                name = node.field

                def resolve(ctx):
                    p = parent(ctx)

                    def set_(value):
                        new = dict(p.get())
                        new[name] = value
                        p.set(new)
                    return Ref(lambda: p.get()[name], set_)
                return resolve
            indices = swizzle_indices(node.field)
            single = indices[0] if len(indices) == 1 else None

            def resolve(ctx):
                p = parent(ctx)

                def get():
                    v = p.get()
                    return v[:, single] if single is not None else v[:, indices]

                def set_(value):
                    new = np.array(p.get(), copy=True)
                    if single is not None:
                        new[:, single] = value
                    else:
                        new[:, indices] = value
                    p.set(new)
                return Ref(get, set_)
            return resolve
        if isinstance(node, ast.Index):
            parent = self.lvalue(node.base)
            size = _indexable_size(self.type_of(node.base))
            index = self.expr(node.index)

            def resolve(ctx):
                p = parent(ctx)
                i = index(ctx)
                return Ref(lambda: V.index_read(p.get(), i, size),
                           lambda value: p.set(V.index_write(p.get(), i, size, value, None)))
            return resolve
        raise NotImplementedError(f"assignment to {type(node).__name__}")

    def _Assignment(self, node):
        target = self.lvalue(node.target)
        value = self.expr(node.value)
        t = self.type_of(node.target)
        if node.op == "=":
            conv = self.converter(node.value, t)

            def run(ctx):
                ref = target(ctx)
                v = conv(value(ctx))
                ref.set(v)
                return v
            return run
        op = node.op[:-1]
        vt = self.type_of(node.value)
        fd = self.float_dtype

        def run(ctx):
            ref = target(ctx)
            v = binary(op, ref.get(), t, value(ctx), vt, t, fd)
            ref.set(v)
            return v
        return run

    def _UnaryOp(self, node):
        operand = self.expr(node.operand)
        if node.op in ("++", "--"):
            target = self.lvalue(node.operand)
            step = 1 if node.op == "++" else -1

            def run(ctx):
                ref = target(ctx)
                v = ref.get()
                new = (v + np.asarray(step, v.dtype)).astype(v.dtype)
                ref.set(new)
                return new
            return run
        if node.op == "-":
            return lambda ctx: -operand(ctx)
        if node.op == "!":
            return lambda ctx: ~operand(ctx)
        if node.op == "~":
            return lambda ctx: ~operand(ctx)
        return operand

    def _PostfixOp(self, node):
        target = self.lvalue(node.operand)
        step = 1 if node.op == "++" else -1

        def run(ctx):
            ref = target(ctx)
            v = ref.get()
            ref.set((v + np.asarray(step, v.dtype)).astype(v.dtype))
            return v
        return run

    def _BinaryOp(self, node):
        left, right = self.expr(node.left), self.expr(node.right)
        lt, rt, t = self.type_of(node.left), self.type_of(node.right), self.type_of(node)
        op = node.op
        if op in ("&&", "||"):
            is_and = op == "&&"

            def logical(ctx):
                entry = ctx.mask
                a = np.broadcast_to(left(ctx), entry.shape)
                ctx.mask = entry & (a if is_and else ~a)
                if ctx.mask.any():
                    b = right(ctx)
                else:
                    b = np.zeros(entry.shape, bool)
                ctx.mask = entry
                return (a & b) if is_and else (a | b)
            return logical
        if op == "^^":
            return lambda ctx: left(ctx) != right(ctx)
        if op in ("==", "!="):
            negate = op == "!="

            def compare(ctx):
                equal = values_equal(left(ctx), right(ctx))
                return ~equal if negate else equal
            return compare
        fd = self.float_dtype
        return lambda ctx: binary(op, left(ctx), lt, right(ctx), rt, t, fd)

    # -- calls and constructors -------------------------------------------
    def _Call(self, node):
        callee = self.analysis.callee_of.get(node)
        t = self.type_of(node)
        args = [self.expr(a) for a in node.arguments]
        if callee is None and isinstance(t, StructType):
            names = [f.name for f in t.fields]
            convs = [self.converter(a, f.type) for a, f in zip(node.arguments, t.fields)]
            return lambda ctx: {n: c(a(ctx)) for n, c, a in zip(names, convs, args)}
        if callee is None:
            raise ValueError(f"unresolved call {node.callee.name}")
        if hasattr(callee, "definition"):
            return self._user_call(node, callee, args)
        return self._builtin_call(node, callee, args)

    def _user_call(self, node, info, args):
        program = self.program
        compiled = []
        params = info.parameters
        outs, convs = [], []
        for arg, param in zip(node.arguments, params):
            convs.append(self.converter(arg, param.type))
            outs.append(self.lvalue(arg) if param.qualifier in ("out", "inout") else None)
        kinds = [p.qualifier for p in params]
        fd = self.float_dtype

        def run(ctx):
            if not compiled:
                compiled.append(program.resolve(info))
            values, refs = [], []
            for arg, conv, out, kind, param in zip(args, convs, outs, kinds, params):
                ref = out(ctx) if out is not None else None
                refs.append(ref)
                if kind == "out":
                    values.append(V.shared_zeros(param.type, ctx.n, fd))
                elif ref is not None:
                    values.append(V.broadcast_value(ref.get(), ctx.n))
                else:
                    values.append(V.broadcast_value(conv(arg(ctx)), ctx.n))
            result, out_values = compiled[0](ctx, values)
            for ref, value in zip(refs, out_values):
                if ref is not None and value is not None:
                    ref.set(value)
            return result
        return run

    def _builtin_call(self, node, sig, args):
        name = sig.name
        convs = [self.converter(a, p.type) for a, p in zip(node.arguments, sig.params)]
        from . import services
        special = services.special_builtin(self, node, sig, args, convs)
        if special is not None:
            return special
        if name not in BUILTINS:
            raise NotImplementedError(f"built-in function {name}")

        def run(ctx):
            return call_builtin(name, [c(a(ctx)) for c, a in zip(convs, args)])
        return run

    def _Constructor(self, node):
        t = self.type_of(node)
        args = [self.expr(a) for a in node.arguments]
        arg_types = [self.type_of(a) for a in node.arguments]
        fd = self.float_dtype
        if isinstance(t, ArrayType):
            packed = V.is_packed_array(t)
            convs = [self.converter(a, t.element) for a in node.arguments]

            def array(ctx):
                items = [V.broadcast_value(c(a(ctx)), ctx.n) for c, a in zip(convs, args)]
                return np.stack(items, axis=1) if packed else items
            return array
        return lambda ctx: construct(t, [a(ctx) for a in args], arg_types, ctx.n, fd)


def _indexable_size(t) -> int:
    if isinstance(t, ArrayType):
        return t.size or V.UNSIZED_BUILTIN_ARRAY
    if isinstance(t, MatrixType):
        return t.col_count
    return t.components


def _const_index(value, i):
    if isinstance(value, list):
        return value[i]
    return value[:, i]


def values_equal(a, b) -> np.ndarray:
    """GLSL 1.10 §5.9: "The equality operators equal (==), and not equal
    (!=) operate on all types ... For vectors, matrices, structures, and
    arrays ... all components, members or elements" must be equal."""
    if isinstance(a, dict):
        result = None
        for k in a:
            e = values_equal(a[k], b[k])
            result = e if result is None else result & e
        return result
    if isinstance(a, list):
        result = None
        for x, y in zip(a, b):
            e = values_equal(x, y)
            result = e if result is None else result & e
        return result
    if a.dtype != b.dtype and (a.dtype.kind == "f" or b.dtype.kind == "f"):
        a, b = a.astype(np.float64), b.astype(np.float64)
    equal = a == b
    while equal.ndim > 1:
        equal = equal.all(axis=-1)
    return equal


def _expand(value, own, other):
    """A scalar operand reshaped to broadcast against a vector or matrix one."""
    if own.is_scalar and not other.is_scalar:
        extra = 2 if other.is_matrix else 1
        return value.reshape(value.shape + (1,) * extra)
    return value


def binary(op, a, at, b, bt, result_type, fd):
    """An arithmetic or relational operator on values of types ``at``, ``bt``."""
    if op in ("<", ">", "<=", ">="):
        if a.dtype != b.dtype:
            a, b = a.astype(fd), b.astype(fd)
        return {"<": np.less, ">": np.greater, "<=": np.less_equal, ">=": np.greater_equal}[op](a, b)
    kind = result_type.base
    a = V.convert(a, kind, fd)
    b = V.convert(b, kind, fd)
    if op == "*" and (at.is_matrix or bt.is_matrix) and not (at.is_scalar or bt.is_scalar):
        if at.is_matrix and bt.is_matrix:
            return np.einsum("nkr,nck->ncr", a, b)
        if at.is_matrix:
            return np.einsum("ncr,nc->nr", a, b)
        return np.einsum("nr,ncr->nc", a, b)
    a = _expand(a, at, bt)
    b = _expand(b, bt, at)
    with np.errstate(all="ignore"):
        if op == "+":
            return a + b
        if op == "-":
            return a - b
        if op == "*":
            return a * b
        if op == "/":
            if kind.is_integer:
                return _int_divide(a, b)
            return a / b
        if op == "%":
            safe = np.where(b == 0, 1, b)
            return (a - _int_divide(a, safe) * safe).astype(a.dtype)
        if op == "&":
            return a & b
        if op == "|":
            return a | b
        if op == "^":
            return a ^ b
        if op == "<<":
            return np.left_shift(a, b).astype(a.dtype)
        if op == ">>":
            return np.right_shift(a, b).astype(a.dtype)
    raise NotImplementedError(f"operator {op}")


def _int_divide(a, b):
    """Integer division truncating toward zero; a zero divisor gives 0
    (undefined in GLSL)."""
    a, b = np.broadcast_arrays(a, b)
    safe = np.where(b == 0, 1, b)
    q = np.abs(a.astype(np.int64)) // np.abs(safe.astype(np.int64))
    q = np.where((a < 0) != (safe < 0), -q, q)
    return np.where(b == 0, 0, q).astype(a.dtype)


def construct(t, args, arg_types, n, fd):
    """GLSL 1.10 §5.4 constructors of scalars, vectors, matrices."""
    kind = t.base
    if t.is_scalar:
        a, at = args[0], arg_types[0]
        first = a if at.is_scalar else V.flatten_components(a)[:, 0]
        return V.convert(first, kind, fd)
    if isinstance(t, MatrixType):
        cols, rows = t.col_count, t.row_count
        if len(args) == 1 and arg_types[0].is_scalar:
            # "there will be a 1-component ... argument ... used to
            # initialize the diagonal of the matrix, with all other
            # elements set to zero".
            s = V.convert(args[0], kind, fd)
            out = np.zeros((s.shape[0], cols, rows), s.dtype)
            for i in range(min(cols, rows)):
                out[:, i, i] = s
            return out
        if len(args) == 1 and arg_types[0].is_matrix:
            # GLSL 1.20 §5.4.2: "the element in the i-th column and j-th row
            # ... from the corresponding element of the argument; the rest
            # from the identity matrix".
            m = V.convert(args[0], kind, fd)
            out = np.zeros((m.shape[0], cols, rows), m.dtype)
            for i in range(min(cols, rows)):
                out[:, i, i] = 1
            c, r = min(cols, m.shape[1]), min(rows, m.shape[2])
            out[:, :c, :r] = m[:, :c, :r]
            return out
        flat = _components(args, arg_types, kind, fd, n)
        return flat[:, :cols * rows].reshape(-1, cols, rows)
    if len(args) == 1 and arg_types[0].is_scalar:
        s = V.convert(args[0], kind, fd)
        return np.repeat(s[:, None], t.components, axis=1)
    flat = _components(args, arg_types, kind, fd, n)
    return flat[:, :t.components]


def _components(args, arg_types, kind, fd, n):
    parts = []
    for a in args:
        a = V.convert(np.asarray(a), kind, fd)
        a = np.broadcast_to(a, (n,) + a.shape[1:]) if a.shape[0] != n else a
        parts.append(V.flatten_components(a))
    return np.concatenate(parts, axis=1)
