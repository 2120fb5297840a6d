"""Entry point of the semantic checker: :func:`analyze`.

The checker walks the translation unit once, in source order (GLSL 1.10
§4.2: a name must be declared before it is used), and fills an
:class:`~glslx.semantic.analysis.Analysis`.  It never mutates the AST and
never raises: an expression with an error gets ``ERROR_TYPE``, and
operators, calls and declarations that see ``ERROR_TYPE`` report nothing
more, so one mistake gives one diagnostic.

The work is split by concern: :mod:`.decls` (declarations, types,
qualifiers, functions), :mod:`.exprs` (operators, names, l-values),
:mod:`.access` (fields, swizzles, indexing), :mod:`.calls` (overload
resolution and constructors) and :mod:`.stmts` (statements and
whole-shader rules).
"""

from __future__ import annotations

import sys

from ..ast import nodes as ast
from ..diagnostics import DiagnosticSink, Label
from ..source import SourceFile, Span
from ..syntax.pp_extensions import (
    FEATURES_NOT_IMPLEMENTED,
    enabled_extensions,
    warned_extensions,
    with_same_language,
)
from ..types import Type
from ..version import Version
from .access import AccessChecks
from .analysis import Analysis, FunctionInfo, Symbol, Use
from .calls import CallChecks, resolved_calls
from .decls import DeclarationChecks, core_types
from .exprs import ExpressionChecks, binary_results, dispatch_table
from .functions import FunctionDeclarationChecks
from .geometry import GeometryChecks, geometry4_in_force
from .gpu_shader4 import GpuShader4Checks
from .help import HelpFixes
from .scope import BuiltinScope, Scope
from .stmts import StatementChecks

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Iterable, Optional

GPU_SHADER4 = "GL_EXT_gpu_shader4"


class Checker(DeclarationChecks, FunctionDeclarationChecks, GpuShader4Checks, ExpressionChecks, AccessChecks,
              CallChecks, StatementChecks, HelpFixes, GeometryChecks):
    """State of one analysis; the check methods live in the mixins."""

    def __init__(self, stage: str, version: Version, source: Optional[SourceFile],
                 extensions: Iterable = (), later_builtins: Optional[Version] = None):
        self.stage = stage
        #: A later version whose built-in overloads a call may resolve to,
        #: with a warning (E157): the translator's target.
        self.later_builtins = later_builtins
        self.version = version
        self.es = version.is_es
        self.number = version.number
        enabled = set(with_same_language(enabled_extensions(extensions, version)))
        #: Extensions under ``warn``: GLSL 1.10 §3.3 "warn: Behave as
        #: specified by the extension extension_name, except issue warnings
        #: on any detectable use of that extension" (E400 at each use).
        self.warned_extensions = with_same_language(warned_extensions(extensions, version))
        self.extensions = frozenset(enabled)
        #: Whether GL_EXT_gpu_shader4 adds to this desktop shader below 1.30
        #: (from 1.30 its integer additions are core).
        self.gpu_shader4 = not self.es and self.number < 130 and GPU_SHADER4 in self.extensions
        #: GLSL 1.10 keeps function names apart from variables; 1.20 and ES
        #: 1.00 §4.2.6 do not.
        self.separate_function_namespace = not self.es and self.number < 120
        self.geometry4 = geometry4_in_force(self.stage, self.extensions)
        self.expr_methods = dispatch_table(type(self), "expr_")
        self.stmt_methods = dispatch_table(type(self), "stmt_")
        self.core_types = core_types(version)
        self.binary_results = binary_results(version)
        self.sink = DiagnosticSink(source)
        for directive in extensions or ():
            missing = FEATURES_NOT_IMPLEMENTED.get(getattr(directive, "name", None))
            span = getattr(directive, "span", None)
            if missing and span is not None and directive.behavior != "disable":
                self.warning("E401", span, f"glslx does not check {directive.name}'s additions ({missing})",
                             help="uses of them are reported as errors; check this shader with a driver")
        self.source = source
        self.unit: Optional[ast.TranslationUnit] = None
        #: The statement being checked (where a fix may insert a line) and
        #: whether the expression is a ``for`` condition or an assignment target.
        self.current_statement: Optional[ast.Stmt] = None
        self.in_for_condition = False
        self.lvalue_depth = 0
        self.braceless: Optional[ast.Stmt] = None
        #: Declarations of GL_EXT_gpu_shader4 `varying out` fragment outputs.
        self.varying_outs: set[ast.FullySpecifiedType] = set()
        self.analysis = Analysis(stage, version, extensions=tuple(sorted(enabled)))
        #: The analysis' tables, written on every expression.
        self.types = self.analysis.types
        self.constants = self.analysis.constants
        self.symbol_of = self.analysis.symbol_of
        self.builtin_scope = BuiltinScope(version, stage, self.extensions)
        #: Built-in calls resolved before: (name, argument types) -> overload.
        self.resolved_calls = resolved_calls(version, self.stage, self.extensions)
        self.global_scope = Scope(self.builtin_scope, is_global=True)
        self.scope: Scope = self.global_scope
        self.function: Optional[FunctionInfo] = None
        self.loop_depth = 0
        self.switch_depth = 0
        #: Expressions that are constant expressions (GLSL 1.10 §4.3.3).
        self.constant_nodes: set[ast.Node] = set()
        #: Value of each ``const`` variable whose initializer folded.
        self.symbol_values: dict[Symbol, object] = {}
        #: Symbols that are constant expressions when named (const variables
        #: with constant initializers, built-in constants).
        self.constant_symbols: set[Symbol] = set()
        #: The Use recorded for each Identifier node.
        self.use_of: dict[ast.Identifier, Use] = {}
        #: Largest constant index used on each unsized array symbol.
        self.max_index: dict[Symbol, tuple[int, Span]] = self.analysis.max_index
        self._builtin_symbols_seen: set[Symbol] = set()
        self.per_vertex_declarators: set[ast.Declarator] = set()

    # -- version helpers ------------------------------------------------
    def at_least(self, desktop: Optional[int], es: Optional[int] = None) -> bool:
        """Whether the shader's version is at least ``desktop`` (desktop
        GLSL) or ``es`` (GLSL ES); ``None`` means never."""
        needed = es if self.es else desktop
        return needed is not None and self.number >= needed

    def integer_features(self, span: Span, what: str) -> bool:
        """Whether the integer operators, ``u`` literals and unsigned types
        exist here: GLSL 1.30 / ES 3.00, or GL_EXT_gpu_shader4 ("The
        operator modulus (%) ... and the bitwise operators ... are no
        longer reserved"; E400 under ``warn``)."""
        if self.at_least(130, 300):
            return True
        if self.gpu_shader4:
            self.extension_used(GPU_SHADER4, span, what)
            return True
        return False

    @property
    def implicit_conversions(self) -> bool:
        """GLSL 1.20 §4.1.10; ES 1.00 §4.1.10 "There are no implicit
        conversions between types"."""
        return not self.es and self.number >= 120

    # -- diagnostics ----------------------------------------------------
    def error(self, code: str, span: Span, message: str, help: str, labels: Optional[list[Label]] = None,
              fix=None):
        # A fix is text of the source; without the source there is none to give.
        self.sink.error(code, span, message, help=help, labels=labels, fix=fix if self.source is not None else None)

    def warning(self, code: str, span: Span, message: str, help: str, labels: Optional[list[Label]] = None):
        self.sink.warning(code, span, message, help=help, labels=labels)

    def extension_used(self, extension: Optional[str], span: Span, what: str) -> None:
        """E400 where ``what`` comes from an extension under ``warn``
        (callers on hot paths test ``extension in self.warned_extensions``
        first, so that ``what`` is only written for a warning)."""
        if extension is not None and extension in self.warned_extensions:
            self.warning("E400", span, f"{what} is a feature of {extension}, enabled with `warn`",
                         help=f"write `#extension {extension} : enable` to use it without warnings")

    # -- scopes ------------------------------------------------------------
    def push_scope(self) -> Scope:
        self.scope = Scope(self.scope)
        return self.scope

    def pop_scope(self) -> None:
        if self.scope.parent is not None and self.scope is not self.global_scope:
            self.scope = self.scope.parent

    def lookup(self, name: str) -> Optional[Symbol]:
        """The variable or struct ``name`` refers to here, honouring
        function hiding in GLSL 1.20+ (returns ``None`` when a function
        name hides it or it is undeclared)."""
        scope: Optional[Scope] = self.scope
        separate = self.separate_function_namespace
        while scope is not None:
            symbol = scope.names.get(name)
            if symbol is not None:
                return symbol
            if scope.parent is None and isinstance(scope, BuiltinScope):
                scope.fill(name)
                symbol = scope.names.get(name)
                if symbol is not None:
                    return symbol
            if not separate and name in scope.functions:
                return None
            scope = scope.parent
        return None

    def lookup_function_scope(self, name: str):
        """What a call of ``name`` refers to: ``("struct", Symbol)``,
        ``("functions", [FunctionGroup, ...])`` (user group first, then the
        built-in one it does not hide), ``("variable", Symbol)`` when a
        variable hides the name, or ``(None, None)``."""
        scope: Optional[Scope] = self.scope
        separate = self.separate_function_namespace
        while scope is not None:
            if isinstance(scope, BuiltinScope):
                scope.fill(name)
            symbol = scope.names.get(name)
            if symbol is not None and symbol.kind == "struct":
                return "struct", symbol
            group = scope.functions.get(name)
            if group is not None:
                groups = [group]
                if scope is self.global_scope and self.es:
                    # ES: user signatures add overloads to the built-in ones.
                    self.builtin_scope.fill(name)
                    builtin = self.builtin_scope.functions.get(name)
                    if builtin is not None:
                        groups.append(builtin)
                return "functions", groups
            if symbol is not None and not separate:
                return "variable", symbol
            scope = scope.parent
        return None, None

    # -- recording -------------------------------------------------------
    def record_symbol(self, symbol: Symbol, node: Optional[ast.Node]) -> None:
        self.analysis.symbols.append(symbol)
        if node is not None:
            self.analysis.symbol_of[node] = symbol

    def record_use(self, symbol: Symbol, node: ast.Identifier) -> Use:
        use = Use(node, node.span)
        symbol.uses.append(use)
        self.symbol_of[node] = symbol
        self.use_of[node] = use
        if symbol.kind == "builtin":
            extension = getattr(symbol.row, "extension", None)
            if extension is not None and extension in self.warned_extensions:
                self.extension_used(extension, node.span, f"`{node.name}`")
            if symbol not in self._builtin_symbols_seen:
                self._builtin_symbols_seen.add(symbol)
                self.analysis.symbols.append(symbol)
        return use

    def set_type(self, node: ast.Node, type_: Type) -> Type:
        self.types[node] = type_
        return type_

    # -- driver ------------------------------------------------------------
    def run(self, unit: ast.TranslationUnit) -> Analysis:
        self.unit = unit
        for declaration in unit.declarations:
            self.external_declaration(declaration)
        self.finish_unit(unit)
        self.analysis.diagnostics = self.sink.items
        return self.analysis


def analyze(unit: ast.TranslationUnit, stage: str, version: Version, source: Optional[SourceFile] = None,
            *, extensions: Iterable = (), later_builtins: Optional[Version] = None) -> Analysis:
    """Check ``unit`` as a ``stage`` shader of GLSL ``version``.

    ``extensions`` are the preprocessor's ``#extension`` directives (objects
    with ``name`` and ``behavior``, or plain names); an enabled extension
    makes its types and built-ins available.  Never raises: an internal
    failure becomes a single E299 diagnostic.

    ``later_builtins`` (the translator passes its target version) lets a call
    that no overload of ``version`` takes resolve to an exactly matching
    built-in overload of that later version, reported as warning E157: the
    program is not valid ``version`` code, but its translation is valid.
    """
    checker = Checker(stage or "fragment", version, source, extensions, later_builtins)
    old_limit = sys.getrecursionlimit()
    try:
        sys.setrecursionlimit(max(old_limit, 12000))
        return checker.run(unit)
    except RecursionError:
        span = getattr(unit, "span", Span(0, 0))
        checker.sink.error("E299", Span(span.start, span.start),
                           "the shader nests expressions or statements too deeply to analyse",
                           help="split long expressions and deeply nested blocks into smaller parts")
    except Exception as exc:  # last resort: never raise on any input
        span = getattr(unit, "span", Span(0, 0))
        checker.sink.error("E299", Span(span.start, span.start),
                           f"internal checker error ({type(exc).__name__}: {exc})",
                           help="please report this shader; the checker could not analyse it")
    finally:
        sys.setrecursionlimit(old_limit)
    checker.analysis.diagnostics = checker.sink.items
    return checker.analysis
