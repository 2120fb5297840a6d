"""Help lines that are fixes, for the checker's errors (mixin of the Checker).

Each method returns ``(help, fix)``: the help says what to write, in the
file's own version and stage, and ``fix`` (or None) is that text as edits
(:mod:`.fixes`).  The classes of mistakes are those learners make when
they port course code: a GLSL 1.30 name in a 1.x shader, a homogeneous
position squeezed into a ``vec3``, a misspelled name, a dialect word of
another GLSL, a vertex input read in the fragment shader, a swizzle past
the end of a vector, an int where 1.10 wants a float.
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..diagnostics import Fix
from ..types import ScalarKind, Type
from . import fixes

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

Help = tuple[str, Fix | None]

#: GLSL 1.10 §5.5: "The component names x, y, z, w ..."
_SWIZZLE_SETS = ("xyzw", "rgba", "stpq")
_ZERO = {ScalarKind.FLOAT: "0.0", ScalarKind.INT: "0", ScalarKind.BOOL: "false"}
_VECTOR_PREFIX = {ScalarKind.FLOAT: "vec", ScalarKind.INT: "ivec", ScalarKind.BOOL: "bvec"}


class HelpFixes:
    """Mixin of :class:`~glslx.semantic.checker.Checker`."""

    def text(self, node: ast.Node) -> str:
        return self.source.slice(node.span) if self.source is not None else ""

    # -- names visible here ---------------------------------------------
    def visible_variables(self) -> set[str]:
        from ..builtins.variables import variables_for

        names: set[str] = set()
        scope = self.scope
        while scope is not None:
            names.update(n for n, s in scope.names.items() if s is not None)
            scope = scope.parent
        names.update(variables_for(self.version, self.stage))
        return names

    def visible_functions(self) -> set[str]:
        from ..builtins.functions import builtin_function_names, lookup_functions

        names = set(self.global_scope.functions)
        names.update(n for n in builtin_function_names(self.version)
                     if lookup_functions(n, self.version, self.stage, self.extensions))
        return names

    def undeclared_help(self, node: ast.Identifier, *, function: bool) -> Help:
        """"did you mean" by edit distance over the names visible in this
        version and stage; a ``gl_`` name is never to be declared (1.10
        §3.7: "Identifiers starting with "gl_" are reserved for use by
        OpenGL, and may not be declared in a shader")."""
        name = node.name
        if function:
            from ..types import type_by_name

            if type_by_name(name) is not None:  # a constructor of a type this version lacks
                return self.unavailable_type_help(name)
        guess = fixes.closest(name, self.visible_functions() if function else self.visible_variables())
        if guess is not None:
            return f"did you mean `{guess}`?", fixes.replace(node.span, guess, f"use `{guess}`")
        if name.startswith("gl_"):
            from ..builtins.variables import VARIABLE_ROWS

            elsewhere = None if function else fixes.closest(name, {r.name for r in VARIABLE_ROWS})
            if elsewhere is not None:
                return (f"`{elsewhere}` is not a built-in of GLSL {self.version} {self.stage} shaders; names "
                        "starting with `gl_` belong to OpenGL, so pass the value through a varying or a "
                        "uniform instead"), None
            return (f"`{name}` is not a built-in of GLSL {self.version} {self.stage} shaders, and names starting "
                    "with `gl_` belong to OpenGL: check the spelling against the built-ins"), None
        if function:
            return "define the function above this call, or check the spelling", None
        return "declare it before this use, or check the spelling", None

    def field_help(self, node: ast.FieldAccess, struct) -> Help:
        """"did you mean" over the struct's fields (``gl_LightSource[0].postion``)."""
        names = [f.name for f in struct.fields]
        listed = f"its fields are: {', '.join(names)}"
        guess = fixes.closest(node.field, names)
        if guess is None or self.source is None:
            return listed, None
        start = node.span.end - len(node.field)
        if self.source.text[start:node.span.end] != node.field:
            return f"did you mean `{guess}`? ({listed})", None
        from ..source import Span
        return (f"did you mean `{guess}`? ({listed})",
                fixes.replace(Span(start, node.span.end), guess, f"use `{guess}`"))

    # -- versions ---------------------------------------------------------
    def unavailable_function_help(self, node: ast.Call) -> Help:
        """GLSL 1.10/1.20 §8.7 name each texture lookup by its sampler
        (``texture2D``, ``textureCube`` ...); ``texture`` is GLSL 1.30.  A
        function of a later 1.x version needs its ``#version``."""
        from ..builtins.functions import all_overloads

        name = node.callee.name
        legacy = fixes.LEGACY_TEXTURE.get(name)
        if legacy is not None and node.arguments:
            sampler = self.analysis.types.get(node.arguments[0])
            sampler_name = getattr(sampler, "name", None) or str(sampler)
            replacement = legacy.get(sampler_name)
            if self.es and sampler_name not in fixes.ES_SAMPLERS:
                replacement = None
            if replacement is not None:
                return (f"`{name}` is GLSL 1.30; GLSL {self.version} names the lookup by its sampler: "
                        f"`{replacement}(...)` for a `{sampler_name}`",
                        fixes.replace(node.callee.span, replacement, f"use `{replacement}`"))
        rows = [s.row for s in all_overloads(name) if not getattr(s.row, "extension", None)]
        if self.es:
            return f"`{name}` is not part of GLSL ES {self.number // 100}.00; compute it by hand", None
        since = min((r.since for r in rows if r.since is not None), default=None)
        if since == 120 and self.number == 110:
            return (fixes.version_help(self.version, 120, f"`{name}`"), fixes.version_fix(self.source, 120))
        if since is not None:
            return (f"`{name}` needs GLSL {since // 100}.{since % 100 // 10} (this file is GLSL {self.number}); "
                    "compute it by hand in this version", None)
        return "use the function of this version that replaces it", None

    def needs_120_help(self, what: str) -> Help:
        """A GLSL 1.20 feature in a 1.10 file: set ``#version 120``."""
        if self.es or self.number != 110 or self.source is None:
            return "", None
        return fixes.version_help(self.version, 120, what), fixes.version_fix(self.source, 120)

    def storage_word_help(self, full: ast.FullySpecifiedType, storage: str, base: Type, is_global: bool) -> Help:
        """GLSL 1.30's global ``in``/``out`` in a 1.x shader: 1.10 §4.3 has
        ``attribute`` (vertex inputs, "float, vec2, vec3, vec4, mat2, mat3,
        and mat4" only, §4.3.3) and ``varying`` (between the stages, §4.3.6);
        a 1.x fragment shader writes ``gl_FragColor`` instead of an ``out``."""
        word = {("vertex", "in"): "attribute", ("vertex", "out"): "varying",
                ("fragment", "in"): "varying"}.get((self.stage, storage))
        if self.stage == "fragment" and storage == "out":
            return (f"GLSL {self.version} fragment shaders have no `out` variables: remove this declaration "
                    "and write the colour to `gl_FragColor`"), None
        if word is None or not is_global:
            return "use `attribute` or `varying` for shader inputs and outputs", None
        help = f"`{storage}` is GLSL 1.30; GLSL {self.version} {self.stage} shaders write `{word}`"
        if word == "attribute" and not base.is_float_based:
            return help + " (attributes are float, vecN or matN)", None
        qualifier = next((q for q in full.qualifiers if getattr(q, "word", None) == storage), None)
        if qualifier is None:
            return help, None
        return help, fixes.replace(qualifier.span, word, f"write `{word}`")

    def unavailable_type_help(self, name: str) -> Help:
        """A type of a later version: GLSL 1.20 adds the non-square matrices
        (1.20 §4.1.6); ``uint``, ``uvecN`` and the integer samplers are 1.30."""
        from ..types import type_since

        since = type_since(name, self.es)
        if since == 120 and not self.es and self.number == 110:
            return self.needs_120_help(f"`{name}`")
        if since is not None:
            shown = f"{since // 100}.{since % 100:02d}" if not self.es else f"ES {since // 100}.00"
            return (f"`{name}` is GLSL {shown} (this file is GLSL {self.version}); "
                    "use a type of this version", None)
        return f"`{name}` is not a type in GLSL {self.version}; use a type that exists there", None

    def default_precision_fix(self) -> Optional[Fix]:
        """ES 1.00 §4.5.3: the fragment language has no default float
        precision; ``precision mediump float;`` before the first declaration
        gives one (mediump is what every ES fragment shader supports)."""
        offset = fixes.first_declaration_offset(self.unit) if self.unit is not None else None
        if offset is None:
            return None
        from ..source import Span
        return fixes.replace(Span(offset, offset), "precision mediump float;\n", "declare a default precision")

    def attribute_in_fragment_help(self, full: ast.FullySpecifiedType) -> Help:
        """1.10 §4.3.3: attributes are vertex inputs; the fragment stage receives through ``varying``."""
        help = "attributes are vertex inputs; use `varying` to receive values in this stage"
        qualifier = next((q for q in full.qualifiers if getattr(q, "word", None) == "attribute"), None)
        if qualifier is None or self.stage != "fragment":
            return help, None
        return (f"{help}: write `varying` and assign it in the vertex shader",
                fixes.replace(qualifier.span, "varying", "write `varying`"))

    # -- stages ---------------------------------------------------------
    def stage_input_help(self, node: ast.Identifier, row) -> Help:
        """A vertex input (``gl_Normal``, ``gl_Vertex``, ``gl_MultiTexCoordN``)
        read in a fragment shader: 1.10 §7.3 makes them "available only in
        the vertex language"; pass the value through a varying (§4.3.6)."""
        name = node.name
        type_name = str(row.type)
        base = "v" + name[3:]
        taken = self.visible_variables()
        varying = fixes.fresh_name(base, taken)
        help = (f"`{name}` is a vertex input; pass it through a varying: in the vertex shader declare "
                f"`varying {type_name} {varying};` and write `{varying} = {name};` in main(), and here "
                f"declare `varying {type_name} {varying};` and read `{varying}`")
        offset = fixes.first_declaration_offset(self.unit) if self.unit is not None else None
        if offset is None:
            return help, None
        from ..source import Span
        return help, fixes.edits([(Span(offset, offset), f"varying {type_name} {varying};\n"),
                                  (node.span, varying)], f"read `{varying}`")

    # -- positions and conversions ----------------------------------------
    def is_homogeneous_position(self, value: ast.Expr) -> bool:
        """A point in homogeneous form: ``gl_Vertex``, ``ftransform()``,
        ``vec4(p, 1.0)``, or ``M * q`` with a 4x4 matrix ``M`` and such a
        point ``q``.  (``M * vec4(n, 0.0)`` is a direction: w is 0 and must
        not be divided by.)"""
        while isinstance(value, ast.BinaryOp) and value.op == "*":
            left = self.analysis.types.get(value.left)
            if left is None or str(left) != "mat4":
                return False
            value = value.right
        if isinstance(value, ast.Identifier):
            return value.name == "gl_Vertex"
        if isinstance(value, ast.Call):
            return value.callee.name == "ftransform"
        if isinstance(value, ast.Constructor) and len(value.arguments) == 2:
            w = self.analysis.constants.get(value.arguments[1])
            try:
                return w is not None and float(w.scalar()) == 1.0
            except (TypeError, ValueError, AttributeError):
                return False
        return False

    def position_help(self, value: ast.Expr, target: str) -> Help:
        """The lecture: "Store a position in space as a vec3 ... vec4 myvert4 =
        gl_ModelViewMatrix * gl_Vertex; vec3 myvert = myvert4.xyz / myvert4.w;"."""
        help = ("a vec4 position is homogeneous: keep it in a vec4 and divide by its w "
                f"(`vec4 p4 = ...; {target} = p4.xyz / p4.w;`), not `.xyz`")
        statement = self.current_statement
        if self.source is None or statement is None or getattr(self, "braceless", None) is statement:
            return help, None
        taken = self.visible_variables()
        if isinstance(statement, ast.DeclarationStatement):
            declaration = statement.declaration
            if not isinstance(declaration, ast.VariableDeclaration) or len(declaration.declarators) != 1:
                return help, None
            declarator = declaration.declarators[0]
            if declarator.initializer is not value or declaration.type.qualifiers:
                return help, None
            name = fixes.fresh_name(f"{declarator.name}4", taken | {declarator.name})
            second = f"{self.text(declaration.type)} {declarator.name} = {name}.xyz / {name}.w;"
        elif isinstance(statement, ast.ExpressionStatement) and isinstance(statement.expression, ast.Assignment) \
                and statement.expression.value is value and statement.expression.op == "=":
            target_text = self.text(statement.expression.target)
            name = fixes.fresh_name(f"{target_text}4" if target_text.isidentifier() else "p4", taken)
            second = f"{target_text} = {name}.xyz / {name}.w;"
        else:
            return help, None
        indent = fixes.line_indent(self.source, statement.span.start)
        replacement = f"vec4 {name} = {self.text(value)};\n{indent}{second}"
        help = (f"a vec4 position is homogeneous: keep it in a vec4 and divide by its w "
                f"(`vec4 {name} = ...; {second}`), not `.xyz`")
        return help, fixes.replace(statement.span, replacement, "divide by w")

    def conversion_help(self, value: ast.Expr, value_type: Type, target: Type) -> Help:
        """1.10 §4.1.10 (and ES 1.00): "There are no implicit conversions";
        a decimal int literal becomes a float literal, anything else a
        constructor call."""
        if target.base is None or value_type.base is None or value_type.components != target.components:
            if value_type.is_vector and target.is_vector:
                return "select components with a swizzle or build the value with a constructor", None
            return "make both sides the same type", None
        if isinstance(value, ast.IntLiteral) and target.base is ScalarKind.FLOAT:
            literal = fixes.float_literal(value)
            if literal is not None:
                return (f"GLSL {self.version} has no implicit int-to-float conversion: write `{literal}`",
                        fixes.replace(value.span, literal, f"write `{literal}`"))
        text = f"{target}({self.text(value)})"
        return (f"GLSL {self.version} converts only explicitly: write `{text}`",
                fixes.replace(value.span, text, f"convert with `{target}(...)`"))

    def mixed_operands_help(self, op: str, left: ast.Expr, lt: Type, right: ast.Expr, rt: Type) -> Help:
        """An int operand where 1.10 needs a float (1.10 §5.9: "The two
        operands must be the same type"; no implicit conversions before
        1.20).  A loop counter compared with a float bound keeps the int
        counter and converts the bound."""
        ints = {ScalarKind.INT}
        if not ({lt.base, rt.base} == {ScalarKind.INT, ScalarKind.FLOAT}) or lt.is_matrix or rt.is_matrix:
            return "", None
        int_node, int_type = (left, lt) if lt.base in ints else (right, rt)
        float_node = right if int_node is left else left
        if op in ("<", ">", "<=", ">=", "==", "!=") and self.in_for_condition \
                and isinstance(int_node, ast.Identifier) and int_type.is_scalar:
            text = f"int({self.text(float_node)})"
            return (f"GLSL {self.version} has no implicit conversions: keep the int counter and convert "
                    f"the bound, `{self.text(int_node)} {op} {text}`",
                    fixes.replace(float_node.span, text, f"write `{text}`"))
        if isinstance(int_node, ast.IntLiteral):
            literal = fixes.float_literal(int_node)
            if literal is not None:
                return (f"GLSL {self.version} has no implicit int-to-float conversion: write `{literal}`",
                        fixes.replace(int_node.span, literal, f"write `{literal}`"))
        constructor = "float" if int_type.is_scalar else f"vec{int_type.components}"
        text = f"{constructor}({self.text(int_node)})"
        return (f"GLSL {self.version} has no implicit int-to-float conversion: write `{text}`",
                fixes.replace(int_node.span, text, f"write `{text}`"))

    def too_few_components_help(self, node, target: Type, total: int) -> Help:
        """1.10 §5.4.2: a vector constructor needs enough components unless it
        is given one scalar.  A vec4 built from a vec3 is the usual case:
        `1.0` as w for a point or a colour's alpha, `0.0` for a direction."""
        needed = target.components
        help = f"pass {needed} components, or a single scalar to fill them all"
        if target.base not in _ZERO or not node.arguments or node.span.expansion is not None:
            return help, None
        if needed == 4 and total == 3 and target.base is ScalarKind.FLOAT:
            text = f"{self.text(node)[:-1].rstrip()}, 1.0)"
            return (f"a vec4 needs a fourth component: `{text}` for a point or a colour "
                    "(write `0.0` instead for a direction)", fixes.replace(node.span, text, "add w = 1.0"))
        fill = ", ".join([_ZERO[target.base]] * (needed - total))
        text = f"{self.text(node)[:-1].rstrip()}, {fill})"
        return f"{help}: `{text}` fills the rest with zero", fixes.replace(node.span, text, "fill with zero")

    # -- swizzles -----------------------------------------------------------
    def swizzle_help(self, node: ast.FieldAccess, base: Type, name: str, letters: str) -> Help:
        """1.10 §5.5: "It is illegal to use a component beyond the vector's
        size".  The fix keeps the components that exist and fills the rest
        with zero, so the result has the type the swizzle asked for."""
        size = base.components
        exists = ", ".join(letters[:size])
        help = f"a {base} has components {exists}"
        if self.lvalue_depth or not fixes.is_simple(node.base) or base.base not in _ZERO:
            return help, None
        base_text = self.text(node.base)
        zero = _ZERO[base.base]
        parts: list[str] = []
        run = ""
        for letter in name:
            if letters.index(letter) < size:
                run += letter
                continue
            if run:
                parts.append(f"{base_text}.{run}")
                run = ""
            parts.append(zero)
        if run:
            parts.append(f"{base_text}.{run}")
        if len(name) == 1:
            text = zero
            said = f"`.{name}` does not exist, so write its value, `{text}`"
        else:
            text = f"{_VECTOR_PREFIX[base.base]}{len(name)}({', '.join(parts)})"
            said = f"`{text}` keeps those and makes the missing ones zero"
        return f"{help}; {said}", fixes.replace(node.span, text, f"write `{text}`")
