"""Scopes and the built-in environment.

GLSL 1.10 §4.2.1-4.2.2: "The scope of a variable is determined by where it
is declared ... Within a declaration, the scope of a name starts immediately
after the initializer if present or immediately after the name being
declared if not."  The built-in names live in a scope outside the global
one (GLSL 1.10 §4.2.3: "the built-in functions ... are in a scope outside
the global scope"), so user globals may hide them.

Namespaces: GLSL 1.10 keeps functions apart from variables and types (a
variable named like a function neither clashes with nor hides it).  GLSL
1.20 §4.2.6 and ES 1.00 §4.2.6 share one namespace: "a function name [is
hidden] by a variable of the same name in an inner scope".

The built-in tables are read once per (version, stage, extensions) and
cached; each analysis gets fresh :class:`Symbol` objects (their ``uses``
are per shader), made only for the names a shader mentions.
"""

from __future__ import annotations

from functools import lru_cache

from ..builtins.constants import lookup_constant
from ..builtins.functions import all_overloads, lookup_functions
from ..builtins.variables import STRUCTS, Access, BuiltinVariable, lookup_variable
from ..records import field, record
from ..types import INT, ArrayType, Type
from ..version import Version
from .analysis import BUILTIN, STRUCT, FunctionInfo, Symbol

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

#: Implementation limits used for built-in constants and the built-in arrays
#: they size, where an implementation usually reports more than the spec
#: minimum (Mesa's values): checking against the minimum would reject
#: shaders every driver accepts (``gl_TexCoord[5]``, ``gl_FragData[3]``).
#: Desktop GLSL only; ES 1.00 keeps its minimums.
DESKTOP_LIMITS: dict[str, int] = {
    "gl_MaxTextureCoords": 8,
    "gl_MaxTextureUnits": 8,
    "gl_MaxDrawBuffers": 8,
    "gl_MaxClipPlanes": 8,
    "gl_MaxLights": 8,
    "gl_MaxVertexTextureImageUnits": 16,
    "gl_MaxTextureImageUnits": 16,
    "gl_MaxCombinedTextureImageUnits": 32,
    "gl_MaxVaryingFloats": 60,
    "gl_MaxVertexUniformComponents": 4096,
    "gl_MaxFragmentUniformComponents": 4096,
}


#: Built-in constants an extension raises: EXT_draw_buffers makes
#: gl_MaxDrawBuffers in ES 1.00 "the value of MAX_DRAW_BUFFERS_EXT", which
#: the implementation chooses; glslx takes 4, the minimum of ES 3.00 whose
#: API the extension follows ("restrictions informed by the OpenGL ES 3.0 API").
EXTENSION_CONSTANTS = {("GL_EXT_draw_buffers", "gl_MaxDrawBuffers"): 4}


def constant_limit(name: str, version: Version, extensions: frozenset = frozenset()) -> Optional[int]:
    """The value the checker gives built-in constant ``name``."""
    row = lookup_constant(name, version)
    if row is None:
        return None
    raised = [v for (ext, const), v in EXTENSION_CONSTANTS.items() if const == name and ext in extensions]
    if raised:
        return max([row.value, *raised])
    if version.is_desktop:
        return max(row.value, DESKTOP_LIMITS.get(name, row.value))
    return row.value


@record(eq=False, slots=True)
class FunctionGroup:
    """The overloads of one function name visible from a scope: user
    signatures (declared at global scope) and built-in signatures."""

    name: str
    user: list[FunctionInfo] = field(default_factory=list)
    builtins: list = field(default_factory=list)  # FunctionSignature

    @property
    def has_user(self) -> bool:
        return bool(self.user)


Entry = Symbol | FunctionGroup


class Scope:
    """One lexical scope: variables and struct names in ``names``, function
    groups in ``functions`` (only the global scope has user functions), and
    the default precisions set by ``precision`` statements (ES 1.00 §4.5.3:
    "The precision statement has the same scoping rules as variable
    declarations")."""

    __slots__ = ("parent", "names", "functions", "precisions", "is_global")

    def __init__(self, parent: Optional["Scope"] = None, *, is_global: bool = False):
        self.parent = parent
        self.names: dict[str, Symbol] = {}
        self.functions: dict[str, FunctionGroup] = {}
        self.precisions: dict[str, str] = {}
        self.is_global = is_global

    def local(self, name: str) -> Optional[Symbol]:
        return self.names.get(name)

    def default_precision(self, type_word: str) -> Optional[str]:
        scope: Optional[Scope] = self
        while scope is not None:
            p = scope.precisions.get(type_word)
            if p is not None:
                return p
            scope = scope.parent
        return None


#: (version, stage, extensions) -> the names that are no built-in there.
_MISSING: dict[tuple, set[str]] = {}


class BuiltinScope(Scope):
    """The outermost scope, filled from the built-in tables on first use of
    each name."""

    __slots__ = ("version", "stage", "extensions", "_missing")

    def __init__(self, version: Version, stage: str, extensions: frozenset[str]):
        super().__init__(None)
        self.version = version
        self.stage = stage
        self.extensions = extensions
        # Names found not to be built-ins depend only on (version, stage,
        # extensions): the set is shared by every analysis with that key.
        key = (version, stage, extensions)
        missing = _MISSING.get(key)
        if missing is None:
            missing = set()
            if len(_MISSING) < 1024:
                _MISSING[key] = missing
        self._missing: set[str] = missing
        # ES 1.00 §4.5.3: "The vertex language has the following predeclared
        # globally scoped default precision statements: precision highp
        # float; precision highp int; precision lowp sampler2D; precision
        # lowp samplerCube;" and the fragment language "precision mediump
        # int; precision lowp sampler2D; precision lowp samplerCube;" with
        # no default precision for float.
        if version.is_es:
            if stage == "fragment":
                self.precisions.update({"int": "mediump", "sampler2D": "lowp", "samplerCube": "lowp"})
            else:
                self.precisions.update({"float": "highp", "int": "highp", "sampler2D": "lowp",
                                        "samplerCube": "lowp"})

    def fill(self, name: str) -> None:
        """Make the entries for ``name`` if it is a built-in."""
        if name in self._missing or name in self.names or name in self.functions:
            return
        made = False
        if name.startswith("gl_"):
            info = builtin_variable_info(name, self.version, self.stage, self.extensions)
            if info is not None:
                type_, qualifiers, writable, row = info
                self.names[name] = Symbol(name, BUILTIN, type_, qualifiers, None, None, row=row,
                                          is_global=True, writable=writable)
                made = True
            struct = STRUCTS.get(name)
            if struct is not None and not made:
                self.names[name] = Symbol(name, STRUCT, struct, (), None, None, is_global=True)
                made = True
        sigs = builtin_signatures(name, self.version, self.stage, self.extensions)
        if sigs:
            self.functions[name] = FunctionGroup(name, [], list(sigs))
            made = True
        if not made and len(self._missing) < 100_000:  # bounded: user names of every shader end up here
            self._missing.add(name)


@lru_cache(maxsize=4096)
def builtin_signatures(name: str, version: Version, stage: str, extensions: frozenset[str]) -> tuple:
    """The built-in overloads of ``name`` (cached per version, stage and extensions)."""
    if not all_overloads(name):
        return ()
    try:
        return tuple(lookup_functions(name, version, stage, extensions))
    except ValueError:  # a stage the tables do not know
        return ()


@lru_cache(maxsize=4096)
def builtin_variable_info(name: str, version: Version, stage: str, extensions: frozenset = frozenset()):
    """``(type, qualifiers, writable, row)`` of a built-in variable or
    constant in ``version`` and ``stage`` with ``extensions`` enabled, or ``None``."""
    try:
        row: Optional[BuiltinVariable] = lookup_variable(name, version, stage, extensions)
    except ValueError:
        row = None
    if row is not None:
        type_ = row.type_in(version)
        if isinstance(type_, ArrayType) and row.is_array:
            size_word = row.decl.split("[", 1)[1].rstrip("]")
            if size_word and not size_word.isdigit():
                type_ = ArrayType(type_.element, constant_limit(size_word, version, extensions))
            if row.inner_size is not None:  # gl_TexCoordIn[][gl_MaxTextureCoords]
                inner = ArrayType(type_.element.element, constant_limit(row.inner_size, version, extensions))
                type_ = ArrayType(inner, type_.size)
        writable = row.access is not Access.READ_ONLY
        return type_, (row.storage,), writable, row
    const = lookup_constant(name, version)
    if const is not None:
        return INT, ("const",), False, const
    return None


def unsized_builtin_bound(row: BuiltinVariable, version: Version) -> Optional[int]:
    """The largest size an unsized built-in array may take
    (``gl_TexCoord``: gl_MaxTextureCoords)."""
    if row.max_size is None:
        return None
    return constant_limit(row.max_size, version)


def builtin_type_of(symbol: Symbol) -> Type:
    return symbol.type
