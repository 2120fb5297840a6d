"""``glslx translate`` over several programs: the files given are grouped
by the one rule of :mod:`glslx.link.grouping` (the files given only; no
partners are read from disk), and each program is translated as a unit.

A shader shared by two programs (``a.vert`` of ``a.vert a.frag b.frag``)
is written once; when the programs translate it differently (each assigns
the locations its fragment shader needs) that is error M030 and nothing
is written.  One program writes ``interface.json``; several write
``<program>.interface.json`` each.
"""

from __future__ import annotations

from ..diagnostics import Diagnostic, Severity
from ..source import SourceFile, Span
from ..stages import stage_from_filename
from .api import Translation, translate


def group_sources(sources: list[tuple[str, str]], *, one_program: bool) -> list[tuple[str, list[tuple[str, str]]]]:
    """``(program name, sources)`` of each program the files form."""
    from ..checking import defines_main, resolver
    from ..link.grouping import group_files
    from ..program import read_shader_bytes

    text_of = dict(sources)
    if one_program or len(sources) < 2:
        return [("program", sources)]
    staged = [(path, stage_from_filename(path)) for path, _ in sources]
    if any(stage is None for _, stage in staged):
        return [("program", sources)]  # the translator reports the file it cannot place (M007)
    fronts = {path: read_shader_bytes(path, text_of[path].encode("utf-8", "surrogateescape"), stage)
              for path, stage in staged}
    groups = group_files(staged, defines_main=lambda path: defines_main(fronts[path]),
                         resolves=resolver(fronts), on_disk=False)
    return [(group.name or "program", [(path, text_of[path]) for path in group.given]) for group in groups]


def translate_programs(programs: list[tuple[str, list[tuple[str, str]]]], target: str, *, jobs: int = 1,
                       **options) -> tuple[Translation, dict[str, dict]]:
    """Translate each program (in ``jobs`` processes, :func:`glslx.jobs.ordered_map`);
    the combined sources and diagnostics, and each program's manifest by program name."""
    from ..jobs import ordered_map

    combined = Translation({}, {})
    manifests: dict[str, dict] = {}
    seen: set[str] = set()
    results = ordered_map(lambda program: translate(program[1], target, **options), programs, jobs)
    for (name, sources), result in zip(programs, results):
        for diagnostic in result.diagnostics:
            key = (diagnostic.code, diagnostic.message, diagnostic.span.start,
                   diagnostic.source.path if diagnostic.source else None)
            if key not in seen:
                seen.add(key)
                combined.diagnostics.append(diagnostic)
        for path, text in result.sources.items():
            if path in combined.sources and combined.sources[path] != text:
                combined.diagnostics.append(Diagnostic(
                    "M030", Severity.ERROR,
                    f"{path} is shared by several programs and translates differently in program `{name}`",
                    Span(0, 0), SourceFile(path, dict(sources).get(path, "")),
                    help="translate each program on its own (glslx translate a.vert a.frag; "
                         "glslx translate a.vert b.frag) or write them as one with --program"))
            combined.sources.setdefault(path, text)
        for path, text in result.preludes.items():
            if path in combined.preludes and combined.preludes[path] != text:
                combined.diagnostics.append(Diagnostic(
                    "M053", Severity.ERROR, f"the prelude {path} translates differently in program `{name}`",
                    Span(0, 0), SourceFile(path, text), help="give each program's stages preludes of their own"))
            combined.preludes.setdefault(path, text)
        combined.generated += [g for g in result.generated if g not in combined.generated]
        combined.merged.update(result.merged)
        manifests[name] = result.manifest
    if not combined.ok:
        combined.sources = {}
        combined.preludes = {}
    combined.manifest = next(iter(manifests.values())) if len(manifests) == 1 else {}
    return combined, manifests
