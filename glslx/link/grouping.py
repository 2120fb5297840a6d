"""Which files of a ``glslx check`` form a program.

In order of precedence:

1. ``--program``: every file given is one program (any names; the stage of
   each comes from ``--stage`` or its extension).
2. The ``programs`` table of the file's configuration (``glslx.toml`` or
   ``[tool.glslx]``): a given file listed there is linked with the other
   files of its program, read from disk when they were not given.
3. Otherwise files with the same stem in the same directory form a program:
   ``phong.vert`` + ``phong.frag``.  A stage that none of the given files
   supplies is looked for on disk by the same rule, so the pre-commit hook,
   which passes only changed files, still links ``phong.frag`` with the
   ``phong.vert`` next to it.  When two files on disk could supply the same
   missing stage (``phong.vert`` and ``phong.vs``), neither is taken.

Files found on disk (*partners*) are read and linked but not reported on:
a link diagnostic is reported when its primary span or one of its labelled
spans lies in a given file, so a one-sided edit (``vUv`` changed to
``vec3`` in ``phong.vert`` only) still shows the mismatch, whose primary
span may be in the partner.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from ..records import field, record
from typing import Optional

from ..stages import stage_from_filename, stem_of


@record
class ProgramFiles:
    """A program's files: those given (with their stages) and partners found on disk."""

    name: Optional[str]
    given: list[str] = field(default_factory=list)
    partners: list[tuple[str, str]] = field(default_factory=list)  # (path, stage)


def _key(path: str) -> str:
    return os.path.normcase(os.path.abspath(path))


def group_files(
    files: Sequence[tuple[str, str]],
    *,
    one_program: bool = False,
    config_for: Optional[Callable[[str], object]] = None,
) -> list[ProgramFiles]:
    """Group ``files`` (``(path, stage)`` pairs in command-line order) into programs."""
    if one_program:
        return [ProgramFiles("program", [path for path, _ in files])] if files else []
    given_keys = {_key(path) for path, _ in files}
    stage_of = {path: stage for path, stage in files}
    groups: dict[tuple, ProgramFiles] = {}
    for path, stage in files:
        configured = _configured_program(path, config_for) if config_for else None
        if configured is not None:
            key, name, paths = configured
            group = groups.setdefault(key, ProgramFiles(name))
            group.given.append(path)
            if len(group.given) == 1:
                group.partners = [(p, stage_from_filename(p) or "") for p in paths
                                  if _key(p) not in given_keys]
            continue
        directory, base = os.path.split(path)
        key = ("stem", _key(directory or os.curdir), stem_of(base))
        groups.setdefault(key, ProgramFiles(stem_of(base))).given.append(path)
    for key, group in groups.items():
        if key[0] == "stem":
            group.partners = _partners_on_disk(group, stage_of, given_keys)
    return list(groups.values())


def _configured_program(path: str, config_for) -> Optional[tuple[tuple, str, list[str]]]:
    config = config_for(path)
    for program in getattr(config, "programs", ()):
        paths = config.program_paths(program)
        if _key(path) in {_key(p) for p in paths}:
            return ("config", config.path, program.name), program.name, paths
    return None


def _partners_on_disk(group: ProgramFiles, stage_of: dict[str, str], given_keys: set[str]) -> list[tuple[str, str]]:
    first = group.given[0]
    if stage_from_filename(first) is None:
        return []  # `--stage` on an unusual name (or stdin): no stem to pair by
    directory, base = os.path.split(first)
    stem = stem_of(base)
    try:
        names = sorted(os.listdir(directory or os.curdir))
    except OSError:
        return []
    present = {stage_of[path] for path in group.given}
    candidates: dict[str, list[str]] = {}
    for name in names:
        stage = stage_from_filename(name)
        path = os.path.join(directory, name)
        if stage is None or stem_of(name) != stem or stage in present or _key(path) in given_keys:
            continue
        if os.path.isfile(path):
            candidates.setdefault(stage, []).append(path)
    return [(paths[0], stage) for stage, paths in sorted(candidates.items()) if len(paths) == 1]
