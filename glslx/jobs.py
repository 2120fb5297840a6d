"""``glslx check`` over units of work: cached (:mod:`glslx.cache`) and spread
over processes (``-j N``).

A *unit* is a set of given files whose reports depend on no file given
outside it: every rule of :mod:`glslx.link.grouping` pairs files of one
directory (stems, libraries, shared stages), except the configuration's
``programs``, which join the directories of their files, and ``--program``,
which makes everything one unit.  With ``--no-link`` each file is a unit of
its own; a whole program in one file (:mod:`glslx.conventions`) too.

Each unit is checked by :func:`glslx.checking.check_files` on its own
files, which gives the reports that a run over all the files gives them; the
reports are then put in the order of that one run: the given files in the
order given, the one-file programs, then the partner files (read from disk)
that a link finding points into, in the order of the programs that first
read them.  So the output does not depend on the cache, on ``-j`` or on
which worker finished first.

Worker processes are forked (POSIX), so they share the parsed command line
and configuration; where ``fork`` is not available, units run in this
process.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence

from .records import record


@record
class Unit:
    """Indices into the inputs (in input order)."""

    indices: list


@record
class Report:
    """A :class:`glslx.checking.FileReport` as kept in the cache (the
    same fields; unpickling it needs no runner)."""

    path: str
    diagnostics: list
    suppressed: int = 0


@record
class UnitResult:
    """The reports of one unit: its given files' (by path), and the partner
    reports with the path of the first given file of the program that first
    read them, and their place among that program's partners."""

    given: dict
    partners: list  # (report, first given path, position)


#: :data:`glslx.checking.CONVENTION_PREFIX` (a test keeps them equal): a
#: run served from the cache does not import the runner.
CONVENTION_PREFIX = "convention:"


def default_jobs() -> int:
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def _directory_key(path: str) -> str:
    return os.path.normcase(os.path.abspath(os.path.dirname(path) or os.curdir))


def plan(inputs: Sequence[tuple[str, bytes, str]], *, link: bool, one_program: bool,
         config_for: Callable[[str], object] | None, single_prefix: str) -> list[Unit]:
    """The units of ``inputs`` (``(path, data, stage)``), in the order of their first file."""
    parent: dict = {}

    def find(key):
        parent.setdefault(key, key)
        while parent[key] != key:
            parent[key] = parent[parent[key]]
            key = parent[key]
        return key

    def union(a, b):
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[rb] = ra

    keys = []
    for index, (path, _, stage) in enumerate(inputs):
        if stage.startswith(single_prefix) or not link:
            keys.append(("file", index))
            continue
        if one_program:
            keys.append(("program",))
            continue
        key = ("dir", _directory_key(path))
        keys.append(key)
        find(key)
        config = config_for(path) if config_for is not None else None
        for program in getattr(config, "programs", ()):
            paths = config.program_paths(program)
            absolute = {os.path.normcase(os.path.abspath(p)) for p in paths}
            if os.path.normcase(os.path.abspath(path)) in absolute:
                program_key = ("config", config.path, program.name)
                union(key, program_key)
                for other in paths:
                    union(key, ("dir", _directory_key(other)))
    units: dict = {}
    for index, key in enumerate(keys):
        root = find(key) if key[0] == "dir" else key
        units.setdefault(root, Unit([])).indices.append(index)
    return list(units.values())


def _partner_candidates(paths: Sequence[str]) -> list:
    """``(path, digest)`` of every shader file in the directories of
    ``paths`` with the stem of one of them: what the linker may read from disk."""
    from .cache import digest, read_bytes
    from .stages import stage_from_filename, stem_of

    stems: dict[str, set] = {}
    for path in paths:
        directory, base = os.path.split(path)
        stems.setdefault(directory, set()).add(stem_of(base))
    out = []
    for directory, wanted in sorted(stems.items()):
        try:
            names = sorted(os.listdir(directory or os.curdir))
        except OSError:
            out.append((directory, None))
            continue
        for name in names:
            if stage_from_filename(name) is not None and stem_of(name) in wanted:
                path = os.path.join(directory, name)
                out.append((path, digest(read_bytes(path)) if os.path.isfile(path) else None))
    return out


class UnitRunner:
    """Checks units: ``check(inputs)`` runs :func:`check_files` on them;
    ``fingerprint(path)`` is what, besides the file's content, its reports
    depend on (configuration, source options)."""

    def __init__(self, inputs, check: Callable, fingerprint: Callable[[str], object], run_key, cache=None,
                 config_for=None):
        self.inputs = inputs
        self.check = check
        self.fingerprint = fingerprint
        self.run_key = run_key
        self.cache = cache
        self.config_for = config_for

    # -- the key of a unit ----------------------------------------------------

    def key(self, unit: Unit) -> str:
        from .cache import digest, key_of

        files = [(self.inputs[i][0], self.inputs[i][2], digest(self.inputs[i][1]),
                  self.fingerprint(self.inputs[i][0])) for i in unit.indices]
        paths = [self.inputs[i][0] for i in unit.indices]
        partners = _partner_candidates(paths)
        configured = []
        for path in paths:
            config = self.config_for(path) if self.config_for is not None else None
            for program in getattr(config, "programs", ()):
                for other in config.program_paths(program):
                    configured.append((other, digest(_read_file(other)), self.fingerprint(other)))
        partner_configs = [self.fingerprint(path) for path, _ in partners]
        return key_of((self.run_key, files, partners, partner_configs, sorted(set(configured))))

    # -- running ----------------------------------------------------------------

    def run_unit(self, unit: Unit):
        """The unit's :class:`UnitResult` and the files ``#include`` looked up."""
        from .syntax.pp_include import READ_OBSERVERS

        looked_up: list = []

        def observe(path, data):
            if self.cache is not None:
                from .cache import digest

                looked_up.append((path, digest(data)))

        READ_OBSERVERS.append(observe)
        try:
            groups: list = []
            reports = self.check([self.inputs[i] for i in unit.indices], groups)
        finally:
            READ_OBSERVERS.remove(observe)
        given_paths = {self.inputs[i][0] for i in unit.indices}
        given, partners = {}, []
        first_group: dict = {}
        for group in groups:
            for position, (path, _) in enumerate(group.partners):
                first_group.setdefault(path, (group.given[0] if group.given else "", position))
        for found in reports:
            report = Report(found.path, found.diagnostics, found.suppressed)
            if report.path in given_paths and report.path not in given:
                given[report.path] = report
            else:
                first, position = first_group.get(report.path, ("", 0))
                partners.append((report, first, position))
        return UnitResult(given, partners), looked_up

    def results(self, units: list[Unit], jobs: int) -> list[UnitResult]:
        """Each unit's result, from the cache or checked (in ``jobs`` processes)."""
        results: list = [None] * len(units)
        keys: list = [None] * len(units)
        todo = []
        for number, unit in enumerate(units):
            if self.cache is not None:
                keys[number] = self.key(unit)
                hit = self.cache.get(keys[number])
                if isinstance(hit, UnitResult):
                    results[number] = hit
                    continue
            todo.append(number)
        for number, (result, looked_up) in zip(todo, self._run_all([units[n] for n in todo], jobs)):
            results[number] = result
            if self.cache is not None:
                self.cache.put(keys[number], result, looked_up)
        return results

    def _run_all(self, units: list[Unit], jobs: int):
        if jobs <= 1 or len(units) <= 1 or not _can_fork():
            return [self.run_unit(unit) for unit in units]
        import multiprocessing

        global _WORKER_RUNNER
        _WORKER_RUNNER = self
        try:
            context = multiprocessing.get_context("fork")
            with context.Pool(min(jobs, len(units))) as pool:
                # Larger units first, so a big one does not start last.
                order = sorted(range(len(units)), key=lambda n: -len(units[n].indices))
                done = pool.map(_run_in_worker, [units[n] for n in order], chunksize=1)
        finally:
            _WORKER_RUNNER = None
        out: list = [None] * len(units)
        for n, value in zip(order, done):
            out[n] = value
        return out


def _read_file(path: str) -> bytes | None:
    from .cache import read_bytes

    return read_bytes(path)


_WORKER_RUNNER: UnitRunner | None = None


def _run_in_worker(unit: Unit):
    return _WORKER_RUNNER.run_unit(unit)


def _can_fork() -> bool:
    import multiprocessing

    return "fork" in multiprocessing.get_all_start_methods()


def assemble(inputs, units: list[Unit], results: list[UnitResult], single_prefix: str) -> list:
    """The reports in the order one run over all the inputs gives them."""
    given_of: dict = {}
    for result in results:
        given_of.update(result.given)
    ordered, seen = [], set()
    singles = []
    for path, _, stage in inputs:
        if stage.startswith(single_prefix):
            singles.append(path)
            continue
        if path not in seen and path in given_of:
            seen.add(path)
            ordered.append(given_of[path])
    single_reports = {}
    for unit, result in zip(units, results):
        for path, report in result.given.items():
            if inputs[unit.indices[0]][2].startswith(single_prefix):
                single_reports.setdefault(path, []).append(report)
    for path in singles:
        ordered.append(single_reports[path].pop(0))
    first_index: dict = {}
    for index, (path, _, _) in enumerate(inputs):
        first_index.setdefault(path, index)
    partners = [(first_index.get(first, len(inputs)), position, report)
                for result in results for report, first, position in result.partners]
    partners.sort(key=lambda item: (item[0], item[1]))
    ordered += [report for _, _, report in partners]
    return ordered


def _results_cache(args, settings):
    """The :class:`glslx.cache.Cache` this command line uses, or None."""
    if not getattr(args, "results_cache", False) or getattr(args, "no_cache", False):
        return None
    from .cache import Cache, cache_directory, disabled_by_environment

    if disabled_by_environment():
        return None
    return Cache(cache_directory(getattr(args, "cache_dir", None), settings.global_config()))


def use_cached_code_table(args, settings) -> None:
    """Take the table of codes from the cache (:data:`glslx.codes.PRESET`),
    or gather it and keep it there."""
    cache = _results_cache(args, settings)
    if cache is None:
        return
    from . import codes
    from .cache import code_fingerprint

    key = f"codes-{code_fingerprint()}"
    table = cache.get(key)
    if not isinstance(table, dict):
        table = codes.all_codes()
        cache.put(key, table, ())
    codes.PRESET = table


def check_in_units(inputs, args, settings, common: dict) -> list:
    """:func:`glslx.checking.check_files` on ``inputs`` under the
    command line ``args``, unit by unit: from the cache when the command
    line asked for it, in ``args.jobs`` processes."""
    units = plan(inputs, link=common["link"], one_program=common["one_program"], config_for=common["config_for"],
                 single_prefix=CONVENTION_PREFIX)

    def check(unit_inputs, groups_out):
        from .checking import check_files  # imported only when something is checked

        return check_files(unit_inputs, settings.selection_for, groups_out=groups_out, **common)

    cache = _results_cache(args, settings)
    config_for, options_for = common["config_for"], common["options_for"]

    def fingerprint(path: str):
        return (repr(config_for(path)) if config_for is not None else None,
                repr(options_for(path)) if options_for is not None else None)

    run_key = None
    if cache is not None:
        from .cache import code_fingerprint

        run_key = (code_fingerprint(), os.path.abspath(os.curdir),
                   [getattr(args, name, None) for name in ("select", "extend_select", "ignore", "per_file_ignores",
                                                           "no_link", "program", "isolated", "config")],
                   None if args.config is None or args.isolated else repr(settings.config_for(args.config)))
    runner = UnitRunner(inputs, check, fingerprint, run_key, cache, config_for)
    jobs = getattr(args, "jobs", None) or default_jobs()
    results = runner.results(units, jobs)
    return assemble(inputs, units, results, CONVENTION_PREFIX)


_MAP_FUNCTION: Callable | None = None


def _call_mapped(item):
    return _MAP_FUNCTION(item)


def ordered_map(function: Callable, items: Sequence, jobs: int) -> list:
    """``[function(item) for item in items]``, in ``jobs`` forked processes
    when there are several items and ``fork`` is available (``function``
    need not be picklable; its results must be)."""
    items = list(items)
    if jobs <= 1 or len(items) <= 1 or not _can_fork():
        return [function(item) for item in items]
    import multiprocessing

    global _MAP_FUNCTION
    _MAP_FUNCTION = function
    try:
        with multiprocessing.get_context("fork").Pool(min(jobs, len(items))) as pool:
            return pool.map(_call_mapped, items, chunksize=1)
    finally:
        _MAP_FUNCTION = None
