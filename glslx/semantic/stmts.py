"""Statements, function bodies and the whole-shader rules (recursion,
fragment outputs).

GLSL 1.10 §6 (1.20 §6, ES 1.00 §6).
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..ast.visit import method_for, selected_from, walk
from ..diagnostics import Label
from ..types import BOOL, Type
from . import returns
from .analysis import VARIABLE, FunctionInfo
from .limitations import check_appendix_a

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional


class StatementChecks:
    """Mixin of :class:`~glslx.semantic.checker.Checker`."""

    # ------------------------------------------------------------------
    # External declarations

    def external_declaration(self, decl: ast.Node) -> None:
        if isinstance(decl, ast.FunctionDefinition):
            self.function_definition(decl)
        elif isinstance(decl, ast.FunctionPrototype):
            self.function_prototype(decl, None)
        else:
            self.declaration(decl)

    def declaration(self, decl: ast.Node) -> None:
        if isinstance(decl, ast.VariableDeclaration):
            self.variable_declaration(decl)
        elif isinstance(decl, ast.QualifierDeclaration):
            self.qualifier_declaration(decl)
        elif isinstance(decl, ast.PrecisionDeclaration):
            self.precision_declaration(decl)
        elif isinstance(decl, ast.FunctionPrototype):
            self.function_prototype(decl, None)
        elif isinstance(decl, ast.FunctionDefinition):
            self.function_prototype(decl.prototype, decl)
        elif isinstance(decl, ast.InterfaceBlock):
            if not self.at_least(140, 300):
                self.error("E020", decl.span, f"interface blocks need GLSL 1.40 or ES 3.00 (this is {self.version})",
                           help="declare the members as separate uniforms")

    def function_definition(self, definition: ast.FunctionDefinition) -> None:
        info = self.function_prototype(definition.prototype, definition)
        if info is None:
            return
        self.function = info
        self.push_scope()
        try:
            self.declare_parameters(definition.prototype, info)
            # The body shares the parameters' scope (1.20 §6.1: "the
            # function body ... redeclaring a parameter is an error" - Mesa).
            self.statement_list(definition.body.statements)
        finally:
            self.pop_scope()
            self.function = None
        self.check_return_paths(definition, info)

    def check_return_paths(self, definition: ast.FunctionDefinition, info: FunctionInfo) -> None:
        """A non-void function without any ``return`` (E158, an error as
        on Mesa and glslang), or one whose end is reachable (E156, a
        warning: the specs leave the value undefined).  See :mod:`.returns`."""
        if info.return_type.is_void or info.return_type.is_error:
            return
        name_span = definition.prototype.name_span
        if not returns.has_return(definition.body):
            self.error("E158", name_span, f"`{info.name}` returns `{info.return_type}` but has no return statement",
                       help=f"end the function with `return <{info.return_type} value>;`")
        elif returns.can_complete(definition.body):
            self.warning("E156", name_span,
                         f"`{info.name}` can reach its end without returning a value (the result is undefined)",
                         help="add a `return` after the last statement, or an `else` branch that returns")

    # ------------------------------------------------------------------
    # Statements

    def statement_list(self, statements: list[ast.Stmt]) -> None:
        for statement in statements:
            self.statement(statement)

    #: Node class -> ``stmt_<ClassName>`` (or None), set by the checker.
    stmt_methods: dict

    def statement(self, node: ast.Stmt) -> None:
        try:
            method = self.stmt_methods[node.__class__]
        except KeyError:
            method = self.stmt_methods[node.__class__] = method_for(self.__class__, node.__class__, "stmt_")
        if method is not None:
            method(self, node)

    def sub_statement(self, node: ast.Stmt) -> None:
        """The body of if/for/while/do: a scope of its own even without
        braces (``do int x = 0; while (false); x++;`` does not see ``x``)."""
        self.push_scope()
        try:
            if isinstance(node, ast.CompoundStatement):
                self.statement_list(node.statements)
            else:
                self.braceless = node
                self.statement(node)
        finally:
            self.pop_scope()

    def stmt_CompoundStatement(self, node: ast.CompoundStatement) -> None:
        self.push_scope()
        try:
            self.statement_list(node.statements)
        finally:
            self.pop_scope()

    def stmt_DeclarationStatement(self, node: ast.DeclarationStatement) -> None:
        self.current_statement = node
        self.declaration(node.declaration)

    def stmt_ExpressionStatement(self, node: ast.ExpressionStatement) -> None:
        self.current_statement = node
        self.expr(node.expression)

    def stmt_EmptyStatement(self, node: ast.EmptyStatement) -> None:
        return

    def condition(self, expr: ast.Expr, what: str) -> None:
        """1.10 §6.2: "the conditional expression must evaluate to a
        Boolean"; §6.3: loop conditions "must evaluate to a Boolean" too
        (a scalar bool: Mesa rejects bvecN)."""
        t = self.expr(expr)
        if not t.is_error and t != BOOL:
            self.error("E102", expr.span, f"the condition of {what} must be a scalar bool, not "
                       + ("void" if t.is_void else f"`{t}`"),
                       help="compare to get a bool (`x != 0`), or use any()/all() on a bvec")

    def stmt_IfStatement(self, node: ast.IfStatement) -> None:
        self.condition(node.condition, "`if`")
        self.sub_statement(node.then_statement)
        if node.else_statement is not None:
            self.sub_statement(node.else_statement)

    def loop_condition(self, cond, what: str) -> None:
        if isinstance(cond, ast.ConditionDeclaration):
            # 1.10 §6.3: "condition: ... fully_specified_type IDENTIFIER =
            # initializer", a bool variable in the loop's scope.
            from .analysis import VARIABLE, Symbol
            t = self.resolve_type(cond.type.specifier)
            it = self.expr(cond.initializer)
            if not t.is_error and t != BOOL:
                self.error("E102", cond.type.span, f"the condition variable of {what} must be bool",
                           help="declare it as `bool`")
            elif not t.is_error and not it.is_error and not self.convertible(it, t):
                self.error("E028", cond.initializer.span, f"cannot initialize a `{t}` with a `{it}`",
                           help="use a bool expression")
            self.check_name(cond.name, cond.name_span, "variable")
            symbol = Symbol(cond.name, VARIABLE, t, cond.type.words, cond, cond.name_span)
            self.declare(symbol, cond.name_span, cond)
        elif cond is not None:
            self.in_for_condition = what == "`for`"
            try:
                self.condition(cond, what)
            finally:
                self.in_for_condition = False

    def loop_body(self, body: ast.Stmt) -> None:
        """The body of a ``for`` or ``while`` loop, in the scope of the
        loop's init and condition declarations.  GLSL 1.10/1.20 and ES 1.00
        §6.3 write the body as ``statement-no-new-scope`` ("for
        (for-init-statement; condition(opt); expression)
        statement-no-new-scope"), with the names declared in the init
        statement or the condition in scope only until its end; a braced
        body therefore opens no scope of its own, and ``for (int i = 0; ...)
        { int i; }`` redeclares ``i`` (Mesa and glslang reject it in 1.10,
        1.20 and ES 1.00)."""
        self.loop_depth += 1
        try:
            if isinstance(body, ast.CompoundStatement):
                self.statement_list(body.statements)
            else:
                self.sub_statement(body)
        finally:
            self.loop_depth -= 1

    def stmt_ForStatement(self, node: ast.ForStatement) -> None:
        self.push_scope()
        try:
            self.statement(node.init)
            self.loop_condition(node.condition, "`for`")
            if node.step is not None:
                self.expr(node.step)
            self.loop_body(node.body)
        finally:
            self.pop_scope()

    def stmt_WhileStatement(self, node: ast.WhileStatement) -> None:
        self.push_scope()
        try:
            self.loop_condition(node.condition, "`while`")
            self.loop_body(node.body)
        finally:
            self.pop_scope()

    def stmt_DoWhileStatement(self, node: ast.DoWhileStatement) -> None:
        self.loop_depth += 1
        try:
            self.sub_statement(node.body)
        finally:
            self.loop_depth -= 1
        self.condition(node.condition, "`do ... while`")

    def stmt_SwitchStatement(self, node: ast.SwitchStatement) -> None:
        if not self.at_least(130, 300):
            self.error("E154", node.span, f"`switch` needs GLSL 1.30 or ES 3.00 (this is {self.version})",
                       help="use an if/else chain")
            return
        t = self.expr(node.selector)
        if not t.is_error and not (t.is_scalar and t.is_integer_based):
            self.error("E102", node.selector.span, "a switch selector must be a scalar integer",
                       help="switch on an int or uint")
        self.switch_depth += 1
        self.push_scope()
        try:
            for statement in node.statements:
                if isinstance(statement, ast.CaseLabel):
                    if statement.value is not None:
                        self.expr(statement.value)
                else:
                    self.statement(statement)
        finally:
            self.pop_scope()
            self.switch_depth -= 1

    def stmt_CaseLabel(self, node: ast.CaseLabel) -> None:
        self.error("E155", node.span, "`case` outside a switch", help="put case labels inside a switch")

    def stmt_BreakStatement(self, node: ast.BreakStatement) -> None:
        # 1.10 §6.4: "break ... can only be used in loops" (and switch, 1.30).
        if self.loop_depth == 0 and self.switch_depth == 0:
            self.error("E151", node.span, "`break` outside a loop", help="remove it, or move it into a loop")

    def stmt_ContinueStatement(self, node: ast.ContinueStatement) -> None:
        # 1.10 §6.4: "continue ... is used only in loops".
        if self.loop_depth == 0:
            self.error("E152", node.span, "`continue` outside a loop", help="remove it, or move it into a loop")

    def stmt_DiscardStatement(self, node: ast.DiscardStatement) -> None:
        # 1.10 §6.4: "The discard keyword is only allowed within fragment shaders."
        if self.stage != "fragment":
            self.error("E150", node.span, f"`discard` is only allowed in fragment shaders, not {self.stage}",
                       help="remove it; only fragment shaders can discard")

    def stmt_ReturnStatement(self, node: ast.ReturnStatement) -> None:
        """1.10 §6.4: "return expression; ... The return type of the
        function must match the type of the expression"; a void function
        can only use ``return;`` (420pack clarification, Mesa).

        1.20 keeps that rule although it adds implicit conversions: §4.1.10
        converts where an operator, an assignment or a call's argument needs
        it, and §6.1 still says "any return statements in the function
        definition must include a return expression, and the expression's
        type must match the return type".  Returns convert only from GLSL
        4.20 (ARB_shading_language_420pack: "Allow implicit conversions of
        return values to the declared type of the function"); Mesa rejects
        ``float f() { return 1; }`` in 1.20 and glslang warns "type
        conversion on return values was not explicitly allowed until version
        420"."""
        info: Optional[FunctionInfo] = self.function
        value_type: Optional[Type] = self.expr(node.value) if node.value is not None else None
        if info is None:
            self.error("E153", node.span, "`return` outside a function", help="remove it")
            return
        expected = info.return_type
        if expected.is_error or (value_type is not None and value_type.is_error):
            return
        if expected.is_void:
            if value_type is not None:
                self.error("E055", node.value.span, f"`{info.name}` returns void, so `return` takes no value",
                           help="write `return;` and call the function as a separate statement")
            return
        if value_type is None:
            self.error("E056", node.span, f"`{info.name}` must return a `{expected}`",
                       help=f"return a value: `return {expected}(...);`")
            return
        converts = self.es or self.number >= 420 or "GL_ARB_shading_language_420pack" in self.extensions
        if not (value_type == expected or (converts and self.convertible(value_type, expected))):
            self.error("E057", node.value.span,
                       f"`{info.name}` returns `{expected}`, but this value is "
                       + ("void" if value_type.is_void else f"`{value_type}`"),
                       help=f"convert the value: `{expected}(...)`")

    # ------------------------------------------------------------------
    # Whole-shader rules

    def finish_unit(self, unit: ast.TranslationUnit) -> None:
        self.check_recursion()
        self.check_fragment_outputs()
        self.check_never_assigned_locals()
        if self.es and self.number == 100:
            check_appendix_a(self, unit)

    def check_never_assigned_locals(self) -> None:
        """E440: a local variable declared without an initializer that is read
        and never assigned a value: its only writes (if any) are compound
        assignments or ``++``/``--``, which read it first (the accumulator
        declared as ``vec3 sum;`` and summed with ``+=``).  Its value is
        undefined on every path: a local variable holds no value until one is
        assigned (only uniforms, attributes and varyings get values from
        outside the shader), and drivers differ (Mesa warns "used
        uninitialized"; some GPUs read zero, others garbage).  A partial
        write (``v.x = 1.0``), an ``out`` argument or any plain assignment
        counts as an assignment, so the check never fires on a variable that
        some path initialises."""
        candidates = [symbol for symbol in self.analysis.symbols
                      if symbol.kind == VARIABLE and not symbol.is_global and symbol.storage is None
                      and isinstance(symbol.declaration, ast.Declarator) and symbol.declaration.initializer is None
                      and not any(u.is_write and not u.is_read for u in symbol.uses)]
        if not candidates:
            return
        # `a.length()` reads no element (1.20 §4.1.9: the array's size, a constant)
        sizes_only = {id(selected_from(node.base)) for node in walk(self.unit) if type(node) is ast.MethodCall}
        for symbol in candidates:
            reads = [u for u in symbol.uses if u.is_read and id(u.node) not in sizes_only]
            if not reads:
                continue
            first = min(reads, key=lambda u: u.span.start)
            self.warning("E440", first.span,
                         f"`{symbol.name}` is read but never assigned a value: it was declared without an "
                         f"initializer, so its value is undefined",
                         help=_initialise_help(symbol))

    def check_recursion(self) -> None:
        """1.10 §6.1: "Recursion is not allowed, not even statically.
        Static recursion is present if the static function call graph of
        the program contains cycles."  Reported once per cycle."""
        functions = self.analysis.functions
        state: dict[int, int] = {}
        reported: set[int] = set()
        for start in functions:
            if state.get(id(start)):
                continue
            stack = [(start, iter(start.calls))]
            path = [start]
            state[id(start)] = 1
            while stack:
                fn, it = stack[-1]
                nxt = next(it, None)
                if nxt is None:
                    state[id(fn)] = 2
                    stack.pop()
                    path.pop()
                    continue
                mark = state.get(id(nxt), 0)
                if mark == 1:
                    cycle = path[path.index(nxt):]
                    if not any(id(f) in reported for f in cycle):
                        reported.update(id(f) for f in cycle)
                        names = " -> ".join(f.name for f in cycle + [nxt])
                        where = nxt.definition.prototype.name_span if nxt.definition else nxt.symbol.span
                        self.error("E053", where, f"recursion is not allowed: {names}",
                                   help="rewrite the recursion as a loop")
                elif mark == 0:
                    state[id(nxt)] = 1
                    path.append(nxt)
                    stack.append((nxt, iter(nxt.calls)))

    def check_fragment_outputs(self) -> None:
        """1.10 §7.2: "If a shader statically assigns a value to
        gl_FragColor, it may not assign a value to any element of
        gl_FragData ... but not both."""
        if self.stage != "fragment":
            return
        color = self.builtin_scope.names.get("gl_FragColor")
        data = self.builtin_scope.names.get("gl_FragData")
        if color is None or data is None:
            return
        color_writes = [u for u in color.uses if u.is_write]
        data_writes = [u for u in data.uses if u.is_write]
        if color_writes and data_writes:
            first, second = sorted((color_writes[0], data_writes[0]), key=lambda u: u.span.start)
            self.error("E115", second.span, "a shader cannot write both gl_FragColor and gl_FragData",
                       help="write either gl_FragColor or the elements of gl_FragData, not both",
                       labels=[Label(first.span, "also written here")])


def _initialise_help(symbol) -> str:
    """How to initialise ``symbol`` (a sum's zero where the type has one)."""
    t = symbol.type
    if t.is_float_based and t.is_scalar:
        return f"initialise it where it is declared, e.g. `float {symbol.name} = 0.0;` for a sum"
    if t.is_float_based and (t.is_vector or t.is_matrix):
        return f"initialise it where it is declared, e.g. `{t} {symbol.name} = {t}(0.0);` for a sum"
    return "initialise it where it is declared"
