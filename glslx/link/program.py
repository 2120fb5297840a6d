"""Lookups across the shaders of a program.

GLSL 1.10 §2.1 (and ES 1.00 §2.1): "A shader is a unit of source code in
one stage; a program is a set of shaders that are compiled and linked
together."  The :class:`~glslx.program.Program` is built in
:mod:`glslx.program`; this module holds the lookups the link checks make
across its shaders.
"""

from __future__ import annotations

from ..frontend import FrontEnd
from ..records import record
from ..source import SourceFile, Span

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Iterator, Optional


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


def paired_inputs(inputs: dict[str, list[Declared]], outputs: dict[str, list[Declared]]):
    """``(name, reader, writers, declarations, used)`` for each input of a
    reading stage: ``reader`` its first used declaration (or its first),
    ``writers`` the writing stage's declarations of that name (None when it
    declares none), ``used`` whether the reading stage uses it."""
    for name, declarations in inputs.items():
        used = [d for d in declarations if d.symbol.uses]
        yield name, (used[0] if used else declarations[0]), outputs.get(name), declarations, bool(used)


def read_but_not_written(declarations: list[Declared], writers: list[Declared]):
    """The first read of ``declarations`` when no declaration of ``writers``
    is written, else None."""
    read = first_read(declarations)
    return read if read is not None and first_write(writers) is None else None
