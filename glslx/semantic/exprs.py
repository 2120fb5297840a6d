"""Expressions: literals, names, operators, assignments and l-values
(fields, swizzles and indexing are :mod:`.access`'s).

GLSL 1.10 §5 (1.20 §5, ES 1.00 §5).  Every checked expression gets a type
in ``Analysis.types``; one that is a constant expression (§4.3.3 / ES
§5.10) is added to ``constant_nodes`` and, when the folder can evaluate
it, its value goes to ``Analysis.constants``.
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..ast.visit import method_for
from ..source import Span
from ..types import (
    BOOL,
    ERROR_TYPE,
    FLOAT,
    INT,
    UINT,
    ScalarKind,
    Type,
    can_implicitly_convert,
    matrix_of,
    vector_of,
)

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

try:  # the folder is optional: without it constants are simply unknown
    from . import constant as _constant
    from . import constant_builtins as _constant_builtins
    from .constant import ConstantError
except ImportError:  # pragma: no cover
    _constant = _constant_builtins = None

    class ConstantError(Exception):
        pass


_RESERVED_BEFORE_130 = ("%", "<<", ">>", "&", "|", "^")
_ARITHMETIC = ("+", "-", "*", "/")



#: The most entries a remembered table takes.
_MAX_REMEMBERED = 4096
#: (literal's class, value, id(its scalar type)) -> its constant value.
_LITERALS: dict[tuple, object] = {}
#: Version -> {(operator, id(left type), id(right type)): (left, right, result)}.
_BINARY_RESULTS: dict = {}


def binary_results(version) -> dict:
    """The binary operator results remembered for ``version`` (see
    :meth:`ExpressionChecks.binary`)."""
    table = _BINARY_RESULTS.get(version)
    if table is None:
        table = {}
        if len(_BINARY_RESULTS) < 64:  # bounded: a fresh, unshared table beyond
            _BINARY_RESULTS[version] = table
    return table


#: (checker class, prefix) -> {node class: method or None}
_DISPATCH: dict[tuple[type, str], dict] = {}


def dispatch_table(walker: type, prefix: str) -> dict:
    """The table of ``<prefix><ClassName>`` methods of ``walker``, filled
    on first use of each node class (one dict hit per node instead of a
    call of :func:`~glslx.ast.visit.method_for`)."""
    return _DISPATCH.setdefault((walker, prefix), {})


def _describe(t: Type) -> str:
    return "void" if t.is_void else f"`{t}`"


class ExpressionChecks:
    """Mixin of :class:`~glslx.semantic.checker.Checker`."""

    # ------------------------------------------------------------------
    # Dispatch and constants

    #: Node class -> ``expr_<ClassName>`` (or None), per checker class (set
    #: by the checker from :func:`dispatch_table`).
    expr_methods: dict

    def expr(self, node: ast.Expr) -> Type:
        try:
            method = self.expr_methods[node.__class__]
        except KeyError:
            method = self.expr_methods[node.__class__] = method_for(self.__class__, node.__class__, "expr_")
        if method is None:
            self.error("E101", node.span, f"`{type(node).__name__}` expressions are not supported here",
                       help="rewrite the expression with GLSL 1.x operators")
            return self.set_type(node, ERROR_TYPE)
        type_ = method(self, node)
        self.types[node] = type_
        return type_

    def fold(self, node: ast.Node, function: str, *args) -> None:
        """Mark ``node`` constant and try to evaluate it with the folder."""
        self.constant_nodes.add(node)
        if _constant is None:
            return
        try:
            # fold_builtin lives in constant_builtins (which builds on constant)
            folder = getattr(_constant, function, None) or getattr(_constant_builtins, function)
            value = folder(*args)
        except ConstantError as exc:
            self.warning("E200", node.span, f"constant expression cannot be evaluated: {exc}",
                         help="change the operands so the expression has a defined value")
            return
        except Exception:  # noqa: BLE001 - an unfoldable value is just unknown
            return
        if value is not None:
            self.analysis.constants[node] = value

    def value_of(self, node: ast.Node):
        return self.constants.get(node)

    def all_constant(self, nodes) -> bool:
        return all(n in self.constant_nodes for n in nodes)

    def convertible(self, src: Type, dst: Type) -> bool:
        # The common case first: the very same (interned) type.
        return src is dst or can_implicitly_convert(src, dst, self.version)

    # ------------------------------------------------------------------
    # Literals and names

    def expr_IntLiteral(self, node: ast.IntLiteral) -> Type:
        t = UINT if node.unsigned else INT
        if node.unsigned and not self.integer_features(node.span, "the `u` literal suffix"):
            self.error("E008", node.span, "unsigned literals need GLSL 1.30",
                       help="remove the `u` suffix")
            return ERROR_TYPE
        self.fold_literal(node, node.value, t)
        return t

    def expr_FloatLiteral(self, node: ast.FloatLiteral) -> Type:
        self.fold_literal(node, node.value, FLOAT)
        return FLOAT

    def expr_BoolLiteral(self, node: ast.BoolLiteral) -> Type:
        self.fold_literal(node, node.value, BOOL)
        return BOOL

    def fold_literal(self, node: ast.Expr, value, t: Type) -> None:
        self.constant_nodes.add(node)
        if _constant is not None:
            # ``t`` is one of the scalar constants (BOOL, INT, UINT, FLOAT),
            # which live as long as the module; values are immutable.
            key = (value.__class__, value, id(t))
            known = _LITERALS.get(key)
            if known is not None:
                self.constants[node] = known
                return
            try:
                known = _constant.from_literal(value, t)
            except Exception:  # noqa: BLE001
                return
            self.constants[node] = known
            if len(_LITERALS) < _MAX_REMEMBERED:
                _LITERALS[key] = known

    def expr_Identifier(self, node: ast.Identifier) -> Type:
        symbol = self.lookup(node.name)
        if symbol is None:
            kind, found = self.lookup_function_scope(node.name)
            if kind == "functions":
                self.error("E005", node.span, f"`{node.name}` is a function, not a variable",
                           help=f"call it: `{node.name}(...)`")
            elif node.name.startswith("gl_") and self.builtin_elsewhere(node):
                pass
            else:
                help, fix = self.undeclared_help(node, function=False)
                self.error("E001", node.span, f"`{node.name}` is not declared", help=help, fix=fix)
            return ERROR_TYPE
        if symbol.kind == "struct":
            self.error("E005", node.span, f"`{node.name}` is a type, not a variable",
                       help=f"construct a value: `{node.name}(...)`")
            return ERROR_TYPE
        self.record_use(symbol, node)
        if symbol in self.constant_symbols or (symbol.kind == "builtin" and symbol.storage == "const"):
            self.constant_nodes.add(node)
            value = self.symbol_values.get(symbol)
            if value is None and symbol.kind == "builtin" and _constant is not None:
                from .scope import constant_limit
                limit = constant_limit(node.name, self.version, self.extensions)
                if limit is not None:
                    value = _constant.from_literal(limit, INT)
                    self.symbol_values[symbol] = value
            if value is not None:
                self.analysis.constants[node] = value
        return symbol.type

    def builtin_elsewhere(self, node: ast.Identifier) -> bool:
        """Report a built-in variable used outside its stage or version
        (E009); False when ``node`` names no built-in at all."""
        from ..builtins.variables import variable_rows

        rows = variable_rows(node.name)
        if not rows:
            return False
        if self.geometry_builtin_without_extension(node, rows):
            return True
        stages = sorted({str(s) for r in rows if r.in_version(self.version) for s in r.stages})
        if stages:
            where = ", ".join(stages)
            help, fix = f"`{node.name}` exists only in {where} shaders", None
            inputs = [r for r in rows if r.in_version(self.version) and r.storage == "attribute"]
            if inputs and self.stage == "fragment":
                help, fix = self.stage_input_help(node, inputs[0])
            self.error("E009", node.span, f"`{node.name}` is not available in {self.stage} shaders",
                       help=help, fix=fix)
        else:
            help, fix = "use a version that has this built-in, or its replacement", None
            since = min((r.since for r in rows if r.since is not None), default=None)
            if since == 120 and self.needs_120_help(f"`{node.name}`")[0]:
                help, fix = self.needs_120_help(f"`{node.name}`")
            elif since is not None and not self.es:
                help = (f"`{node.name}` needs GLSL {since // 100}.{since % 100:02d} (this file is GLSL "
                        f"{self.number}; a file without `#version` is GLSL 1.10)")
            self.error("E009", node.span, f"`{node.name}` is not available in GLSL {self.version}",
                       help=help, fix=fix)
        return True

    # ------------------------------------------------------------------
    # Operators

    def reserved_operator(self, op: str, span: Span) -> bool:
        """1.10 §5.1 (1.20 §5.1, ES 1.00 §5.1): "The operator modulus (%) is
        reserved for future use", likewise the bit-wise operators ``~ << >>
        & | ^``; GLSL 1.30 / ES 3.00 define them, and so does
        GL_EXT_gpu_shader4 (§5.9: "The operator modulus (%) is not reserved
        anymore"; "The bitwise operators and (&), exclusive-or (^),
        inclusive-or (|) and not (~) ... and the shift operators (<<) and
        (>>) ... operate on signed or unsigned integer scalars or vectors")."""
        if self.integer_features(span, f"operator `{op}`"):
            return False
        self.error("E100", span, f"operator `{op}` is reserved in GLSL {self.version}",
                   help="use mod() for `%`; bit operations need GLSL 1.30" if "%" in op
                   else "bit operations need GLSL 1.30 or ES 3.00")
        return True

    def expr_BinaryOp(self, node: ast.BinaryOp) -> Type:
        # Left-deep chains (`a + b + c + ...`) are walked iteratively.
        chain = [node]
        left = node.left
        while isinstance(left, ast.BinaryOp):
            chain.append(left)
            left = left.left
        left_type = self.expr(left)
        for current in reversed(chain):
            right_type = self.expr(current.right)
            left_type = self.binary(current, current.op, current.left, left_type, current.right, right_type)
            self.set_type(current, left_type)
        return left_type

    def binary(self, node: ast.Node, op: str, left: ast.Expr, lt: Type, right: ast.Expr, rt: Type) -> Type:
        if op in _RESERVED_BEFORE_130 and self.reserved_operator(op, node.span):
            return ERROR_TYPE
        if lt.is_error or rt.is_error:
            return ERROR_TYPE
        if lt.is_void or rt.is_void:
            self.error("E114", node.span, f"operator `{op}` used on a void value",
                       help="a void function call has no value; use it as a statement")
            return ERROR_TYPE
        # The result depends on the operator, the two types and the version
        # only; one found without a diagnostic is remembered (keyed by the
        # types' identities, the entry holding the types themselves).
        key = (op, id(lt), id(rt))
        known = self.binary_results.get(key)
        if known is not None and known[0] is lt and known[1] is rt:
            result = known[2]
        else:
            result = self.binary_result(node, op, lt, rt)
            if result is not None and not result.is_error and len(self.binary_results) < _MAX_REMEMBERED:
                self.binary_results[key] = (lt, rt, result)
        if result is None:
            help, fix = ("", None) if self.implicit_conversions else self.mixed_operands_help(op, left, lt, right, rt)
            self.error("E101", node.span, f"operator `{op}` does not take {_describe(lt)} and {_describe(rt)}",
                       help=help or self.binary_help(op, lt, rt), fix=fix)
            return ERROR_TYPE
        if result.is_error:
            return ERROR_TYPE
        if left in self.constant_nodes and right in self.constant_nodes:
            lv, rv = self.value_of(left), self.value_of(right)
            if lv is not None and rv is not None:
                self.fold(node, "fold_binary", op, lv, rv, result)
            else:
                self.constant_nodes.add(node)
        return result

    def binary_help(self, op: str, lt: Type, rt: Type) -> str:
        if op in ("&&", "||", "^^"):
            return "logical operators take scalar bools; compare first, e.g. `x > 0.0`"
        if lt.base is not rt.base and lt.base is not None and rt.base is not None:
            if not self.implicit_conversions:
                return f"GLSL {self.version} has no implicit int-to-float conversion; write float literals (`1.0`) or use float(...)"
        if op in ("<", ">", "<=", ">="):
            return "relational operators take int or float scalars; use lessThan() etc. for vectors"
        if op in ("==", "!="):
            return "both operands must have the same type"
        return "make the operand types agree (same base type; vector and matrix sizes must match)"

    def arithmetic_pair(self, lt: Type, rt: Type) -> Optional[tuple[Type, Type]]:
        """Operands after the implicit conversions of 1.20 §4.1.10: "int ->
        float, ivecN -> vecN" when the other operand is float based."""
        if lt.base is rt.base:
            return lt, rt
        if not self.implicit_conversions or lt.base is None or rt.base is None:
            return None
        if lt.base is ScalarKind.INT and rt.base is ScalarKind.FLOAT and not lt.is_matrix:
            return vector_of(ScalarKind.FLOAT, lt.components), rt
        if rt.base is ScalarKind.INT and lt.base is ScalarKind.FLOAT and not rt.is_matrix:
            return lt, vector_of(ScalarKind.FLOAT, rt.components)
        if self.number >= 130 and {lt.base, rt.base} <= {ScalarKind.UINT, ScalarKind.FLOAT, ScalarKind.INT}:
            if ScalarKind.FLOAT in (lt.base, rt.base):
                def conv(t):
                    return t if t.base is ScalarKind.FLOAT else vector_of(ScalarKind.FLOAT, t.components)

                return conv(lt), conv(rt)
        return None

    def binary_result(self, node: ast.Node, op: str, lt: Type, rt: Type) -> Optional[Type]:
        if op in ("&&", "||", "^^"):
            # 1.10 §5.9: "The logical binary operators and (&&), or ( | | ),
            # and exclusive or (^^) ... operate only on two Boolean
            # expressions and result in a Boolean expression."
            return BOOL if lt == BOOL and rt == BOOL else None
        if op in ("==", "!="):
            # 1.10 §5.9: "The equality operators equal (==), and not equal
            # (!=) operate on all types except arrays [1.20: "all types"].
            # They result in a scalar Boolean."
            if lt.is_array or rt.is_array:
                if not self.at_least(120, 300):
                    self.error("E113", node.span, f"arrays cannot be compared in GLSL {self.version}",
                               help="compare the elements one by one")
                    return ERROR_TYPE
            if lt.contains_sampler or rt.contains_sampler:
                return None
            if lt == rt:
                return BOOL
            pair = self.arithmetic_pair(lt, rt) if (lt.base and rt.base) else None
            return BOOL if pair and pair[0] == pair[1] else None
        if op in ("<", ">", "<=", ">="):
            # 1.10 §5.9: "The relational operators ... operate only on scalar
            # integer and scalar floating-point expressions."
            if not (lt.is_scalar and rt.is_scalar and lt.is_numeric and rt.is_numeric):
                return None
            pair = self.arithmetic_pair(lt, rt)
            return BOOL if pair and pair[0] == pair[1] else None
        if op in ("%", "<<", ">>", "&", "|", "^"):
            return self.integer_binary(op, lt, rt)
        if op in _ARITHMETIC:
            return self.arithmetic_result(op, lt, rt)
        return None

    def integer_binary(self, op: str, lt: Type, rt: Type) -> Optional[Type]:
        """GLSL 1.30 §5.9: ``%`` and the bit-wise operators take integer
        scalars and vectors of one signedness (shifts may mix)."""
        if not (lt.is_integer_based and rt.is_integer_based) or lt.is_matrix or rt.is_matrix:
            return None
        if op in ("<<", ">>"):
            if rt.is_vector and (lt.is_scalar or rt.components != lt.components):
                return None
            return lt
        if lt.base is not rt.base:
            return None
        if lt.is_vector and rt.is_vector and lt != rt:
            return None
        return lt if lt.is_vector or rt.is_scalar else rt

    def arithmetic_result(self, op: str, lt: Type, rt: Type) -> Optional[Type]:
        """1.10 §5.9: "The arithmetic binary operators add (+), subtract
        (-), multiply (*), and divide (/) operate on integer and
        floating-point typed expressions (including vectors and matrices).
        The two operands must be the same type, or one can be a scalar
        float and the other a float vector or matrix, or one can be a scalar
        integer and the other an integer vector.  ... [*] on a matrix and a
        vector or two matrices is a linear-algebraic multiply"."""
        if not (lt.is_numeric and rt.is_numeric):
            return None
        if lt.is_array or rt.is_array or lt.is_struct or rt.is_struct:
            return None
        pair = self.arithmetic_pair(lt, rt)
        if pair is None:
            return None
        lt, rt = pair
        if lt.is_scalar:
            return rt
        if rt.is_scalar:
            return lt
        if op == "*" and (lt.is_matrix or rt.is_matrix):
            if lt.is_matrix and rt.is_matrix:
                # 1.20 §5.10: "the number of columns of the left operand must
                # equal the number of rows of the right operand".
                if lt.cols != rt.rows:
                    return None
                return matrix_of(rt.cols, lt.rows, lt.base)
            if lt.is_matrix:   # matrix * column vector
                return vector_of(lt.base, lt.rows) if rt.components == lt.cols else None
            return vector_of(rt.base, rt.cols) if lt.components == rt.rows else None  # row vector * matrix
        if lt == rt:
            return lt
        return None

    def expr_UnaryOp(self, node: ast.UnaryOp) -> Type:
        t = self.expr(node.operand)
        op = node.op
        if op == "~" and self.reserved_operator(op, node.span):
            return ERROR_TYPE
        if t.is_error:
            return ERROR_TYPE
        if t.is_void:
            self.error("E114", node.span, f"operator `{op}` used on a void value",
                       help="a void function call has no value; use it as a statement")
            return ERROR_TYPE
        if op in ("++", "--"):
            return self.increment(node, node.operand, t)
        if op in ("+", "-"):
            # 1.10 §5.9: "The arithmetic unary operators negate (-), post- and
            # pre-increment and decrement (-- and ++) operate on integer or
            # floating-point values (including vectors and matrices)."
            ok = t.is_numeric and not t.is_array
        elif op == "!":
            # 1.10 §5.9: "The logical unary operator not (!) ... operates only
            # on a Boolean expression and results in a Boolean expression."
            ok = t == BOOL
        elif op == "~":
            ok = t.is_integer_based and not t.is_matrix
        else:
            ok = False
        if not ok:
            self.error("E101", node.span, f"operator `{op}` does not take {_describe(t)}",
                       help="`!` takes a scalar bool; `-` and `+` take int or float values" if op != "~"
                       else "`~` takes integer scalars and vectors")
            return ERROR_TYPE
        if node.operand in self.constant_nodes:
            value = self.value_of(node.operand)
            if value is not None:
                self.fold(node, "fold_unary", op, value, t)
            else:
                self.constant_nodes.add(node)
        return t

    def expr_PostfixOp(self, node: ast.PostfixOp) -> Type:
        t = self.expr(node.operand)
        if t.is_error:
            return ERROR_TYPE
        if t.is_void:
            self.error("E114", node.span, f"operator `{node.op}` used on a void value",
                       help="a void function call has no value; use it as a statement")
            return ERROR_TYPE
        return self.increment(node, node.operand, t)

    def increment(self, node: ast.Node, operand: ast.Expr, t: Type) -> Type:
        """1.10 §5.9: ++/-- "operate on integer or floating-point values";
        §5.8 the operand must be an l-value."""
        if not t.is_numeric or t.is_array:
            self.error("E101", node.span, f"`++`/`--` do not take {_describe(t)}",
                       help="increment int or float variables (scalars, vectors, matrices)")
            return ERROR_TYPE
        if not self.check_lvalue(operand, "incremented or decremented"):
            return ERROR_TYPE
        self.mark_write(operand, read=True)
        return t

    def expr_Conditional(self, node: ast.Conditional) -> Type:
        """1.10 §5.9: "The ternary selection operator (?:) ... The first
        expression must result in a scalar Boolean.  The second and third
        expressions can be any type, as long as their types match [1.20: or
        there is a conversion in Section 4.1.10]."""
        ct = self.expr(node.condition)
        tt = self.expr(node.if_true)
        ft = self.expr(node.if_false)
        if not ct.is_error and ct != BOOL:
            self.error("E102", node.condition.span, f"the condition of `?:` must be a scalar bool, not {_describe(ct)}",
                       help="compare to get a bool: `x > 0.0 ? a : b`")
            return ERROR_TYPE
        if ct.is_error or tt.is_error or ft.is_error:
            return ERROR_TYPE
        if tt.is_void and ft.is_void:
            return tt  # both branches void: a statement-level selection (Mesa)
        if tt.is_void or ft.is_void:
            self.error("E114", node.span, "a branch of `?:` has no value (void)",
                       help="both branches must be values of the same type")
            return ERROR_TYPE
        if tt.is_array and not self.at_least(120, 300):
            self.error("E113", node.span, f"`?:` cannot select arrays in GLSL {self.version}",
                       help="select the elements one by one")
            return ERROR_TYPE
        result = tt if tt == ft else (ft if self.convertible(tt, ft) else (tt if self.convertible(ft, tt) else None))
        if result is None:
            self.error("E103", node.span, f"the branches of `?:` have different types, `{tt}` and `{ft}`",
                       help="convert one branch with a constructor so both have the same type")
            return ERROR_TYPE
        if self.all_constant((node.condition, node.if_true, node.if_false)):
            values = [self.value_of(n) for n in (node.condition, node.if_true, node.if_false)]
            if None not in values:
                self.fold(node, "fold_conditional", *values)
            else:
                self.constant_nodes.add(node)
        return result

    def expr_Sequence(self, node: ast.Sequence) -> Type:
        """1.10 §5.9: "The sequence (,) operator ... The value ... is the
        value of the right-most expression"."""
        t: Type = ERROR_TYPE
        for e in node.expressions:
            t = self.expr(e)
        if self.all_constant(node.expressions) and not self.at_least(120, 300):
            # GLSL 1.10 and ES 1.00 do not exclude the sequence operator from
            # constant expressions; 1.20 (Mesa) and ES 3.00 §4.3.3 do: "the
            # sequence operator" is not a constant expression.
            self.constant_nodes.add(node)
            value = self.value_of(node.expressions[-1])
            if value is not None:
                self.analysis.constants[node] = value
        return t

    # ------------------------------------------------------------------
    # Assignment and l-values

    def expr_Assignment(self, node: ast.Assignment) -> Type:
        """1.10 §5.8: "The lvalue-expression and rvalue-expression must have
        the same type [1.20: or the rvalue converts (§4.1.10)] ... All
        desired type-conversions must be specified explicitly"."""
        self.lvalue_depth += 1
        try:
            target_type = self.expr(node.target)
        finally:
            self.lvalue_depth -= 1
        value_type = self.expr(node.value)
        op = node.op
        if op != "=" and op[:-1] in _RESERVED_BEFORE_130 and self.reserved_operator(op, node.span):
            return ERROR_TYPE
        if target_type.is_error or value_type.is_error:
            self.check_lvalue(node.target, "assigned", report_only_lvalue=True) if not target_type.is_error else None
            return ERROR_TYPE
        if target_type.is_void or value_type.is_void:
            self.error("E114", node.span, "assignment of a void value",
                       help="a void function call has no value; use it as a statement")
            return ERROR_TYPE
        if not self.check_lvalue(node.target, "assigned"):
            return ERROR_TYPE
        self.mark_write(node.target, read=op != "=")
        if target_type.is_array and not self.at_least(120, 300):
            # Mesa: "whole array assignment is not allowed" before 1.20 / ES 3.00.
            self.error("E113", node.span, f"whole arrays cannot be assigned in GLSL {self.version}",
                       help="assign the elements one by one")
            return ERROR_TYPE
        if op == "=":
            if not self.convertible(value_type, target_type):
                if str(value_type) == "vec4" and str(target_type) == "vec3" and self.is_homogeneous_position(node.value):
                    help, fix = self.position_help(node.value, self.text(node.target))
                else:
                    help, fix = self.conversion_help(node.value, value_type, target_type)
                self.error("E106", node.span, f"cannot assign a `{value_type}` to a `{target_type}`",
                           help=help, fix=fix)
                return ERROR_TYPE
            return target_type
        result = self.binary_result(node, op[:-1], target_type, value_type)
        if result is None or not (result == target_type or self.convertible(result, target_type)):
            if result is None or not result.is_error:
                self.error("E106", node.span,
                           f"`{op}` cannot combine a `{target_type}` with a `{value_type}`",
                           help=self.assignment_help(value_type, target_type))
            return ERROR_TYPE
        return target_type

    def assignment_help(self, value: Type, target: Type) -> str:
        if value.base is not None and target.base is not None and value.components == target.components:
            return f"convert explicitly: `{target}(...)`"
        if value.is_vector and target.is_vector:
            return "select components with a swizzle (`.xyz`) or build the value with a constructor"
        return "make both sides the same type"

    def lvalue_problem(self, node: ast.Expr) -> Optional[tuple[str, Span, str, str]]:
        """Why ``node`` cannot be written: ``(code, span, message, help)``
        or ``None``.  1.10 §5.8: l-values are variables, struct fields,
        array elements and swizzles "with no repeated fields"; "other
        unary, binary and ternary expressions" are not, and §4.3 read-only
        storage (const, uniform, attribute, fragment varyings, read-only
        built-ins) cannot be written."""
        while True:
            if isinstance(node, ast.Identifier):
                symbol = self.analysis.symbol_of.get(node)
                if symbol is None:
                    return None
                return self.read_only_problem(symbol, node)
            if isinstance(node, ast.FieldAccess):
                base_type = self.analysis.types.get(node.base)
                if base_type is not None and (base_type.is_vector or base_type.is_scalar):
                    if len(set(node.field)) != len(node.field):
                        return ("E104", node.span, f"swizzle `.{node.field}` repeats a component and cannot be written",
                                "write each component at most once")
                node = node.base
                continue
            if isinstance(node, ast.Index):
                node = node.base
                continue
            what = {"Call": "a function call result", "Constructor": "a constructor",
                    "PostfixOp": "the result of `++`/`--`", "UnaryOp": "the result of an operator",
                    "BinaryOp": "the result of an operator", "Assignment": "the result of an assignment",
                    "Conditional": "the result of `?:`", "Sequence": "the result of `,`",
                    "MethodCall": "a method call result"}.get(type(node).__name__, "a literal")
            return ("E104", node.span, f"{what} is not an l-value", "write to a variable, field, element or swizzle")

    def read_only_problem(self, symbol, node: ast.Identifier) -> Optional[tuple[str, Span, str, str]]:
        name = symbol.name
        storage = symbol.storage
        if symbol.kind == "builtin":
            if symbol.writable:
                return None
            where = {"attribute": "a vertex attribute", "uniform": "a uniform", "const": "a constant",
                     "varying": "a varying input", "in": "a shader input"}.get(storage, "read-only")
            return ("E105", node.span, f"`{name}` is {where} and cannot be written",
                    "copy it into a local variable and modify the copy")
        if symbol.kind not in ("variable", "parameter"):
            return ("E104", node.span, f"`{name}` is not a variable", "write to a variable")
        geometry_input = self.geometry_input_written(symbol, node)
        if geometry_input is not None:
            return geometry_input
        if "const" in symbol.qualifiers:
            return ("E105", node.span, f"`{name}` is const and cannot be written",
                    "remove `const`, or write to a copy")
        if storage == "uniform":
            return ("E105", node.span, f"uniform `{name}` cannot be written",
                    "uniforms are set by the application; copy it into a local variable")
        if storage == "attribute":
            return ("E105", node.span, f"attribute `{name}` cannot be written",
                    "copy it into a local variable and modify the copy")
        if storage == "varying" and self.stage == "fragment":
            # 1.10 §4.3.6: "varying variables are read-only in a fragment shader".
            return ("E105", node.span, f"varying `{name}` is read-only in a fragment shader",
                    "copy it into a local variable and modify the copy")
        if storage == "in" and symbol.is_global:
            return ("E105", node.span, f"input `{name}` cannot be written",
                    "copy it into a local variable and modify the copy")
        return None

    def check_lvalue(self, node: ast.Expr, verb: str, *, report_only_lvalue: bool = False) -> bool:
        problem = self.lvalue_problem(node)
        if problem is None:
            return True
        code, span, message, help = problem
        if report_only_lvalue and code != "E104":
            return False
        self.error(code, span, message if code == "E105" else f"cannot be {verb}: {message}", help=help)
        return False

    def mark_write(self, node: ast.Expr, *, read: bool) -> None:
        """Record the write on the root variable's Use."""
        while isinstance(node, (ast.FieldAccess, ast.Index)):
            node = node.base
        if isinstance(node, ast.Identifier):
            use = self.use_of.get(node)
            if use is not None:
                use.is_write = True
                use.is_read = read
