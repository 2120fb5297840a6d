"""Which of the files given form a program: one rule for ``glslx check``
and ``glslx translate`` (and the API's :func:`glslx.check`).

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
   (Only ``check`` looks on disk; ``translate`` groups the files given.)
4. A given shader that defines no ``main`` (``lighting.frag``, a library of
   functions) and has no partner of its own stem joins every program of the
   files given in its directory whose shaders of its stage declare, without
   defining, a function it defines (``vec4 shade(vec3);`` in ``main.frag``):
   GLSL 1.10 §2.1 links "multiple shaders of the same type" into one
   executable.  Its own stem forms no program then.
5. A program that has no vertex or no fragment shader at all borrows the shaders of
   that stage when exactly one other program of the files given in its
   directory has them:
   ``a.vert a.frag b.frag`` is two programs, ``a.vert + a.frag`` and
   ``a.vert + b.frag`` (two fragment shaders sharing one vertex shader).
   With two candidates (``a.vert a.frag b.vert b.frag c.frag``) nothing is
   borrowed.  A program all of whose files went into other programs by
   these steps is dropped.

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
from ..stages import stage_from_filename, stem_of

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional


@record
class ProgramFiles:
    """A program's files: those given (with their stages) and partners found on disk."""

    name: Optional[str]
    given: list[str] = field(default_factory=list)
    partners: list[tuple[str, str]] = field(default_factory=list)  # (path, stage)
    configured: bool = False  # from the configuration's ``programs`` table: taken as it is


def _key(path: str) -> str:
    return os.path.normcase(os.path.abspath(path))


def group_files(
    files: Sequence[tuple[str, str]],
    *,
    one_program: bool = False,
    config_for: Optional[Callable[[str], object]] = None,
    defines_main: Optional[Callable[[str], bool]] = None,
    resolves: Optional[Callable[[str, str], bool]] = None,
    on_disk: bool = True,
) -> list[ProgramFiles]:
    """Group ``files`` (``(path, stage)`` pairs in command-line order) into
    programs.  ``defines_main(path)`` tells whether a given shader defines
    ``main`` and ``resolves(library, path)``
    whether ``library`` defines a function that ``path`` declares without
    defining (step 4; without both, no library joins); ``on_disk=False`` looks for
    no partners on disk."""
    if one_program:
        return [ProgramFiles("program", [path for path, _ in files])] if files else []
    given_keys = {_key(path) for path, _ in files}
    stage_of = {path: stage for path, stage in files}
    groups: dict[tuple, ProgramFiles] = {}
    for path, _stage in files:
        configured = _configured_program(path, config_for) if config_for else None
        if configured is not None:
            key, name, paths = configured
            group = groups.setdefault(key, ProgramFiles(name, configured=True))
            group.given.append(path)
            if len(group.given) == 1:
                group.partners = [(p, stage_from_filename(p) or "") for p in paths
                                  if _key(p) not in given_keys]
            continue
        directory, base = os.path.split(path)
        key = ("stem", _key(directory or os.curdir), stem_of(base))
        groups.setdefault(key, ProgramFiles(stem_of(base))).given.append(path)
    listings: dict[str, list[str] | None] = {}  # one directory listing per directory
    for key, group in groups.items():
        if key[0] == "stem" and on_disk:
            group.partners = _partners_on_disk(group, stage_of, given_keys, listings)
    result = list(groups.values())
    if defines_main is not None and resolves is not None:
        result = _join_libraries(result, stage_of, defines_main, resolves)
    return _share_stages(result, stage_of)


def _directory(group: ProgramFiles) -> str:
    return _key(os.path.dirname(group.given[0]) or os.curdir) if group.given else ""


def _join_libraries(groups: list[ProgramFiles], stage_of: dict[str, str], defines_main,
                    resolves) -> list[ProgramFiles]:
    """Step 4: a given shader without ``main`` and without stem partners
    joins the programs whose shaders of its stage need a function it defines."""
    for index, group in enumerate(groups):
        if group.configured or len(group.given) != 1 or group.partners:
            continue  # configured programs are taken as they are; a stem pair stays a pair
        (path,) = group.given
        stage = stage_of[path]
        if defines_main(path):
            continue
        targets = [other for k, other in enumerate(groups)
                   if k != index and not other.configured and _directory(other) == _directory(group)
                   and any(stage_of[p] == stage and resolves(path, p) for p in other.given)]
        if targets:
            group.given.remove(path)
            for other in targets:
                other.given.append(path)
    return [group for group in groups if group.given]


def _share_stages(groups: list[ProgramFiles], stage_of: dict[str, str]) -> list[ProgramFiles]:
    """Step 5: a program missing a stage borrows it from the one other
    program of the files given that has it."""
    # A stage a program has a shader of, with or without main (a library
    # alone is L030, not a reason to borrow).
    supplied = [{stage_of[p] for p in group.given} | {stage for _, stage in group.partners if stage}
                for group in groups]
    # Linear in the programs (a directory of thousands of single shaders):
    # each program's directory once, the programs that have each stage by directory.
    directories = [_directory(group) for group in groups]
    having: dict[tuple[str, str], list[int]] = {}
    for k, other in enumerate(groups):
        if other.configured:
            continue
        for stage in ("vertex", "fragment"):
            if any(stage_of[p] == stage for p in other.given) or any(s == stage for _, s in other.partners):
                having.setdefault((directories[k], stage), []).append(k)
    borrowed: dict[int, list[tuple[list[str], list[tuple[str, str]]]]] = {}
    for index, stages in enumerate(supplied):
        if groups[index].configured:
            continue
        for stage in ("vertex", "fragment"):
            if stage in stages:
                continue
            # Only a single lender counts: a directory with three programs
            # of the stage has two besides this one (no list of them all
            # per program: that was quadratic in a directory's programs).
            having_stage = having.get((directories[index], stage), ())
            if len(having_stage) > 2:
                continue
            lenders = [k for k in having_stage if k != index]
            if len(lenders) == 1:
                lender = groups[lenders[0]]
                borrowed.setdefault(index, []).append((
                    [p for p in lender.given if stage_of[p] == stage],
                    [(p, s) for p, s in lender.partners if s == stage]))
    for index, parts in borrowed.items():
        group = groups[index]
        for given, partners in parts:
            group.given.extend(p for p in given if p not in group.given)
            group.partners.extend(p for p in partners if p not in group.partners)
    # in how many programs each given file is
    programs_of: dict[str, int] = {}
    for group in groups:
        for p in set(group.given):
            programs_of[p] = programs_of.get(p, 0) + 1
    kept, seen = [], set()
    for index, group in enumerate(groups):
        elsewhere = all(programs_of[p] - 1 > 0 for p in set(group.given))  # every file is in another program too
        if index not in borrowed and elsewhere and not group.partners:
            continue
        files = frozenset(group.given) | frozenset(p for p, _ in group.partners)
        if files in seen:
            continue  # x.frag y.vert: each borrowed the other's stage, one program
        seen.add(files)
        kept.append(group)
    return kept


def _shader_names_by_stem(names: list[str]) -> dict[str, list[str]]:
    """The names with a shader extension, sorted, by stem."""
    out: dict[str, list[str]] = {}
    for name in sorted(names):
        if stage_from_filename(name) is not None:
            out.setdefault(stem_of(name), []).append(name)
    return out


def _configured_program(path: str, config_for) -> Optional[tuple[tuple, str, list[str]]]:
    config = config_for(path)
    for program in getattr(config, "programs", ()):
        paths = config.program_paths(program)
        if _key(path) in {_key(p) for p in paths}:
            return ("config", config.path, program.name), program.name, paths
    return None


def _partners_on_disk(group: ProgramFiles, stage_of: dict[str, str], given_keys: set[str],
                      listings: dict | None = None) -> list[tuple[str, str]]:
    first = group.given[0]
    if stage_from_filename(first) is None:
        return []  # `--stage` on an unusual name (or stdin): no stem to pair by
    directory, base = os.path.split(first)
    stem = stem_of(base)
    listings = {} if listings is None else listings
    if directory not in listings:
        try:
            listings[directory] = _shader_names_by_stem(os.listdir(directory or os.curdir))
        except OSError:
            listings[directory] = None
    by_stem = listings[directory]
    if by_stem is None:
        return []
    names = by_stem.get(stem, ())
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
