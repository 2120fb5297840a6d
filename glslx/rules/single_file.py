"""Checking a single-file program (a :mod:`glslx.conventions` file).

The file is built once per stage of its convention (the stage's macros added
to the file's own source options), each build runs the front end and the
lint rules, the builds are linked as one program, and the findings are
merged into one report for the file:

* a finding reported identically by several builds (shared code) is
  reported once;
* a finding that only some builds report says which (``[VERTEX]``), unless
  the text it points at is active only in those builds anyway;
* an unused-uniform finding (W006) in shared code is kept only when every
  build that has the declaration reports it (a uniform declared for both
  stages and read by one is used), and one in a stage's own section is
  dropped when another build reads a uniform of that name (the libretro
  files declare ``TextureSize`` in both sections), as for a program of
  several files (:mod:`glslx.checking`).
"""

from __future__ import annotations

from ..diagnostics import Diagnostic


def build_fronts(path: str, data: bytes, convention, options, front_end) -> list:
    """One front end per build of ``convention`` (``options``: the file's own)."""
    from ..source_options import SourceOptions

    base = options or SourceOptions()
    fronts = []
    for build in convention.builds:
        extra = SourceOptions(defines=build.defines)
        fronts.append(front_end(path, data, build.stage, base.merged(extra)))
    return fronts


def _active(front, offset: int) -> bool:
    pp = front.preprocessed
    if pp is None:
        return True
    return any(p.expansion is None and p.orig_start <= offset < max(p.orig_end, p.orig_start + 1)
               for p in pp.pieces)


def merge_findings(fronts: list, convention, per_build: list[list[Diagnostic]]) -> list[Diagnostic]:
    """The findings of every build, deduplicated and labelled (see the module)."""
    seen: dict[tuple, tuple[Diagnostic, set[int]]] = {}
    for index, found in enumerate(per_build):
        for diagnostic in found:
            key = (diagnostic.code, diagnostic.span.start, diagnostic.span.end,
                   diagnostic.message if diagnostic.code != "W006" else "")
            if key in seen:
                seen[key][1].add(index)
            else:
                seen[key] = (diagnostic, {index})
    out = []
    everywhere = set(range(len(fronts)))
    for (code, start, _end, _message), (diagnostic, builds) in seen.items():
        active = {i for i in everywhere if _active(fronts[i], start)}
        if code == "W006" and builds != active:
            continue
        if builds != everywhere and builds != active and not code.startswith("L"):
            labels = ", ".join(convention.builds[i].label for i in sorted(builds))
            diagnostic = Diagnostic(diagnostic.code, diagnostic.severity, f"{diagnostic.message} [{labels}]",
                                    diagnostic.span, diagnostic.source, diagnostic.labels, diagnostic.help,
                                    diagnostic.fix)
        out.append(diagnostic)
    return out
