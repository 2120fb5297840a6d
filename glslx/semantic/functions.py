"""Function declarations: prototypes, definitions, parameters, and
redeclarations of built-in functions.

Spec sections quoted at each check; "1.10" is GLSL 1.10.59, "1.20" GLSL
1.20.8, "ES" GLSL ES 1.00.17.  Where a spec is unclear Mesa's compiler is
the reference (the piglit tests are written against it).
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..diagnostics import Label
from ..types import ERROR_TYPE, ArrayType, Type
from .analysis import FUNCTION, PARAMETER, FunctionInfo, ParameterInfo, Symbol
from .decls import INTERPOLATION_WORDS, STORAGE_WORDS
from .scope import FunctionGroup

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional


class FunctionDeclarationChecks:
    """Mixin of :class:`~glslx.semantic.checker.Checker`."""

    def function_prototype(self, proto: ast.FunctionPrototype, definition: Optional[ast.FunctionDefinition]
                           ) -> Optional[FunctionInfo]:
        if not self.scope.is_global:
            if definition is None and not self.es and self.number < 120:
                return self.local_prototype(proto)
            # 1.20 §6.1 and ES 1.00 §6.1: "Function declarations (prototypes)
            # cannot occur inside of functions; they must be at global scope"
            # (1.10 allows prototypes, never definitions, in a function).
            self.error("E058", proto.name_span, "functions can only be declared at global scope"
                       + ("" if definition is not None else f" in GLSL {self.version}"),
                       help="move the function outside the enclosing function"
                       if definition is not None else "move the prototype before the function that calls it")
            # A misplaced prototype still declares the function, so its calls
            # report nothing more.
            return self.local_prototype(proto) if definition is None else None
        words = self.check_qualifier_words(proto.return_type, where="return")
        for q in proto.return_type.qualifiers:
            word = getattr(q, "word", None)
            if word in STORAGE_WORDS or word in ("invariant", "centroid") or word in INTERPOLATION_WORDS:
                self.error("E020", q.span, f"a return type cannot be qualified `{word}`",
                           help="remove the qualifier")
        return_type = self.resolve_type(proto.return_type.specifier)
        self.check_precision_target(proto.return_type, return_type)
        if not return_type.is_error:
            if return_type.contains_sampler:
                # 1.10 §4.1.7: samplers can only be uniforms or parameters.
                self.error("E061", proto.return_type.span, "functions cannot return samplers",
                           help="pass the sampler as a parameter instead")
            elif isinstance(return_type, ArrayType) and return_type.size is None:
                self.error("E031", proto.return_type.span, "a function cannot return an unsized array",
                           help="give the array type a size: `vec4[6]`")
            elif return_type.is_array and not self.at_least(120, 300):
                self.error("E061", proto.return_type.span, f"functions cannot return arrays in GLSL {self.version}",
                           help="return a struct holding the array, or write through an out parameter")
            elif self.es and return_type.is_float_based and not self.has_precision(proto.return_type):
                self.require_float_precision(proto.return_type.span)
        params = [self.parameter(p) for p in proto.parameters]
        name = proto.name
        if name.startswith("gl_") or "__" in name:
            self.check_name(name, proto.name_span, "function")
        if name == "main":
            # 1.10 §7 / §2.x: "void main()" - Mesa: "main() must return void"
            # and "main() must not take any parameters".
            if not return_type.is_error and not return_type.is_void:
                self.error("E054", proto.return_type.span, "`main` must return void",
                           help="declare it as `void main()`")
            if params:
                self.error("E054", proto.name_span, "`main` cannot take parameters",
                           help="declare it as `void main()`")
        param_types = tuple(p.type for p in params)
        group = self.global_scope.functions.get(name)
        if group is None:
            existing = self.global_scope.names.get(name)
            if existing is not None and existing.kind != "struct" and self.separate_function_namespace:
                existing = None  # 1.10: variables and functions do not clash
            if existing is not None:
                self.error("E002", proto.name_span, f"`{name}` is already declared as a {existing.kind}",
                           help="rename the function or the other declaration",
                           labels=[Label(existing.span, "declared here")] if existing.span else [])
                return None
            group = FunctionGroup(name)
            self.global_scope.functions[name] = group
        if self.es:
            self.check_builtin_redeclared(proto, param_types)
        info = next((f for f in group.user if f.parameter_types == param_types), None)
        if info is None:
            symbol = Symbol(name, FUNCTION, return_type, tuple(words), proto, proto.name_span, is_global=True)
            info = FunctionInfo(name, return_type, tuple(params), symbol)
            group.user.append(info)
            self.analysis.functions.append(info)
            self.record_symbol(symbol, proto)
        else:
            self.analysis.symbol_of[proto] = info.symbol
            first = info.definition.prototype if info.definition else info.prototypes[0]
            if not return_type.is_error and not info.return_type.is_error and return_type != info.return_type:
                # 1.10 §6.1: "a function cannot be overloaded by return type alone"
                self.error("E052", proto.return_type.span,
                           f"`{name}` was declared returning `{info.return_type}`, here `{return_type}`",
                           help="functions cannot differ only by return type; make the declarations agree",
                           labels=[Label(first.name_span, "earlier declaration")])
            elif self.es and self.precision_of(proto.return_type) != self.precision_of(first.return_type):
                # ES 1.00 §6.1: a definition must match its prototype,
                # precision qualifiers included (Mesa).
                self.error("E051", proto.return_type.span,
                           f"the return precision of `{name}` differs from an earlier declaration",
                           help="write the same precision qualifier in the prototype and the definition",
                           labels=[Label(first.name_span, "earlier declaration")])
            elif tuple(p.qualifier for p in params) != tuple(p.qualifier for p in info.parameters):
                self.error("E051", proto.name_span,
                           f"parameter qualifiers of `{name}` differ from an earlier declaration",
                           help="use the same in/out/inout qualifiers in every declaration",
                           labels=[Label(first.name_span, "earlier declaration")])
            if definition is None and self.es and self.number < 300 and info.prototypes:
                # ES 1.00 §4.2.7 (Mesa, glslang): a function prototype may not
                # be repeated.
                self.error("E062", proto.name_span, f"`{info.signature}` is already declared",
                           help="remove the repeated prototype",
                           labels=[Label(info.prototypes[0].name_span, "first declaration")])
            if definition is not None and info.definition is not None:
                # 1.10 §6.1: "A function can ... only [have] one definition."
                self.error("E050", proto.name_span, f"`{info.signature}` is already defined",
                           help="remove one of the definitions, or change its parameters",
                           labels=[Label(info.definition.prototype.name_span, "first definition")])
                return None
        if definition is not None:
            info.definition = definition
            info.parameters = tuple(params)
        else:
            info.prototypes.append(proto)
        return info

    def local_prototype(self, proto: ast.FunctionPrototype) -> Optional[FunctionInfo]:
        """A prototype inside a function body, which GLSL 1.10 allows: its
        grammar takes a ``function_prototype`` as a declaration statement,
        and only 1.20 §6.1 adds "Function declarations (prototypes) cannot
        occur inside of functions".  The definition is global, so the
        prototype declares the global function (the same overload set).  The
        checker then sees the name from here on, outside the enclosing
        function too: looser than 1.10's block scoping, never stricter."""
        local = self.scope
        self.scope = self.global_scope
        try:
            return self.function_prototype(proto, None)
        finally:
            self.scope = local

    def check_builtin_redeclared(self, proto: ast.FunctionPrototype, param_types: tuple[Type, ...]) -> None:
        """ES 1.00 §6.1: built-in functions may be overloaded but "it is an
        error to redefine ... a built-in function" (Mesa, glslang)."""
        self.builtin_scope.fill(proto.name)
        builtin = self.builtin_scope.functions.get(proto.name)
        if builtin is None:
            return
        for sig in builtin.builtins:
            if sig.param_types == param_types:
                self.error("E060", proto.name_span, f"`{proto.name}` redefines a built-in function",
                           help="rename the function; built-in functions cannot be redeclared in GLSL ES")
                return

    def parameter(self, param: ast.Parameter) -> ParameterInfo:
        """1.10 §6.1.1: parameter qualifiers are ``const``, ``in``, ``out``,
        ``inout``; "const ... cannot be used with out or inout"."""
        words = self.check_qualifier_words(param.type, where="parameter")
        qualifier = "in"
        for w in words:
            if w in ("out", "inout"):
                qualifier = w
        is_const = "const" in words
        for q in param.type.qualifiers:
            word = getattr(q, "word", None)
            if word in ("attribute", "varying", "uniform", "invariant", "centroid", "buffer", "shared") \
                    or word in INTERPOLATION_WORDS:
                self.error("E041", q.span, f"a parameter cannot be qualified `{word}`",
                           help="parameters take only const, in, out, inout and precision qualifiers")
        if is_const and qualifier != "in":
            self.error("E041", param.type.span, f"a `const` parameter cannot be `{qualifier}`",
                       help="remove `const`, or make the parameter `in`")
            is_const = False  # reported once; writes to it are not errors too
        t = self.resolve_type(param.type.specifier)
        self.check_precision_target(param.type, t)
        if param.array is not None and not t.is_error:
            t = self.array_type(t, param.array, allow_unsized=False)
        elif isinstance(t, ArrayType) and t.size is None:
            self.error("E031", param.type.specifier.span, "array parameters need a size",
                       help="write the size between the brackets")
            t = ERROR_TYPE
        if t.is_void:
            self.error("E034", param.type.specifier.span, "a parameter cannot be void",
                       help="remove the parameter, or give it a value type")
            t = ERROR_TYPE
        if not t.is_error and t.is_array and qualifier != "in" and not self.at_least(120, 100):
            # 1.10 §5.8: "non-dereferenced arrays ... cannot be l-values", so
            # they cannot be out or inout parameters (allowed from 1.20; Mesa).
            self.error("E041", param.type.span, f"an array parameter cannot be `{qualifier}` in GLSL {self.version}",
                       help="pass a struct holding the array, or use GLSL 1.20")
        if not t.is_error and t.contains_sampler and qualifier != "in":
            # 1.10 §4.1.7: "[samplers] cannot be used as out or inout function parameters."
            self.error("E041", param.type.span, f"a sampler parameter cannot be `{qualifier}`",
                       help="pass samplers as `in` parameters")
        if self.es and not t.is_error and t.is_float_based and not self.has_precision(param.type):
            self.require_float_precision(param.type.specifier.span)
        return ParameterInfo(param.name, t, qualifier, is_const)

    def declare_parameters(self, proto: ast.FunctionPrototype, info: FunctionInfo) -> None:
        """The parameters of a definition, in the body's scope.

        A parameter without a name is legal GLSL (the 1.10/1.20/ES 1.00
        grammars build a definition from the same ``function_prototype`` as a
        declaration, whose ``parameter_declaration`` may be a bare type, and
        §6.1 forbids nothing more), and glslang accepts it; Mesa rejects it
        in a definition ("formal parameter lacks a name"), so E063 warns."""
        for param, pinfo in zip(proto.parameters, info.parameters):
            if param.name is None:
                if not pinfo.type.is_void:
                    self.warning("E063", param.span, "this parameter of a function definition has no name",
                                 help="name the parameter: Mesa rejects unnamed parameters in a definition")
                continue
            self.check_name(param.name, param.span, "parameter")
            qualifiers = (("const",) if pinfo.is_const else ()) + (pinfo.qualifier,)
            symbol = Symbol(param.name, PARAMETER, pinfo.type, qualifiers, param, param.span)
            self.declare(symbol, param.span, param)
