"""Translated preludes: the engine's declarations, translated with the source.

An engine puts text of its own before a material's source (``--prelude``,
the configuration's ``prelude``): three.js's ``ShaderMaterial`` prepends
``attribute vec3 position;``, ``uniform mat4 modelViewMatrix;`` and the
rest, so a material uses ``position`` without declaring it.  Moving such a
material to a modern target moves the engine's prelude too: three.js's
own WebGL 2 path (``glslVersion: GLSL3``, and a ``RawShaderMaterial`` that
declares its inputs itself) prepends ``in vec3 position;`` where WebGL 1
had ``attribute``.  So the edits a translation makes inside a prelude are
not refused (M019 is for ``#include``d files, whose text other programs
share): they are applied to the prelude's own text, which the translation
returns next to the sources (``Translation.preludes``, written to
``-o DIR`` under the prelude's file name and listed in the manifest's
``preludes``).  The engine puts the translated prelude where it put the
original, after the translation's ``#version`` line, as glslx reads
preludes (:mod:`glslx.syntax.pp_include`); glslx's own compile and link of
the translation (:mod:`.selfcheck`) reads it so.

Under several configurations (:mod:`.configurations`) each translates the
prelude text its preprocessor made active, and the edits are merged as
the sources' are (identical edits are one; a declaration under
``#ifdef USE_TANGENT`` is translated by the configurations that define
it); glslx then compiles the translation, after the merged prelude, in
every configuration.  A prelude shared by stages that translate it
differently (``varying`` is ``out`` in a vertex prelude and ``in`` in a
fragment one), or two overlapping edits that differ, has no one
translation: error M053, with both stages or spans named.
"""

from __future__ import annotations

from ..diagnostics import Diagnostic, Edit, Label, Severity
from ..source import Span
from .codes import PRELUDE_CODES
from .edits import OverlappingEdits, apply_edits

#: M053, declared in :mod:`glslx.translate.codes` (gathering every code for
#: ``glslx check`` then does not import this module).
CODES: dict[str, tuple[str, str]] = PRELUDE_CODES

__all__ = ["CODES", "manifest_entries", "merge_preludes", "prelude_edits", "split_prelude_edits",
           "translate_preludes"]


def split_prelude_edits(stage, edits: list) -> list:
    """The edits of ``edits`` outside the stage's own text that lie in a
    prelude, moved (as offsets into the prelude's own text) to
    ``stage.prelude_edits``; the others are returned."""
    limit = len(stage.text)
    kept = []
    for edit in edits:
        region = stage.source.region_at(edit.span.start) if edit.span.start > limit else None
        if region is None or region.kind != "prelude" or edit.span.end > region.base + len(region.source.text):
            kept.append(edit)
            continue
        local = Edit(Span(edit.span.start - region.base, edit.span.end - region.base), edit.replacement)
        stage.prelude_edits.setdefault(region.source.path, (region.source, []))[1].append(local)
    return kept


def translate_preludes(program) -> dict[str, str]:
    """Prelude name -> translated text, for every prelude a stage of
    ``program`` read (one it did not edit comes back as it was); M053 for a
    prelude two stages translate differently goes to ``program.diagnostics``."""
    out: dict[str, str] = {}
    by: dict[str, str] = {}
    for stage in program.stages:
        for region in stage.source.regions:
            if region.kind != "prelude":
                continue
            name = region.source.path
            _, edits = stage.prelude_edits.get(name, (region.source, []))
            text = apply_edits(region.source.text, edits)
            if name in out and out[name] != text:
                program.diagnostics.append(_differs(name, region.source, by[name], stage.name))
                continue
            out.setdefault(name, text)
            by.setdefault(name, stage.name)
    return out


def prelude_edits(program) -> dict:
    """Prelude name -> (its SourceFile, the edits of ``program``'s stages in
    its text), every prelude a stage read (no edits: an empty list)."""
    out: dict = {}
    for stage in program.stages:
        for region in stage.source.regions:
            if region.kind == "prelude":
                _, edits = stage.prelude_edits.get(region.source.path, (region.source, []))
                out.setdefault(region.source.path, (region.source, []))[1].extend(edits)
    return out


def merge_preludes(per_config: list[tuple[str, dict]], diagnostics: list) -> dict[str, str]:
    """The translated preludes of several configurations ((name,
    :func:`prelude_edits`) each) merged as the sources are: a configuration
    edits the text its preprocessor made active (three.js's prefix declares
    ``attribute vec4 tangent;`` under ``#ifdef USE_TANGENT``), identical
    edits are one, and every configuration then reads the one text (glslx
    compiles the translation in each).  Two edits that overlap and differ
    are M053."""
    sources: dict = {}
    chosen: dict[str, dict] = {}
    for config, table in per_config:
        for name, (source, edits) in table.items():
            sources.setdefault(name, source)
            bucket = chosen.setdefault(name, {})
            for edit in edits:
                bucket.setdefault((edit.span.start, edit.span.end, edit.replacement), (edit, config))
    out: dict[str, str] = {}
    for name, source in sources.items():
        made = list(chosen[name].values())
        try:
            out[name] = apply_edits(source.text, [edit for edit, _ in made])
        except OverlappingEdits as error:
            by = {id(edit): config for edit, config in made}
            first, second = by.get(id(error.first), "?"), by.get(id(error.second), "?")
            diagnostics.append(Diagnostic(
                "M053", Severity.ERROR, f"the prelude {name} translates differently for configuration {first} "
                f"and for configuration {second}", error.first.span, source,
                labels=[Label(error.second.span, f"translated otherwise in configuration {second}", source)],
                help="give each configuration's translation the same text here, or move the declaration "
                     "into the sources"))
            out[name] = source.text
    return out


def _differs(name: str, source, first: str, second: str) -> Diagnostic:
    return Diagnostic(
        "M053", Severity.ERROR, f"the prelude {name} translates differently for {first} and for {second}",
        Span(0, 0), source, labels=[Label(Span(0, 0), f"read before {first} and {second}", source)],
        help="give each stage (or configuration) a prelude of its own (per-file-options), "
             "or move the declarations that differ into the sources")


def manifest_entries(program, preludes: dict[str, str]) -> list[dict]:
    """The manifest's ``preludes``: each prelude (``file`` as given,
    ``output`` the name ``-o DIR`` writes it under), the stage files it
    goes before, and whether the translation changed it."""
    import os

    entries: dict[str, dict] = {}
    for stage in program.stages:
        for region in stage.source.regions:
            if region.kind != "prelude" or region.source.path not in preludes:
                continue
            name = region.source.path
            entry = entries.setdefault(name, {"file": name, "output": os.path.basename(name), "stages": [],
                                              "translated": preludes[name] != region.source.text})
            if stage.name not in entry["stages"]:
                entry["stages"].append(stage.name)
    return list(entries.values())
