"""A program: the shaders linked together, and lookups across them.

GLSL 1.10 §2.1 (and ES 1.00 §2.1): "A shader is a unit of source code in
one stage; a program is a set of shaders that are compiled and linked
together."  Desktop GLSL 1.x lets several shaders of one stage link into one
executable (GLSL 1.10 §2.1: "multiple shaders of the same type ... linked
together"), so a :class:`Program` holds any number of shaders per stage.
"""

from __future__ import annotations

from ..records import field, record
from typing import Iterator, Optional

from ..frontend import FrontEnd
from ..source import SourceFile, Span
from ..version import Version

STAGE_ORDER = ("vertex", "geometry", "fragment")


@record(eq=False, slots=True)
class Declared:
    """One shader's declaration of a global name: the shader and its symbol."""

    shader: FrontEnd
    symbol: object  # glslx.semantic.Symbol

    @property
    def source(self) -> SourceFile:
        return self.shader.source

    @property
    def stage(self) -> str:
        return self.shader.stage or "fragment"

    @property
    def span(self) -> Span:
        return self.symbol.span or Span(0, 0)

    @property
    def type(self):
        return self.symbol.type

    @property
    def qualifiers(self) -> tuple[str, ...]:
        return self.symbol.qualifiers

    @property
    def declarator(self):
        return self.symbol.declaration


@record(eq=False)
class Program:
    """The shaders of one program (front-end results), in the order given."""

    shaders: list[FrontEnd] = field(default_factory=list)
    name: Optional[str] = None

    @property
    def version(self) -> Optional[Version]:
        """The highest version among the shaders (None if none has one)."""
        versions = [s.version for s in self.shaders if s.version is not None]
        return max(versions) if versions else None

    @property
    def is_es(self) -> bool:
        version = self.version
        return bool(version and version.is_es)

    @property
    def is_analysed(self) -> bool:
        """Every shader has a semantic analysis (none stopped at an error)."""
        return bool(self.shaders) and all(s.analysis is not None for s in self.shaders)

    @property
    def stages(self) -> list[str]:
        present = {s.stage or "fragment" for s in self.shaders}
        return [stage for stage in STAGE_ORDER if stage in present] + sorted(present - set(STAGE_ORDER))

    def shaders_of(self, stage: str) -> list[FrontEnd]:
        return [s for s in self.shaders if (s.stage or "fragment") == stage and s.analysis is not None]

    def has_stage(self, stage: str) -> bool:
        return bool(self.shaders_of(stage))


def globals_by_name(shaders: list[FrontEnd], storage: Optional[str] = None) -> dict[str, list[Declared]]:
    """User globals of ``shaders`` (optionally one storage qualifier), by name,
    each name's declarations in shader order."""
    table: dict[str, list[Declared]] = {}
    for shader in shaders:
        for symbol in shader.analysis.user_globals(storage):
            table.setdefault(symbol.name, []).append(Declared(shader, symbol))
    return table


def uses(declarations: list[Declared]) -> Iterator[tuple[Declared, object]]:
    """Every use of the declared symbols, with the declaration it belongs to."""
    for declared in declarations:
        for use in declared.symbol.uses:
            yield declared, use


def first_write(declarations: list[Declared]):
    return next(((d, u) for d, u in uses(declarations) if u.is_write), None)


def first_read(declarations: list[Declared]):
    return next(((d, u) for d, u in uses(declarations) if u.is_read), None)
