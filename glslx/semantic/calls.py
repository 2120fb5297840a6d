"""Function calls (overload resolution) and constructors.

GLSL 1.10 §6.1 / 1.20 §6.1: "the function called is chosen by matching the
types of the calling arguments with the formal parameters"; 1.10 and ES
1.00 need an exact match, 1.20 §6.1 adds: "If an exact match is found, the
other signatures are ignored ... Otherwise, if a single signature matches
after implicit conversions, it is used; if more than one does, the call is
ambiguous."  Constructors follow §5.4.
"""

from __future__ import annotations

from functools import lru_cache

from ..ast import nodes as ast
from ..builtins.signatures import as_stage
from ..types import ERROR_TYPE, ArrayType, ScalarKind, StructType, Type
from .analysis import FunctionInfo, Use
from .exprs import _describe
from .scope import builtin_signatures

_MAX_LISTED = 6


#: Built-ins whose value is not a function of constant arguments, so no call
#: of them is a constant expression, although 1.20 §4.3.3 names only "the
#: texture lookup functions" as the exception: the noise functions (§8.9
#: describes them as stochastic; later specs list them with the exception)
#: and ``ftransform`` (§8.4: the vertex as the fixed-function transform would
#: produce it, which depends on the input vertex).  Mesa and glslang reject
#: both in a ``const`` initializer in 1.20.  ``dFdx``/``dFdy``/``fwidth``
#: stay constant (1.30 §4.3.3: they "must return 0 when evaluated inside an
#: initializer with an argument that is a constant expression"; both oracles
#: accept them in 1.20).
_NOT_CONSTANT = frozenset({"noise1", "noise2", "noise3", "noise4", "ftransform"})


#: Remembered resolutions of built-in calls, per (version, stage,
#: extensions): ``(name, argument types) -> candidate``; at most
#: ``_MAX_RESOLVED`` calls for each of at most ``_MAX_KEYS`` keys.
_RESOLVED: dict[tuple, dict[tuple, tuple]] = {}
_MAX_RESOLVED = 4096
_MAX_KEYS = 256


def resolved_calls(version, stage: str, extensions: frozenset) -> dict[tuple, tuple]:
    """The remembered resolutions of built-in calls for one key (a fresh,
    unshared dict once the table is full)."""
    key = (version, stage, extensions)
    memo = _RESOLVED.get(key)
    if memo is None:
        memo = {}
        if len(_RESOLVED) < _MAX_KEYS:
            _RESOLVED[key] = memo
    return memo


@lru_cache(maxsize=4096)
def builtin_candidates(name: str, version, stage: str, extensions: frozenset) -> tuple:
    """``(signature, parameter types, qualifiers, return type)`` of each
    built-in overload of ``name`` (the entries of the built-in scope's
    group), made once per version, stage and extensions."""
    return tuple((s, s.param_types, tuple(p.qualifier for p in s.params), s.return_type)
                 for s in builtin_signatures(name, version, stage, extensions))


@lru_cache(maxsize=1)
def _texture_lookup_names() -> frozenset[str]:
    """Names of the texture lookup functions: 1.20 §4.3.3 excludes only
    these from constant built-in calls (so ``dFdx(0.0)`` is constant)."""
    from ..builtins import functions_texture
    return frozenset(row.name for row in functions_texture.ROWS)


class CallChecks:
    """Mixin of :class:`~glslx.semantic.checker.Checker`."""

    # ------------------------------------------------------------------
    # Calls

    def expr_Call(self, node: ast.Call) -> Type:
        name = node.callee.name
        arg_types = [self.expr(a) for a in node.arguments]
        kind, found = self.lookup_function_scope(name)
        if kind == "struct":
            self.analysis.symbol_of[node.callee] = found
            self.record_use(found, node.callee)
            return self.struct_constructor(node, found.type, arg_types)
        if kind == "variable":
            self.error("E006", node.callee.span, f"`{name}` is a {found.kind}, not a function",
                       help="a variable of this name hides the function; rename one of them")
            return ERROR_TYPE
        if kind is None:
            return self.unknown_function(node)
        for t in arg_types:
            if t.is_error:
                return ERROR_TYPE
        for arg, t in zip(node.arguments, arg_types):
            if t.is_void:
                self.error("E114", arg.span, "a void value cannot be an argument",
                           help="pass a value; a void function call has none")
                return ERROR_TYPE
        groups = found
        args = tuple(arg_types)
        user = [f for g in groups for f in g.user]
        memo = None
        if not user and self.later_builtins is None:
            # Only built-in overloads: the choice depends on the name and the
            # argument types alone (the version, stage and extensions are the
            # checker's), so a successful resolution is remembered.
            memo = self.resolved_calls
            chosen = memo.get((name, args))
            if chosen is not None:
                return self.finish_call(node, name, chosen)
        candidates = [(f, f.parameter_types, tuple(p.qualifier for p in f.parameters), f.return_type)
                      for f in user]
        if not user or self.es:
            # Desktop: "a user-defined function hides every built-in of that
            # name" (Mesa, 1.10 §4.2.3 scoping); ES: user overloads add.
            for g in groups:
                if g.builtins:
                    candidates += builtin_candidates(g.name, self.version, self.stage, self.extensions)
        if self.later_builtins is not None and (not user or self.es):
            candidates += self.later_builtin_overload(node, name, candidates, args)
        chosen = self.resolve_overload(node, name, candidates, args)
        if chosen is None:
            return ERROR_TYPE
        if memo is not None and len(memo) < _MAX_RESOLVED:
            memo[(name, args)] = chosen
        return self.finish_call(node, name, chosen)

    def finish_call(self, node: ast.Call, name: str, chosen: tuple) -> Type:
        """Record the call of the resolved overload ``chosen`` and check its
        ``out`` arguments; the type of the call."""
        target, params, qualifiers, return_type = chosen
        self.analysis.callee_of[node] = target
        extension = getattr(getattr(target, "row", None), "extension", None)
        if extension is not None and extension in self.warned_extensions:
            self.extension_used(extension, node.callee.span, f"`{name}`")
        self.analysis.call_sites[node] = self.function
        for arg, qualifier in zip(node.arguments, qualifiers):
            if qualifier in ("out", "inout"):
                # 1.10 §6.1.1: "out ... inout" arguments must be l-values.
                problem = self.lvalue_problem(arg)
                if problem is not None:
                    code, span, message, help = problem
                    self.error("E072", span, f"argument for `{qualifier}` parameter of `{name}`: {message}",
                               help=help if code == "E105" else f"pass a variable: `{qualifier}` parameters are written")
                    return ERROR_TYPE
                self.mark_write(arg, read=qualifier == "inout")
        is_user = isinstance(target, FunctionInfo)  # else a built-in FunctionSignature
        if is_user:
            target.symbol.uses.append(self._call_use(node))
            self.analysis.symbol_of[node.callee] = target.symbol
            if self.function is not None and target not in self.function.calls:
                self.function.calls.append(target)
        else:
            if self.function is not None:
                self.function.builtin_calls.add(name)
            self.builtin_constant_call(node, target, return_type)
            if name.endswith("Offset") and "Gather" not in name:
                self.texel_offset(node, target)
        return return_type

    def texel_offset(self, node: ast.Call, target) -> None:
        """GL_EXT_gpu_shader4 §8.7: the lookups "...Offset" take "a constant
        integer vector used to offset the texel locations"; GLSL 1.30 §8.7:
        "The offset value must be a constant expression."  The offset is the
        last integer parameter (a bias may follow it)."""
        params = getattr(target, "params", ())
        index = max((i for i, p in enumerate(params) if p.type.base in (ScalarKind.INT,)), default=None)
        if index is None or index < 2 or index >= len(node.arguments):
            return
        argument = node.arguments[index]
        if argument not in self.constant_nodes:
            self.error("E406", argument.span, f"the offset of `{target.name}` must be a constant expression",
                       help="write the offset as a constant, e.g. `ivec2(1, 0)`; sample at `coord + delta` "
                            "for a varying offset")

    def later_builtin_overload(self, node: ast.Call, name: str, candidates: list, args: tuple) -> list:
        """The built-in overload of the later version (the translation
        target) that takes ``args`` exactly, when no candidate of this
        version does; reported as E157.  E.g. ``min(int, int)`` is GLSL 1.30
        (§8.3 of 1.10 has only the genType overloads) but valid in 330 core."""
        from ..builtins.functions import lookup_functions

        if any(c[1] == args for c in candidates):
            return []
        for sig in lookup_functions(name, self.later_builtins, self.stage, self.extensions):
            if sig.param_types == args:
                shown = ", ".join(_describe(a) for a in args)
                self.warning("E157", node.callee.span,
                             f"no GLSL {self.version} overload of `{name}` takes ({shown}); "
                             f"accepted because GLSL {self.later_builtins} has one",
                             help="the translation is valid; the original needs a later #version "
                                  "(or a cast to float) on a strict compiler")
                return [(sig, sig.param_types, tuple(p.qualifier for p in sig.params), sig.return_type)]
        return []

    def _call_use(self, node: ast.Call):
        return Use(node.callee, node.callee.span)

    def builtin_constant_call(self, node: ast.Call, sig, return_type: Type) -> None:
        """1.20 §4.3.3: "a built-in function call whose arguments are all
        constant expressions, with the exception of the texture lookup
        functions" is a constant expression (not in 1.10; ES 1.00 §5.10)."""
        if not self.at_least(120, 100):
            return
        if sig.name in _texture_lookup_names() or sig.name in _NOT_CONSTANT \
                or not self.all_constant(node.arguments):
            return
        if any(p.qualifier != "in" for p in sig.params):
            return
        values = [self.value_of(a) for a in node.arguments]
        if None in values:
            self.constant_nodes.add(node)
            return
        self.fold(node, "fold_builtin", node.callee.name, values, return_type)

    def unknown_function(self, node: ast.Call) -> Type:
        from ..builtins.functions import all_overloads

        name = node.callee.name
        overloads = all_overloads(name)
        if overloads:
            rows = [s.row for s in overloads]
            in_version = [r for r in rows if r.in_version(self.version)]
            in_stage = [r for r in in_version if as_stage(self.stage) in r.stages]
            if in_version and not in_stage:
                stages = sorted({str(s) for r in in_version for s in r.stages})
                self.error("E075", node.callee.span, f"`{name}` is not available in {self.stage} shaders",
                           help=f"`{name}` exists only in {', '.join(stages)} shaders")
            elif in_version and all(r.extension for r in in_version):
                ext = in_version[0].extension
                self.error("E076", node.callee.span, f"`{name}` needs the extension {ext}",
                           help=f"add `#extension {ext} : enable` at the top of the shader")
            elif in_version:
                stages = sorted({str(s) for r in in_version for s in r.stages})
                self.error("E075", node.callee.span, f"`{name}` is not available in {self.stage} shaders",
                           help=f"`{name}` exists only in {', '.join(stages)} shaders")
            else:
                help, fix = self.unavailable_function_help(node)
                self.error("E076", node.callee.span, f"`{name}` is not available in GLSL {self.version}",
                           help=help, fix=fix)
            return ERROR_TYPE
        help, fix = self.undeclared_help(node.callee, function=True)
        self.error("E001", node.callee.span, f"function `{name}` is not declared", help=help, fix=fix)
        return ERROR_TYPE

    def resolve_overload(self, node: ast.Call, name: str, candidates: list, args: tuple[Type, ...]):
        exact = [c for c in candidates if c[1] == args]
        if exact:
            return exact[0]
        if self.implicit_conversions:
            loose = [c for c in candidates
                     if len(c[1]) == len(args) and all(
                         self.convertible(a, p) if q == "in" else (a == p if q == "inout" else self.convertible(p, a))
                         for a, p, q in zip(args, c[1], c[2]))]
            if len(loose) == 1:
                return loose[0]
            if len(loose) > 1:
                listed = "; ".join(self.describe_candidate(name, c) for c in loose[:_MAX_LISTED])
                self.error("E071", node.callee.span,
                           f"call of `{name}` is ambiguous: several overloads match after conversions",
                           help=f"convert the arguments explicitly; candidates: {listed}")
                return None
        shown = ", ".join(_describe(a) for a in args) or "no arguments"
        listed = "; ".join(self.describe_candidate(name, c) for c in candidates[:_MAX_LISTED])
        more = "" if len(candidates) <= _MAX_LISTED else f" (and {len(candidates) - _MAX_LISTED} more)"
        self.error("E070", node.callee.span, f"no overload of `{name}` takes ({shown})",
                   help=f"candidates: {listed}{more}" if candidates else "check the arguments")
        return None

    @staticmethod
    def describe_candidate(name: str, c) -> str:
        params = ", ".join((f"{q} " if q != "in" else "") + str(t) for t, q in zip(c[1], c[2]))
        return f"{c[3]} {name}({params})"

    # ------------------------------------------------------------------
    # Constructors

    def expr_Constructor(self, node: ast.Constructor) -> Type:
        spec = node.type
        arg_types = [self.expr(a) for a in node.arguments]
        if spec.struct is not None:
            self.error("E074", spec.span, "a struct cannot be defined inside a constructor",
                       help="define the struct first, then construct it by name")
            return ERROR_TYPE
        target = self.resolve_type(spec)
        if target.is_error or any(t.is_error for t in arg_types):
            return ERROR_TYPE
        for arg, t in zip(node.arguments, arg_types):
            if t.is_void:
                self.error("E114", arg.span, "a void value cannot be a constructor argument",
                           help="pass a value; a void function call has none")
                return ERROR_TYPE
        if isinstance(target, ArrayType):
            return self.array_constructor(node, target, arg_types)
        if isinstance(target, StructType):
            return self.struct_constructor(node, target, arg_types)
        return self.basic_constructor(node, target, arg_types)

    def finish_constructor(self, node: ast.Expr, target: Type) -> Type:
        if self.all_constant(node.arguments):
            values = [self.value_of(a) for a in node.arguments]
            if None not in values:
                self.fold(node, "fold_constructor", target, values)
            else:
                self.constant_nodes.add(node)
        return target

    def basic_constructor(self, node: ast.Constructor, target: Type, args: list[Type]) -> Type:
        """1.10 §5.4.1-5.4.2: conversion and vector/matrix constructors.
        "If there is a single scalar parameter to a vector constructor, it
        is used to initialize all components ... a matrix constructor ...
        initializes the diagonal"; otherwise "there must be enough
        components provided in the arguments to provide an initializer for
        every component ... It is an error to provide extra arguments beyond
        this last used argument."  1.10: "It is an error to construct
        matrices from other matrices" (allowed from 1.20 §5.4.2)."""
        name = str(target)
        if target.is_void or target.is_sampler or target.base is None:
            self.error("E074", node.type.span, f"`{name}` cannot be constructed",
                       help="construct scalars, vectors, matrices, structs or arrays")
            return ERROR_TYPE
        if not args:
            self.error("E073", node.span, f"`{name}(...)` needs at least one argument",
                       help=f"pass the components, e.g. `{name}(0)`")
            return ERROR_TYPE
        for arg, t in zip(node.arguments, args):
            if t.is_array or t.is_struct or t.is_sampler or t.base is None:
                self.error("E074", arg.span, f"`{name}(...)` cannot take {_describe(t)}",
                           help="constructor arguments are scalars, vectors and matrices")
                return ERROR_TYPE
        if target.is_scalar:
            if len(args) > 1:
                self.error("E073", node.span, f"`{name}(...)` takes one argument, not {len(args)}",
                           help="a scalar constructor converts a single value")
                return ERROR_TYPE
            return self.finish_constructor(node, target)
        matrices = [t for t in args if t.is_matrix]
        if target.is_matrix and matrices:
            if not self.at_least(120, 100):
                self.error("E074", node.span, f"matrices cannot be constructed from matrices in GLSL {self.version}",
                           help="build the matrix from its columns or components")
                return ERROR_TYPE
            if len(args) > 1:
                # 1.20 §5.4.2: "it is an error to have any other arguments"
                # besides a matrix given to a matrix constructor.
                self.error("E073", node.span, "a matrix argument to a matrix constructor must be the only argument",
                           help="pass just the matrix, or only scalars and vectors")
                return ERROR_TYPE
            return self.finish_constructor(node, target)
        if len(args) == 1 and args[0].is_scalar:
            return self.finish_constructor(node, target)
        needed = target.components
        total = 0
        for _i, (arg, t) in enumerate(zip(node.arguments, args)):
            if total >= needed:
                self.error("E073", arg.span, f"too many arguments to `{name}(...)`: this one is unused",
                           help=f"`{name}` has {needed} components; remove the extra arguments")
                return ERROR_TYPE
            total += t.components
        if total < needed:
            help, fix = self.too_few_components_help(node, target, total)
            self.error("E073", node.span,
                       f"not enough components for `{name}(...)`: {total} given, {needed} needed",
                       help=help, fix=fix)
            return ERROR_TYPE
        return self.finish_constructor(node, target)

    def struct_constructor(self, node: ast.Expr, target: StructType, args: list[Type]) -> Type:
        """1.10 §5.4.3: "The arguments to the constructor will be used to
        set the structure's fields, in order, using one argument per field.
        Each argument must be the same type as the field it sets" (1.20:
        or convert implicitly)."""
        if any(t.is_error for t in args):
            return ERROR_TYPE
        fields = target.fields
        if len(args) != len(fields):
            self.error("E073", node.span,
                       f"`{target.name}(...)` takes {len(fields)} argument(s), one per field, not {len(args)}",
                       help="fields: " + ", ".join(f"{f.type} {f.name}" for f in fields))
            return ERROR_TYPE
        for arg, t, f in zip(node.arguments, args, fields):
            if f.type.is_error:
                return ERROR_TYPE
            if not self.convertible(t, f.type):
                self.error("E074", arg.span, f"field `{f.name}` of `{target.name}` is `{f.type}`, not `{t}`",
                           help=f"convert the argument: `{f.type}(...)`")
                return ERROR_TYPE
        return self.finish_constructor(node, target)

    def array_constructor(self, node: ast.Constructor, target: ArrayType, args: list[Type]) -> Type:
        """1.20 §5.4.4: "Arrays can be constructed using array constructor
        syntax ... There must be exactly the same number of arguments as the
        size of the array being constructed.  If no size is present in the
        constructor, then the array is explicitly sized to the number of
        arguments provided.  The arguments are assigned in order ... Each
        argument must be the same type as the element type of the array"
        (or convert, §4.1.10)."""
        if not self.at_least(120, 300):
            help, fix = self.needs_120_help("an array constructor")
            self.error("E032", node.span, f"array constructors need GLSL 1.20 (this is {self.version})",
                       help=help or "assign the elements one by one", fix=fix)
            return ERROR_TYPE
        element = target.element
        if target.size is not None and len(args) != target.size:
            self.error("E073", node.span,
                       f"`{target}(...)` needs exactly {target.size} arguments, not {len(args)}",
                       help="pass one argument per element")
            return ERROR_TYPE
        if not args:
            self.error("E073", node.span, "an array constructor needs at least one argument",
                       help="pass one argument per element")
            return ERROR_TYPE
        for arg, t in zip(node.arguments, args):
            if not self.convertible(t, element):
                self.error("E074", arg.span, f"array element must be `{element}`, not {_describe(t)}",
                           help=f"convert the argument: `{element}(...)`")
                return ERROR_TYPE
        result = ArrayType(element, len(args))
        return self.finish_constructor(node, result)
