"""``glslx shader-test FILE|DIR... --backend interp [--json] [-j N]``.

Runs piglit ``.shader_test`` files (a directory: every ``*.shader_test``
below it, sorted) and reports each as pass, fail or skip.  Exit status: one
file -> 0 pass, 1 fail, 77 skip (piglit's convention); several -> 1 if any
failed, 77 if every one was skipped (nothing was checked), else 0; 2 for a path that does not exist or holds no test, or a
file that is not a shader_test (empty, binary, not UTF-8, no ``[require]``
section, nothing to run: :func:`glslx.piglit.not_a_shader_test`) -- on
either back end, before anything runs.
``--backend gl`` translates each program first (the original never
reaches the driver) and renders it with moderngl on EGL.  A long run shows
its progress: each line of the text report starts ``[n/N]``, with
``--json`` a line on stderr every few seconds, and a summary line ends the
run.  numpy is imported only when a test runs, so the lint path never
loads it.
"""

from __future__ import annotations

import json
import sys
import time
from collections import Counter
from pathlib import Path

from ..piglit import not_a_shader_test

EXIT_PASS, EXIT_FAIL, EXIT_SKIP, EXIT_USAGE = 0, 1, 77, 2
#: Seconds between progress lines on stderr with ``--json``.
PROGRESS_EVERY_S = 5.0


def add_parser(subparsers) -> None:
    parser = subparsers.add_parser("shader-test", help="run piglit .shader_test files")
    parser.add_argument("files", nargs="+", metavar="FILE",
                        help=".shader_test files, or directories searched for them")
    parser.add_argument("--backend", choices=("interp", "gl"), default="interp",
                        help="interp: the numpy interpreter; gl: the translation on the GL driver (EGL)")
    parser.add_argument("--json", action="store_true", help="one JSON line per test")
    parser.add_argument("-j", "--jobs", type=int, default=None,
                        help="tests run in N processes (default: the number of CPUs); results in the order given")
    parser.add_argument("--float64", action="store_true", help="compute in double precision")
    from ..source_cli import add_arguments as add_source_arguments

    add_source_arguments(parser)
    parser.set_defaults(run=run)


def test_files(paths) -> tuple[list[Path], list[str]]:
    """The test files named by ``paths`` (directories searched recursively),
    and a problem line for each path that names none or names a file that
    is not a shader_test (:func:`glslx.piglit.not_a_shader_test`)."""
    files, problems = [], []
    for raw in paths:
        path = Path(raw)
        if path.is_dir():
            found = sorted(path.rglob("*.shader_test"))
            if not found:
                problems.append(f"{raw}: no .shader_test files in this directory")
        elif path.is_file():
            found = [path]
        else:
            problems.append(f"{raw}: no such file or directory")
            continue
        for file in found:
            try:
                problem = not_a_shader_test(file)
            except OSError as error:
                problem = error.strerror or str(error)
            if problem:
                problems.append(f"{file if path.is_dir() else raw}: {problem}")
            else:
                files.append(file)
    return files, problems


def _one(job):
    import numpy as np

    from .runner import run_shader_test

    path, float64, options = job
    outcome = run_shader_test(path, np.float64 if float64 else np.float32, options)
    return path, outcome.result, outcome.reason, outcome.seconds


def run(args, out=None, err=None) -> int:
    out = out or sys.stdout
    err = err or sys.stderr
    files, problems = test_files(args.files)
    for line in problems:
        err.write(f"error: {line}\n")
    if problems:
        err.write("  = help: name piglit .shader_test files (a [require] section, shaders, [test]) "
                  "or directories that hold them\n")
        return EXIT_USAGE
    from ..cli import UsageError
    from ..source_cli import options_for_args

    try:
        resolver = options_for_args(args)
        options = {f: resolver.for_path(str(f)) for f in files}
    except UsageError as error:
        err.write(f"glslx: error: {error}\n")
        return EXIT_USAGE
    if args.backend == "gl":
        from .gl_backend import outcome_row

        # spawned workers: no process inherits another's GL context; llvmpipe
        # already draws on every CPU, so one process unless -j says otherwise
        results = Outcomes(outcome_row, [(f, options[f]) for f in files], args.jobs or 1, start_method="spawn")
    else:
        from ..jobs import default_jobs

        results = Outcomes(_one, [(f, args.float64, options[f]) for f in files], args.jobs or default_jobs())
    with results as rows:
        kinds = report(rows, len(files), args.json, out, err)
    if len(kinds) == 1:
        return {"pass": EXIT_PASS, "skip": EXIT_SKIP}.get(kinds[0], EXIT_FAIL)
    if "fail" in kinds:
        return EXIT_FAIL
    # a run in which every test was skipped checked nothing: not a pass
    return EXIT_SKIP if kinds and all(kind == "skip" for kind in kinds) else EXIT_PASS


class Outcomes:
    """``worker(job)`` -- a ``(path, result, reason, seconds)`` row -- of
    each job, in order: in this process, or with ``workers`` > 1 in a pool
    of processes (``start_method``: the multiprocessing start method)."""

    def __init__(self, worker, jobs, workers: int, start_method: str | None = None):
        self.worker, self.jobs, self.workers, self.start_method = worker, list(jobs), workers, start_method
        self.pool = None

    def __enter__(self):
        if self.workers > 1 and len(self.jobs) > 1:
            from multiprocessing import get_context

            self.pool = get_context(self.start_method).Pool(self.workers)
            return self.pool.imap(self.worker, self.jobs)
        return map(self.worker, self.jobs)

    def __exit__(self, *exc):
        if self.pool is not None:
            self.pool.terminate()
            self.pool.join()
        return False


def report(results, total: int, as_json: bool, out, err) -> list[str]:
    """Write one line per test (text with ``[n/N]``, or JSON), progress on
    ``err`` with JSON, and a summary on ``err``; the results in order."""
    kinds: list[str] = []
    counts: Counter = Counter()
    start = last_progress = time.monotonic()
    width = len(str(total))
    for path, result, reason, seconds in results:
        kinds.append(result)
        counts[result] += 1
        n = len(kinds)
        if as_json:
            out.write(json.dumps({"test": str(path), "result": result, "reason": reason or None,
                                  "seconds": round(seconds, 4)}) + "\n")
            now = time.monotonic()
            if total > 1 and now - last_progress >= PROGRESS_EVERY_S:
                last_progress = now
                err.write(f"[{n}/{total}] {_counts(counts)}, {now - start:.0f} s\n")
                err.flush()
        else:
            prefix = f"[{n:>{width}}/{total}] " if total > 1 else ""
            out.write(f"{prefix}{result.upper():4} {path}" + (f"  ({reason})" if reason else "") + "\n")
        out.flush()
    if total > 1:
        err.write(f"{total} tests: {_counts(counts)} in {time.monotonic() - start:.1f} s\n")
        err.flush()
    return kinds


def _counts(counts: Counter) -> str:
    return ", ".join(f"{counts[k]} {k}" for k in ("pass", "fail", "skip") if counts[k] or k == "fail")
