"""What the semantic checker found out about one shader.

:class:`Analysis` is the checker's result: the type of every expression, the
symbol every name refers to (with its uses), the folded constants, the user
functions, the diagnostics, and helpers for the linker and the lint rules
(globals by storage qualifier, built-ins read and written, the functions
reachable from ``main``).  Nodes are keys by identity (``eq=False`` AST
dataclasses hash by ``id``).
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..diagnostics import Diagnostic
from ..records import field, record
from ..source import Span
from ..types import Type
from ..version import Version

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

#: Symbol kinds.
VARIABLE, FUNCTION, STRUCT, PARAMETER, BUILTIN = "variable", "function", "struct", "parameter", "builtin"


@record(eq=False, slots=True)
class Use:
    """One occurrence of a symbol's name: ``is_write`` when it is (part of)
    an assignment target, a ``++``/``--`` operand or an ``out``/``inout``
    argument (``inout`` counts as both a read and a write: ``is_read``)."""

    node: ast.Node
    span: Span
    is_write: bool = False
    is_read: bool = True


@record(eq=False, slots=True)
class Symbol:
    """A declared name: a variable, parameter, struct, user function
    overload or built-in variable/constant.

    ``qualifiers`` are the storage/precision/interpolation words in source
    order (``("uniform", "highp")``); for built-ins the table's storage
    (``("attribute",)``, ``("varying",)``, ``("uniform",)``, ``("const",)``,
    ``("in",)``, ``("out",)``).  ``declaration`` is the declaring node (the
    :class:`~glslx.ast.nodes.Declarator`, :class:`~glslx.ast.nodes.Parameter`,
    :class:`~glslx.ast.nodes.StructSpecifier` or function prototype), and
    ``None`` for a built-in.  ``row`` is the built-in table row, if any.
    """

    name: str
    kind: str
    type: Type
    qualifiers: tuple[str, ...] = ()
    declaration: Optional[ast.Node] = None
    span: Optional[Span] = None
    uses: list[Use] = field(default_factory=list)
    row: object = None
    is_global: bool = False
    #: Filled for built-ins: whether the shader may write it.
    writable: bool = True

    @property
    def storage(self) -> Optional[str]:
        for word in self.qualifiers:
            if word in ("const", "attribute", "varying", "uniform", "in", "out", "inout"):
                return word
        return None

    @property
    def is_written(self) -> bool:
        return any(u.is_write for u in self.uses)

    @property
    def is_read(self) -> bool:
        return any(u.is_read for u in self.uses)


@record(eq=False, slots=True)
class ParameterInfo:
    """A parameter of a user function as the checker resolved it."""

    name: Optional[str]
    type: Type
    qualifier: str  # "in", "out" or "inout"
    is_const: bool = False


@record(eq=False, slots=True)
class FunctionInfo:
    """One user function signature with its prototypes and definition."""

    name: str
    return_type: Type
    parameters: tuple[ParameterInfo, ...]
    symbol: Symbol
    prototypes: list[ast.FunctionPrototype] = field(default_factory=list)
    definition: Optional[ast.FunctionDefinition] = None
    #: User functions this one calls (by identity), in first-call order.
    calls: list["FunctionInfo"] = field(default_factory=list)
    #: Names of built-in functions this one calls.
    builtin_calls: set[str] = field(default_factory=set)

    @property
    def parameter_types(self) -> tuple[Type, ...]:
        return tuple(p.type for p in self.parameters)

    @property
    def signature(self) -> str:
        params = ", ".join(
            (f"{p.qualifier} " if p.qualifier != "in" else "") + str(p.type) for p in self.parameters)
        return f"{self.return_type} {self.name}({params})"


@record(eq=False)
class Analysis:
    """The checker's result for one shader (see the module docstring)."""

    stage: str
    version: Version
    types: dict[ast.Node, Type] = field(default_factory=dict)
    symbols: list[Symbol] = field(default_factory=list)
    symbol_of: dict[ast.Node, Symbol] = field(default_factory=dict)
    constants: dict[ast.Node, object] = field(default_factory=dict)
    functions: list[FunctionInfo] = field(default_factory=list)
    diagnostics: list[Diagnostic] = field(default_factory=list)
    #: The function whose body each call node is in (``None`` at global scope).
    call_sites: dict[ast.Call, Optional[FunctionInfo]] = field(default_factory=dict)
    #: The user function (or built-in signature) each call resolved to.
    callee_of: dict[ast.Call, object] = field(default_factory=dict)
    extensions: tuple[str, ...] = ()
    #: The largest constant index used on each implicitly sized array, with
    #: its span (1.20 §4.1.9: the size is then "one more than the largest
    #: index used"); the linker compares it across the shaders of a stage.
    max_index: dict[Symbol, tuple[int, Span]] = field(default_factory=dict)

    # -- summaries -----------------------------------------------------
    @property
    def has_errors(self) -> bool:
        return any(d.is_error for d in self.diagnostics)

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.is_error]

    def type_of(self, node: ast.Node) -> Optional[Type]:
        return self.types.get(node)

    # -- globals by storage ---------------------------------------------
    def user_globals(self, storage: Optional[str] = None) -> list[Symbol]:
        """User-declared global variables, optionally only those of one
        storage qualifier (``"uniform"``, ``"attribute"``, ``"varying"``,
        ``"const"``, ``"in"``, ``"out"``)."""
        index = self._globals_index()
        return list(index.get(storage, ()))

    def _globals_index(self) -> dict[Optional[str], list[Symbol]]:
        """The user globals in symbol order, all (key ``None``) and by
        storage qualifier; made again whenever ``symbols`` has grown or been
        replaced (the linker and several rules ask for each storage)."""
        symbols = self.symbols
        cached = self.__dict__.get("_globals_by_storage")
        if cached is not None and cached[0] is symbols and cached[1] == len(symbols):
            return cached[2]
        index: dict[Optional[str], list[Symbol]] = {None: []}
        for symbol in symbols:
            if symbol.kind == VARIABLE and symbol.is_global:
                index[None].append(symbol)
                storage = symbol.storage
                if storage is not None:
                    index.setdefault(storage, []).append(symbol)
        self.__dict__["_globals_by_storage"] = (symbols, len(symbols), index)
        return index

    @property
    def attributes(self) -> list[Symbol]:
        return self.user_globals("attribute")

    @property
    def uniforms(self) -> list[Symbol]:
        return self.user_globals("uniform")

    @property
    def varyings(self) -> list[Symbol]:
        return self.user_globals("varying")

    @property
    def inputs(self) -> list[Symbol]:
        """Stage inputs: attributes (vertex), varyings (fragment) and ``in`` globals."""
        out = self.user_globals("in")
        if self.stage == "vertex":
            out = self.attributes + out
        elif self.stage == "fragment":
            out = self.varyings + out
        return out

    @property
    def outputs(self) -> list[Symbol]:
        """Stage outputs: varyings (vertex, geometry) and ``out`` globals."""
        out = self.user_globals("out")
        if self.stage != "fragment":
            out = self.varyings + out
        return out

    # -- built-ins -------------------------------------------------------
    @property
    def builtin_symbols(self) -> list[Symbol]:
        return [s for s in self.symbols if s.kind == BUILTIN]

    @property
    def builtins_read(self) -> set[str]:
        return {s.name for s in self.builtin_symbols if s.is_read}

    @property
    def builtins_written(self) -> set[str]:
        return {s.name for s in self.builtin_symbols if s.is_written}

    # -- functions ------------------------------------------------------
    def function(self, name: str) -> list[FunctionInfo]:
        return [f for f in self.functions if f.name == name]

    @property
    def main(self) -> Optional[FunctionInfo]:
        for f in self.functions:
            if f.name == "main" and f.definition is not None:
                return f
        return None

    def functions_called_from_main(self) -> list[FunctionInfo]:
        """User functions reachable from ``main`` (main excluded), in
        depth-first call order."""
        main = self.main
        if main is None:
            return []
        seen: set[int] = {id(main)}
        order: list[FunctionInfo] = []
        stack = list(reversed(main.calls))
        while stack:
            f = stack.pop()
            if id(f) in seen:
                continue
            seen.add(id(f))
            order.append(f)
            stack.extend(reversed(f.calls))
        return order

    def builtin_functions_called_from_main(self) -> set[str]:
        main = self.main
        if main is None:
            return set()
        names = set(main.builtin_calls)
        for f in self.functions_called_from_main():
            names |= f.builtin_calls
        return names
