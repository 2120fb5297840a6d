"""The result of a translation and the shapes of its input, shared by
:mod:`glslx.translate.api` (one configuration) and
:mod:`glslx.translate.configurations` (every configuration, merged)."""

from __future__ import annotations

from typing import Mapping

from ..diagnostics import Diagnostic
from ..records import field, record
from ..stages import stage_from_filename

__all__ = ["Translation", "line_ends_like", "source_items"]


@record
class Translation:
    sources: dict[str, str]
    manifest: dict
    diagnostics: list[Diagnostic] = field(default_factory=list)
    #: names of the stages this translation generated
    generated: list[str] = field(default_factory=list)
    #: output name -> the input shaders merged into it
    merged: dict[str, list[str]] = field(default_factory=dict)
    #: prelude name -> its translated text (:mod:`glslx.translate.preludes`)
    preludes: dict[str, str] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return not any(d.is_error for d in self.diagnostics)


def source_items(sources) -> list[tuple[str, str, str | None]]:
    """``(name, text, stage)`` of a dict, a list of tuples or a linked
    :class:`glslx.program.Program` (its shaders' sources)."""
    if hasattr(sources, "shaders"):
        return [(s.source.path, s.source.text, s.stage) for s in sources.shaders]
    items = sources.items() if isinstance(sources, Mapping) else sources
    out = []
    for item in items:
        name, text, *rest = item
        stage = rest[0] if rest and rest[0] else stage_from_filename(name)
        out.append((name, text, stage))
    return out


def line_ends_like(original: str, text: str) -> str:
    """``text`` with CRLF line ends when every line of ``original`` ends
    with CRLF, so the lines the translation inserts match the file's."""
    newlines = original.count("\n")
    if not newlines or original.count("\r\n") != newlines:
        return text
    return text.replace("\r\n", "\n").replace("\n", "\r\n")
