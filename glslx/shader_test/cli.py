"""``glslx shader-test FILE... --backend interp [--json] [-j N]``.

Runs piglit ``.shader_test`` files and reports each as pass, fail or skip.
Exit status: one file -> 0 pass, 1 fail, 77 skip (piglit's convention);
several -> 1 if any failed, else 0.  ``--backend gl`` translates each
program first (the original never reaches the driver) and renders it with
moderngl on EGL.  numpy is imported only when a test runs, so the lint path
never loads it.
"""

from __future__ import annotations

import json
import sys

EXIT_PASS, EXIT_FAIL, EXIT_SKIP, EXIT_USAGE = 0, 1, 77, 2


def add_parser(subparsers) -> None:
    parser = subparsers.add_parser("shader-test", help="run piglit .shader_test files")
    parser.add_argument("files", nargs="+", metavar="FILE", help=".shader_test files")
    parser.add_argument("--backend", choices=("interp", "gl"), default="interp",
                        help="interp: the numpy interpreter; gl: the translation on the GL driver (EGL)")
    parser.add_argument("--json", action="store_true", help="one JSON line per test")
    parser.add_argument("-j", "--jobs", type=int, default=1, help="tests run in parallel")
    parser.add_argument("--float64", action="store_true", help="compute in double precision")
    parser.set_defaults(run=run)


def _one(job):
    import numpy as np

    from .runner import run_shader_test

    path, float64 = job
    outcome = run_shader_test(path, np.float64 if float64 else np.float32)
    return path, outcome.result, outcome.reason, outcome.seconds


def run(args, out=None) -> int:
    out = out or sys.stdout
    if args.backend == "gl":
        from ..gl.shader_test_backend import run_cli

        return run_cli(args, out)
    jobs = [(f, args.float64) for f in args.files]
    if args.jobs > 1 and len(jobs) > 1:
        from multiprocessing import Pool

        with Pool(args.jobs) as pool:
            results = pool.imap(_one, jobs)
            results = list(_report(results, args.json, out))
    else:
        results = list(_report(map(_one, jobs), args.json, out))
    kinds = [r for _, r, _, _ in results]
    if len(kinds) == 1:
        return {"pass": EXIT_PASS, "skip": EXIT_SKIP}.get(kinds[0], EXIT_FAIL)
    return EXIT_FAIL if "fail" in kinds else EXIT_PASS


def _report(results, as_json: bool, out):
    for path, result, reason, seconds in results:
        if as_json:
            out.write(json.dumps({"test": str(path), "result": result, "reason": reason or None,
                                  "seconds": round(seconds, 4)}) + "\n")
        else:
            out.write(f"{result.upper():4} {path}" + (f"  ({reason})" if reason else "") + "\n")
        out.flush()
        yield path, result, reason, seconds
