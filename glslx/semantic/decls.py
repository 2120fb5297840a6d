"""Declarations: types, qualifiers, variables, structs, functions.

Spec sections quoted at each check; "1.10" is GLSL 1.10.59, "1.20" GLSL
1.20.8, "ES" GLSL ES 1.00.17.  Where a spec is unclear Mesa's compiler is
the reference (the piglit tests are written against it).
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..diagnostics import Label
from ..source import Span
from ..types import ERROR_TYPE, ArrayType, StructField, StructType, Type, type_available, type_by_name, type_extension
from .analysis import STRUCT, VARIABLE, Symbol
from .scope import unsized_builtin_bound

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

STORAGE_WORDS = ("const", "attribute", "varying", "uniform", "in", "out", "inout", "buffer", "shared")
PRECISION_WORDS = ("highp", "mediump", "lowp")
INTERPOLATION_WORDS = ("flat", "smooth", "noperspective")


def _is_float_vec_or_mat(t: Type) -> bool:
    return t.is_float_based and (t.is_scalar or t.is_vector or t.is_matrix)


#: Version -> {keyword: the built-in type it names in that version's core
#: language} (filled as the checker meets them; the keyword set is finite).
_CORE_TYPES: dict = {}


def core_types(version) -> dict[str, Type]:
    """The built-in types known to be in ``version``'s core language, by
    keyword (shared by every analysis of that version)."""
    table = _CORE_TYPES.get(version)
    if table is None:
        table = {}
        if len(_CORE_TYPES) < 64:  # bounded: a fresh, unshared table beyond
            _CORE_TYPES[version] = table
    return table


class DeclarationChecks:
    """Mixin of :class:`~glslx.semantic.checker.Checker`."""

    #: :func:`core_types` of the checker's version.
    core_types: dict[str, Type]

    # ------------------------------------------------------------------
    # Types

    def resolve_type(self, spec: ast.TypeSpecifier, *, in_struct: bool = False) -> Type:
        """The type a specifier names (struct definitions are declared in
        the current scope); ``ERROR_TYPE`` after reporting a problem."""
        if spec.struct is not None:
            base = self.define_struct(spec.struct, nested=in_struct)
        else:
            base = self.type_from_name(spec.name or "", spec.span)
        if spec.array is not None and not base.is_error:
            # ES 1.00 grammar: "type_specifier_no_prec: type_specifier_nonarray
            # | type_specifier_nonarray [ constant_expression ]" (Mesa accepts
            # the sized form in 1.10 too); the unsized "float[]" is 1.20 §4.1.9.
            unsized = not spec.array.sizes or spec.array.sizes[0] is None
            if unsized and not self.at_least(120, 300):
                self.error("E032", spec.array.span,
                           f"unsized array type `{spec.name}[]` needs GLSL 1.20",
                           help="give the array a size: `float[3]`")
                return ERROR_TYPE
            return self.array_type(base, spec.array, allow_unsized=True)
        return base

    def type_from_name(self, name: str, span: Span) -> Type:
        builtin = self.core_types.get(name)
        if builtin is not None:  # a built-in type of the core language here
            return builtin
        builtin = type_by_name(name)
        if builtin is not None:
            if not type_available(name, self.version, self.extensions):
                ext = type_extension(name, self.version)
                fix = None
                if ext:
                    help = f"add `#extension {ext} : enable` before using `{name}`"
                else:
                    help, fix = self.unavailable_type_help(name)
                self.error("E008", span, f"type `{name}` is not available in GLSL {self.version}", help=help,
                           fix=fix)
                return ERROR_TYPE
            core = type_available(name, self.version)
            if not core:
                self.extension_used(type_extension(name, self.version), span, f"type `{name}`")
            else:
                self.core_types[name] = builtin
            return builtin
        symbol = self.lookup(name)
        if symbol is not None and symbol.kind == STRUCT:
            return symbol.type
        self.error("E007", span, f"unknown type `{name}`",
                   help="declare the struct before this use, or check the spelling")
        return ERROR_TYPE

    def array_type(self, element: Type, array: ast.ArraySpecifier, *, allow_unsized: bool) -> Type:
        """``element`` with the dimensions of ``array``.

        1.10 §4.1.9: "Only one-dimensional arrays may be declared"; arrays
        of arrays arrive with GLSL 4.30.  1.10 §4.1.9: "the array size must
        be an integral constant expression greater than zero"."""
        if element.is_error:
            return ERROR_TYPE
        if len(array.sizes) > 1 or element.is_array:
            self.error("E032", array.span, "arrays of arrays are not allowed in this GLSL version",
                       help="use a one-dimensional array, or a struct holding an array")
            return ERROR_TYPE
        size_expr = array.sizes[0] if array.sizes else None
        if size_expr is None:
            if not allow_unsized:
                self.error("E031", array.span, "this array needs an explicit size",
                           help="write the size between the brackets")
                return ERROR_TYPE
            return ArrayType(element, None)
        size = self.constant_int(size_expr, "an array size")
        if size is None:
            return ERROR_TYPE
        if size <= 0:
            self.error("E030", size_expr.span, f"array size must be greater than zero, not {size}",
                       help="give the array at least one element")
            return ERROR_TYPE
        return ArrayType(element, size)

    def constant_int(self, expr: ast.Expr, what: str) -> Optional[int]:
        """The value of an integral constant expression, or ``None`` after
        reporting why it is not one."""
        t = self.expr(expr)
        if t.is_error:
            return None
        if not (t.is_scalar and t.is_integer_based) or expr not in self.constant_nodes:
            self.error("E029", expr.span, f"{what} must be an integral constant expression",
                       help="use an int literal, a const int, or an expression of them")
            return None
        value = self.analysis.constants.get(expr)
        if value is None:
            self.error("E029", expr.span, f"{what} could not be evaluated as a constant",
                       help="use an int literal, a const int, or an expression of them")
            return None
        try:
            return int(value.data[0])
        except (AttributeError, IndexError, TypeError, ValueError):
            return None

    # ------------------------------------------------------------------
    # Names

    def check_name(self, name: str, span: Span, what: str) -> bool:
        """1.10 §3.7: "Identifiers starting with "gl_" are reserved for use
        by OpenGL, and may not be declared in a shader as either a variable
        or a function."  §3.7 (1.20, ES 1.00 §3.8): names containing two
        consecutive underscores "are reserved as possible future keywords"
        (Mesa warns)."""
        if name.startswith("gl_"):
            self.error("E003", span, f"{what} `{name}` uses the reserved prefix `gl_`",
                       help="rename it; names starting with `gl_` belong to OpenGL")
            return False
        if "__" in name:
            self.warning("E004", span, f"{what} `{name}` contains `__`, which is reserved",
                         help="rename it without two consecutive underscores")
        return True

    def declare(self, symbol: Symbol, name_span: Span, node: Optional[ast.Node]) -> bool:
        """Enter ``symbol`` in the current scope; 1.10 §4.2.7 (1.20
        §4.2.7): "Within one scope ... it is an error to redeclare a
        variable name"; in 1.20+ a global variable may not reuse a
        function's name either (one namespace, §4.2.6).

        A struct may not reuse a function's name in any version: 1.10
        §5.4.3 "Once a structure is defined, and its type is given a name, a
        constructor is available with the same name", so the name already
        stands for a function-call form in the scope (1.10's separate
        function namespace does not separate them; Mesa rejects both orders,
        and 1.20 §4.2.6 / ES 1.00 §4.2.6 share one namespace anyway)."""
        scope = self.scope
        existing = scope.names.get(symbol.name)
        clash_function = ((not self.separate_function_namespace or symbol.kind == "struct")
                          and symbol.name in scope.functions and scope.functions[symbol.name].has_user)
        if existing is not None or clash_function:
            labels = [Label(existing.span, "first declared here")] if existing is not None and existing.span else []
            what = "in this scope"
            if existing is None:
                first = scope.functions[symbol.name].user[0]
                labels = [Label(first.symbol.span, "function declared here")] if first.symbol.span else []
                what = "as a function"
            self.error("E002", name_span, f"`{symbol.name}` is already declared {what}",
                       help="rename one of them, or remove the second declaration", labels=labels)
            self.record_symbol(symbol, node)
            return False
        scope.names[symbol.name] = symbol
        self.record_symbol(symbol, node)
        return True

    # ------------------------------------------------------------------
    # Structs

    def define_struct(self, struct: ast.StructSpecifier, *, nested: bool = False) -> Type:
        """1.10 §4.1.8: "Structures must have at least one member
        declaration.  Member declarators cannot contain initializers ...
        Member declarators can contain arrays.  Such arrays must have a
        size specified, and the size must be an integral constant
        expression greater than zero."  Bit fields and qualifiers on
        members are not supported (ES 1.00 allows precision qualifiers)."""
        fields: list[StructField] = []
        seen: dict[str, Span] = {}
        broken = False
        if nested and self.at_least(120, 100):
            # 1.20 §4.1.8 / ES 1.00 §4.1.8: "Embedded structure definitions
            # are not supported" (Mesa: from 1.20 and in ES).
            self.error("E035", struct.span, "struct definitions cannot be nested inside a struct",
                       help="define the inner struct first, then use its name as the member type")
            broken = True
        if not struct.members:
            self.error("E035", struct.span, "a struct must have at least one member",
                       help="add a member declaration")
            broken = True
        for member in struct.members:
            for q in member.type.qualifiers:
                word = getattr(q, "word", None)
                if word in PRECISION_WORDS:
                    continue
                self.error("E035", q.span, f"struct members cannot have the qualifier `{word or 'layout'}`",
                           help="remove the qualifier; qualify the variable of the struct type instead")
            mtype = self.resolve_type(member.type.specifier, in_struct=True)
            if mtype.is_void:
                self.error("E034", member.type.specifier.span, "a struct member cannot be void",
                           help="give the member a value type")
                mtype = ERROR_TYPE
            if self.es and mtype.is_float_based and not self.has_precision(member.type):
                self.require_float_precision(member.type.specifier.span)
            for declarator in member.declarators:
                ftype = mtype
                if declarator.array is not None:
                    ftype = self.array_type(mtype, declarator.array, allow_unsized=False)
                elif ftype.is_array and not ftype.is_sized:
                    self.error("E031", member.type.specifier.span, "struct members must have a sized array type",
                               help="write the size between the brackets")
                    ftype = ERROR_TYPE
                if declarator.name in seen:
                    self.error("E035", declarator.name_span, f"duplicate struct member `{declarator.name}`",
                               help="rename one of the members",
                               labels=[Label(seen[declarator.name], "first declared here")])
                    continue
                seen[declarator.name] = declarator.name_span
                if declarator.name.startswith("gl_"):
                    self.check_name(declarator.name, declarator.name_span, "struct member")
                fields.append(StructField(declarator.name, ftype))
        name = struct.name or f"<anonymous@{struct.span.start}>"
        stype = StructType(name, tuple(fields), struct.span.start)
        if struct.name is not None:
            self.check_name(struct.name, struct.span, "struct")
            symbol = Symbol(struct.name, STRUCT, stype, (), struct, struct.span, is_global=self.scope.is_global)
            self.declare(symbol, struct.span, struct)
        return ERROR_TYPE if broken else stype

    # ------------------------------------------------------------------
    # Qualifiers

    def has_precision(self, full: ast.FullySpecifiedType) -> bool:
        if not full.qualifiers:
            return False
        return any(w in PRECISION_WORDS for w in full.words)

    def check_precision_target(self, full: ast.FullySpecifiedType, t: Type) -> None:
        """ES 1.00 §4.5.2: precision qualifiers apply to "floating point,
        integer and sampler" types; "bool" and structs take none."""
        if t.is_error or not self.has_precision(full):
            return
        element = t.element if isinstance(t, ArrayType) else t
        if element.is_sampler or (element.base is not None and not element.is_bool_based):
            return
        word = next(w for w in full.words if w in PRECISION_WORDS)
        self.error("E036", full.span, f"precision qualifier `{word}` cannot apply to `{t}`",
                   help="precision qualifiers apply to float, int and sampler types only; remove it")

    def require_float_precision(self, span: Span) -> None:
        """ES 1.00 §4.5.3: "The fragment language has no default precision
        qualifier for floating point types.  Hence for float, floating point
        vector and matrix variable declarations, either the declaration must
        include a precision qualifier or the default float precision must
        have been previously declared."""
        if self.stage != "fragment" or self.scope.default_precision("float") is not None:
            return
        self.error("E037", span, "no precision for this float type in an ES fragment shader",
                   help="add `precision mediump float;` at the top of the shader, or qualify the declaration",
                   fix=self.default_precision_fix())

    def check_qualifier_words(self, full: ast.FullySpecifiedType, *, where: str) -> tuple[str, ...]:
        """Check the qualifier keywords of a declaration (``where`` is
        ``global``, ``local``, ``parameter`` or ``return``) and return them."""
        if not full.qualifiers:
            return ()
        words = full.words
        for q in full.qualifiers:
            if isinstance(q, ast.LayoutQualifier) and not self.at_least(140, 300):
                self.error("E020", q.span, "layout qualifiers need GLSL 1.40 or ES 3.00",
                           help="remove the layout qualifier")
        storage = [w for w in words if w in STORAGE_WORDS]
        if len(storage) == 2 and where == "global" and self.geometry_varying_words(full, words):
            storage = storage[:1]  # GL_EXT_geometry_shader4 `varying in` / `varying out`
        elif storage == ["varying", "out"] and self.gpu_shader4 and where == "global":
            storage = ["out"]  # GL_EXT_gpu_shader4 `varying out` (see varying_out_words)
        if len(storage) > 1 and where != "parameter":
            span = full.qualifiers[words.index(storage[1])].span
            self.error("E040", span, f"`{storage[0]}` and `{storage[1]}` cannot be combined",
                       help="keep one storage qualifier")
        for i, word in enumerate(words):
            if word in PRECISION_WORDS and self.es is False and self.number < 130:
                # Precision qualifiers are GLSL 1.30 / ES keywords; Mesa accepts
                # them in 1.10 and 1.20 through ARB_ES2_compatibility.
                continue
            if word not in INTERPOLATION_WORDS and word not in ("buffer", "shared"):
                continue
            span = [q for q in full.qualifiers if isinstance(q, ast.Qualifier)][i].span
            if word in INTERPOLATION_WORDS and not self.at_least(130, 300):
                if self.gpu_shader4 and word in ("flat", "noperspective"):
                    self.extension_used("GL_EXT_gpu_shader4", span, f"`{word}`")
                else:
                    self.error("E020", span, f"`{word}` needs GLSL 1.30",
                               help="remove the interpolation qualifier")
            elif word in ("buffer", "shared") and not self.at_least(430, 310):
                self.error("E020", span, f"`{word}` is not a storage qualifier in GLSL {self.version}",
                           help="remove the qualifier")
        return words

    # ------------------------------------------------------------------
    # Variables

    def variable_declaration(self, decl: ast.VariableDeclaration) -> None:
        is_global = self.scope.is_global
        full = decl.type
        qualified = bool(full.qualifiers)
        if qualified:
            words = self.check_qualifier_words(full, where="global" if is_global else "local")
            words = self.varying_out_words(full, words, is_global)
            base = self.resolve_type(full.specifier)
            self.check_precision_target(full, base)
            storage = next((w for w in words if w in STORAGE_WORDS), None) if words else None
        else:  # no qualifier: none of the qualifier, precision or storage rules applies
            words, storage = (), None
            base = self.resolve_type(full.specifier)
        if not decl.declarators:
            if full.specifier.array is not None and not base.is_error:
                # `varying vec4[3];`: the grammar's single_declaration takes a bare
                # type, but an array type there declares nothing and glslang
                # rejects it in every version ("expect an array name").
                self.error("E032", full.specifier.array.span, "an array type without a name declares nothing",
                           help=f"name the array: `{full.specifier.name}[...] name;`, or remove the declaration")
                return
            if storage is not None and full.specifier.struct is None:
                self.warning("E020", full.span, "this declaration declares nothing",
                             help="add a variable name, or remove the declaration")
            return
        if qualified:
            self.check_storage(full, words, storage, is_global, base)
            self.check_plain_geometry_varying(full, words)
        for declarator in decl.declarators:
            self.variable_declarator(decl, declarator, words, storage, base, is_global)

    def check_storage(self, full: ast.FullySpecifiedType, words: tuple[str, ...], storage: Optional[str],
                      is_global: bool, base: Type) -> None:
        span = full.span
        if storage in ("in", "out", "inout") and not self.at_least(130, 300) \
                and full not in self.varying_outs:
            # 1.10 §4.3: the storage qualifiers are const, attribute, uniform
            # and varying; in/out/inout qualify function parameters only.
            help, fix = self.storage_word_help(full, storage, base, is_global)
            self.error("E020", span, f"`{storage}` can only qualify function parameters in GLSL {self.version}",
                       help=help, fix=fix)
        if storage in ("attribute", "varying", "uniform", "in", "out") and not is_global:
            # 1.10 §4.3.3-4.3.5: attribute, uniform and varying "must be
            # declared at global scope".
            if storage not in ("in", "out") or self.at_least(130, 300):
                self.error("E022", span, f"`{storage}` variables must be declared at global scope",
                           help="move the declaration outside the function")
        if storage == "attribute" and self.stage != "vertex":
            # 1.10 §4.3.3: "It is an error to use the attribute qualifier in a
            # fragment shader."
            help, fix = self.attribute_in_fragment_help(full)
            self.error("E021", span, f"`attribute` is not allowed in a {self.stage} shader", help=help, fix=fix)
        if "centroid" in words and "varying" not in words and not self.at_least(130, 300):
            # 1.20 §4.3.6: "centroid varying".
            self.error("E039", span, "`centroid` can only qualify a varying",
                       help="write `centroid varying`, or remove `centroid`")
        if "invariant" in words and storage not in ("varying", "out") and not (
                storage == "in" and self.stage == "fragment"):
            # 1.20 §4.6.1: "Only variables output from a shader can be
            # candidates for invariance" (varyings, also as fragment inputs).
            self.error("E038", span, "`invariant` can only qualify varyings and shader outputs",
                       help="remove `invariant`, or apply it to a varying")
        if base.is_error:
            return
        if self.gpu_shader4 and self.gpu_shader4_storage(full, words, storage, base):
            return
        if storage == "attribute":
            # 1.10 §4.3.3: "The attribute qualifier can be used only with the
            # data types float, vec2, vec3, vec4, mat2, mat3, and mat4.
            # Attribute variables cannot be declared as arrays or structures."
            if not _is_float_vec_or_mat(base):
                self.error("E023", full.specifier.span, f"an attribute cannot have type `{base}`",
                           help="use float, vec2-4 or mat2-4 (convert in the shader)")
        if storage == "varying":
            # 1.10 §4.3.6: "The varying qualifier can be used only with the
            # data types float, vec2, vec3, vec4, mat2, mat3, and mat4, or
            # arrays of these.  Structures cannot be varying."
            element = base.element if isinstance(base, ArrayType) else base
            if not _is_float_vec_or_mat(element):
                self.error("E024", full.specifier.span, f"a varying cannot have type `{base}`",
                           help="use float, vec2-4, mat2-4 or arrays of them")

    def variable_declarator(self, decl: ast.VariableDeclaration, declarator: ast.Declarator,
                            words: tuple[str, ...], storage: Optional[str], base: Type, is_global: bool) -> None:
        full = decl.type
        name = declarator.name
        vtype = base
        # Only geometry shaders have per-vertex inputs.
        per_vertex = self.geometry_input_type(declarator, words, base) if self.stage == "geometry" else None
        if per_vertex is not None:
            vtype = per_vertex
        elif declarator.array is not None and not base.is_error:
            if base.is_array:
                self.array_type(base, declarator.array, allow_unsized=True)
                vtype = ERROR_TYPE
            else:
                vtype = self.array_type(base, declarator.array, allow_unsized=True)
        if not vtype.is_error:
            self.check_variable_type(full, declarator, vtype, storage, is_global)
        if self.es and not vtype.is_error and vtype.is_float_based or (
                self.es and isinstance(vtype, ArrayType) and vtype.element.is_float_based):
            if not self.has_precision(full):
                self.require_float_precision(declarator.name_span)
        # The initializer is checked before the name comes into scope
        # (1.10 §4.2.2: "the scope of a name starts immediately after the
        # initializer if present").
        init_type = None
        if declarator.initializer is not None:
            init_type = self.expr(declarator.initializer)
        if name.startswith("gl_"):
            if self.builtin_redeclaration(declarator, words, storage, vtype):
                return
            self.check_name(name, declarator.name_span, "variable")
        else:
            self.check_name(name, declarator.name_span, "variable")
        if declarator.initializer is not None and not vtype.is_error:
            vtype = self.check_initializer(declarator, vtype, init_type, storage, is_global)
        if storage == "const" and declarator.initializer is None:
            # 1.10 §4.3.2: "A const variable must be initialized in its declaration."
            self.error("E025", declarator.name_span, f"const variable `{name}` has no initializer",
                       help="give it a value: `const float x = 1.0;`")
        if name in self.scope.names and self.redeclare_unsized_array(declarator, vtype):
            return
        qualifiers = tuple(words)
        symbol = Symbol(name, VARIABLE, vtype, qualifiers, declarator, declarator.name_span,
                        is_global=is_global)
        self.declare(symbol, declarator.name_span, declarator)
        init = declarator.initializer
        if storage == "const" and init is not None and init in self.constant_nodes:
            self.constant_symbols.add(symbol)
            value = self.analysis.constants.get(init)
            if value is not None:
                value = self.convert_constant(value, vtype)
                if value is not None:
                    self.symbol_values[symbol] = value

    def check_variable_type(self, full: ast.FullySpecifiedType, declarator: ast.Declarator, vtype: Type,
                            storage: Optional[str], is_global: bool) -> None:
        if vtype.is_void or (isinstance(vtype, ArrayType) and vtype.element.is_void):
            # 1.10 §4.1: "void ... can only be used as the return type of a function".
            self.error("E034", full.specifier.span, "variables cannot have type void",
                       help="give the variable a value type")
            return
        if vtype.contains_sampler and storage != "uniform":
            # 1.10 §4.1.7: "Samplers can only be declared as function
            # parameters or uniforms."
            self.error("E033", declarator.name_span,
                       f"`{declarator.name}` has a sampler type but is not a uniform",
                       help="declare samplers as `uniform` globals or pass them as parameters")
            return
        if storage == "attribute" and vtype.is_array:
            self.error("E023", declarator.name_span, "attributes cannot be arrays",
                       help="declare one attribute per element")

    def convert_constant(self, value, target: Type):
        """``value`` converted to ``target`` (1.20 implicit conversions of
        constant initializers), or ``None``."""
        if value.type == target:
            return value
        try:
            from .constant import convert_value
            return convert_value(value, target)
        except Exception:  # noqa: BLE001 - an unknown value is harmless
            return None

    def check_initializer(self, declarator: ast.Declarator, vtype: Type, init_type: Type,
                          storage: Optional[str], is_global: bool) -> Type:
        """Initializer rules; returns the variable's type (an unsized array
        takes the initializer's size, 1.20 §4.1.9)."""
        init = declarator.initializer
        if storage in ("attribute", "varying", "in", "out"):
            # 1.10 §4.3.3/4.3.6: "Attribute [and varying] variables ... cannot
            # be initialized" (declarations cannot have initializers).
            self.error("E027", init.span, f"{storage} variables cannot have an initializer",
                       help="assign the value in main() instead")
            return vtype
        if storage == "uniform" and not self.at_least(120, None):
            # 1.10 §4.3.5: "uniform ... cannot be initialized"; 1.20 §4.3.5
            # allows "uniform vec4 u = vec4(1.0);" with a constant initializer.
            self.error("E027", init.span, f"uniforms cannot have an initializer in GLSL {self.version}",
                       help="set the value from the application (glUniform), or use GLSL 1.20")
            return vtype
        if init_type.is_error:
            return vtype
        if init_type.is_void:
            self.error("E114", init.span, "the initializer has no value (void)",
                       help="initialize with an expression that has a value")
            return vtype
        if vtype.is_array and not self.at_least(120, 300):
            self.error("E113", init.span, f"arrays cannot be initialized in GLSL {self.version}",
                       help="assign the elements one by one")
            return vtype
        if isinstance(vtype, ArrayType) and vtype.size is None and isinstance(init_type, ArrayType) \
                and init_type.element == vtype.element:
            vtype = init_type
        if not self.convertible(init_type, vtype):
            if vtype.is_array:
                help, fix = "make the array sizes and element types agree", None
            elif str(init_type) == "vec4" and str(vtype) == "vec3" and self.is_homogeneous_position(init):
                help, fix = self.position_help(init, declarator.name)
            else:
                help, fix = self.conversion_help(init, init_type, vtype)
            self.error("E028", init.span, f"cannot initialize a `{vtype}` with a `{init_type}`", help=help, fix=fix)
            return vtype
        must_be_constant = storage in ("const", "uniform") or (self.es and is_global)
        if must_be_constant and init not in self.constant_nodes:
            # 1.10 §4.3.2: const initializers must be constant expressions;
            # ES 1.00 §4.3: "Initializers for global variables must be
            # constant expressions"; 1.20 §4.3.5: uniform initializers too.
            what = "const variable" if storage == "const" else (
                "uniform" if storage == "uniform" else "global variable")
            self.error("E026", init.span, f"the initializer of a {what} must be a constant expression",
                       help="use literals, const variables and constructors of them"
                       + (", or drop `const`" if storage == "const" else ""))
        return vtype

    def redeclare_unsized_array(self, declarator: ast.Declarator, vtype: Type) -> bool:
        """1.10 §4.1.9: "It is legal to declare an array without a size and
        then later re-declare the same name as an array of the same type and
        specify a size."  Returns True when ``declarator`` was such a
        redeclaration (handled here)."""
        existing = self.scope.names.get(declarator.name)
        if existing is None or existing.kind != VARIABLE or not isinstance(existing.type, ArrayType):
            return False
        if existing.type.size is not None or not isinstance(vtype, ArrayType) or vtype.size is None:
            return False
        if existing.type.element != vtype.element:
            return False
        used = self.max_index.get(existing)
        if used is not None and used[0] >= vtype.size:
            self.error("E042", declarator.name_span,
                       f"`{declarator.name}` is sized {vtype.size} but index {used[0]} was used before",
                       help="make the size larger than every index used", labels=[Label(used[1], "used here")])
        existing.type = vtype
        self.analysis.symbol_of[declarator] = existing
        return True

    def builtin_redeclaration(self, declarator: ast.Declarator, words: tuple[str, ...], storage: Optional[str],
                              vtype: Type) -> bool:
        """1.10 §7.6: gl_TexCoord may be redeclared with a size: "The size
        can be at most gl_MaxTextureCoords" and as a varying of the same
        type.  Returns True when ``declarator`` is an allowed redeclaration
        (reported here if broken), False for any other gl_ name."""
        name = declarator.name
        builtin = self.lookup(name)
        row = getattr(builtin, "row", None) if builtin is not None and builtin.kind == "builtin" else None
        if row is None or not hasattr(row, "can_redeclare") or not row.can_redeclare("size", self.version):
            return False
        bound = unsized_builtin_bound(row, self.version)
        expected = row.type_in(self.version)
        element = expected.element if isinstance(expected, ArrayType) else expected
        ok = True
        if storage != row.storage and not (storage in ("in", "out") and self.at_least(130, 300)):
            self.error("E010", declarator.name_span,
                       f"`{name}` can only be redeclared as `{row.storage} {element} {name}[]`",
                       help=f"write `{row.storage} {element} {name}[N];`")
            ok = False
        elif not isinstance(vtype, ArrayType) or vtype.element != element:
            if not vtype.is_error:
                self.error("E010", declarator.name_span,
                           f"`{name}` must keep its type `{element}[]` when redeclared",
                           help=f"write `{row.storage} {element} {name}[N];`")
            ok = False
        elif vtype.size is not None and bound is not None and vtype.size > bound:
            self.error("E010", declarator.array.span if declarator.array else declarator.name_span,
                       f"`{name}` can have at most {bound} elements", help=f"use a size of at most {bound}")
            ok = False
        if ok and vtype.size is not None:
            builtin.type = vtype
            builtin.declaration = declarator
            builtin.span = declarator.name_span
        self.analysis.symbol_of[declarator] = builtin
        return True

    # ------------------------------------------------------------------
    # Qualifier-only and precision declarations

    def qualifier_declaration(self, decl: ast.QualifierDeclaration) -> None:
        """1.20 §4.6.1: "invariant gl_Position;" makes already declared
        varyings (built-in or user) invariant."""
        words = [q.word for q in decl.qualifiers if isinstance(q, ast.Qualifier)]
        if self.geometry_layout_declaration(decl, words):
            return
        others = [w for w in words if w != "invariant"]
        if (others or len(words) != len(decl.qualifiers)) and not self.at_least(400, 310):
            # 1.20 §4.6.1 and the grammar (ES 3.00 §9 too): a declaration of
            # qualifiers and names only is "invariant IDENTIFIER"; other
            # qualifiers on a declared name (`uniform arg0;`) come with GLSL 4.00
            # and ES 3.10 (glslang: "cannot add storage ... qualifier to an
            # existing variable").
            shown = " ".join(others) or "this qualifier"
            self.error("E049", decl.span, f"`{shown}` cannot be added to an already declared name in "
                       f"GLSL {self.version}", help="declare the variable with its type: `uniform vec4 name;`")
            return
        if not self.scope.is_global and "invariant" in words:
            self.error("E038", decl.span, "`invariant` redeclarations must be at global scope",
                       help="move the declaration outside the function")
        for ident in decl.names:
            symbol = self.lookup(ident.name)
            if symbol is None:
                self.error("E001", ident.span, f"`{ident.name}` is not declared",
                           help="declare the variable before qualifying it")
                continue
            self.analysis.symbol_of[ident] = symbol
            if "invariant" in words:
                row = symbol.row
                if symbol.kind == "builtin":
                    if not (hasattr(row, "can_redeclare") and row.can_redeclare("invariant", self.version)):
                        self.error("E038", ident.span, f"`{ident.name}` cannot be declared invariant",
                                   help="only built-in outputs (gl_Position, gl_PointSize ...) can be invariant")
                    elif symbol.uses:
                        # The same rule for built-in outputs: 1.20 §4.6.1
                        # "invariant gl_Position;" is a redeclaration, and
                        # "the invariant qualifier must ... be [used] before
                        # any use of the variables".
                        self.error("E038", ident.span, f"`{ident.name}` is used before it is declared invariant",
                                   help="put the invariant declaration before the first use",
                                   labels=[Label(symbol.uses[0].span, "first used here")])
                elif symbol.storage not in ("varying", "out") and not (
                        symbol.storage == "in" and self.stage == "fragment"):
                    # as for the declaration form: a fragment input (the
                    # varying's other end, GLSL 1.30 §4.3.4) may be invariant
                    self.error("E038", ident.span, f"`{ident.name}` is not a varying or output",
                               help="only varyings and shader outputs can be invariant")
                elif any(u for u in symbol.uses):
                    # 1.20 §4.6.1: "must be made invariant before any use"
                    self.error("E038", ident.span, f"`{ident.name}` is used before it is declared invariant",
                               help="put the invariant declaration before the first use",
                               labels=[Label(symbol.uses[0].span, "first used here")])
                if "invariant" not in symbol.qualifiers:
                    symbol.qualifiers = symbol.qualifiers + ("invariant",)

    def precision_declaration(self, decl: ast.PrecisionDeclaration) -> None:
        """ES 1.00 §4.5.3: "precision precision-qualifier type;" where "the
        type ... can be int or float" (and the sampler types, which have
        default precisions)."""
        spec = decl.type
        t = self.resolve_type(spec) if spec.struct is None else ERROR_TYPE
        if t.is_error:
            return
        ok = spec.array is None and (t == type_by_name("float") or t == type_by_name("int") or t.is_sampler)
        if not ok:
            self.error("E036", spec.span, f"default precision cannot be set for `{t}`",
                       help="use `precision <qualifier> float;` or `... int;`")
            return
        self.scope.precisions[spec.name] = decl.precision

    def precision_of(self, full: ast.FullySpecifiedType) -> str:
        """The explicit precision word, or the default in scope for the type."""
        for w in full.words:
            if w in PRECISION_WORDS:
                return w
        return self.scope.default_precision(full.specifier.name or "") or ""
