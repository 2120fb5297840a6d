"""``glslx bench [--scene FILE] [--tolerance E] [--metric M] [--backend interp32,interp64,gl] [--out DIR] [--size N] [--quick]``.

Renders the four shading methods (:mod:`glslx.bench.methods`) over the
scene (the lecture's square, sphere, torus and teapot unless ``--scene``
names a TOML file of built-in shapes) at each tessellation level on each
back end, measures time per frame and the error against the exact image,
and writes ``bench.csv``, ``bench.json``, ``bench.png`` (error against
time, log-log, with the Pareto front) and ``error-maps.png`` into
``--out`` (default ``bench-out``).  ``--tolerance E`` prints the cheapest
configuration whose ``--metric`` (default ``mean_abs``, mean absolute
error in 0..1 units) is under E, and its saving against the finest
tessellation of the same method and back end.

Exit status: 0 done, 1 no configuration meets ``--tolerance``, 2 usage,
scene or back-end error.  Progress lines go to stderr.
"""

from __future__ import annotations

import sys

EXIT_OK, EXIT_NONE_UNDER, EXIT_USAGE = 0, 1, 2


def add_parser(subparsers) -> None:
    parser = subparsers.add_parser("bench", help="speed against accuracy of flat, Gouraud, Phong and Blinn-Phong shading")
    parser.add_argument("--scene", metavar="FILE", help="scene TOML of built-in shapes (default: the lecture's four objects)")
    parser.add_argument("--tolerance", metavar="E", type=float,
                        help="find the cheapest configuration whose error metric is under E (0..1 units)")
    parser.add_argument("--metric", default="mean_abs", choices=("mean_abs", "max_abs", "psnr", "share_over"),
                        help="error metric for --tolerance and the Pareto front (default mean_abs; psnr: over E dB)")
    parser.add_argument("--backend", default="interp32,interp64,gl", metavar="LIST",
                        help="comma-separated back ends: interp32, interp64, gl (default: all three)")
    parser.add_argument("--methods", default=None, metavar="LIST",
                        help="comma-separated methods (default: flat,gouraud,phong,blinn-phong)")
    parser.add_argument("--levels", default=None, metavar="LIST", help="tessellation levels (default 16,32,64,128)")
    parser.add_argument("--out", metavar="DIR", default="bench-out", help="where the results go (default bench-out)")
    parser.add_argument("--size", metavar="N", type=int, default=None, help="image size N x N (default 256)")
    parser.add_argument("--quick", action="store_true", help="two levels (16, 64) and 128x128: a smoke run")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")
    parser.set_defaults(run=run)


def _list(text: str) -> tuple:
    return tuple(item.strip() for item in text.split(",") if item.strip())


def run(args, out=None) -> int:
    out = out or sys.stdout
    from ..verify.scene import SceneError
    from .methods import METHODS
    from .render import BACKENDS
    from .run import BenchOptions, run_bench, summary_lines, write_outputs
    from .shapes import DEFAULT_LEVELS, QUICK_LEVELS, default_bench_scene, load_bench_scene

    def fail(message: str) -> int:
        print(f"glslx bench: error: {message}", file=sys.stderr)
        return EXIT_USAGE

    backends = _list(args.backend)
    unknown = [b for b in backends if b not in BACKENDS]
    if not backends or unknown:
        return fail(f"unknown back end {unknown[0] if unknown else args.backend!r}; use {', '.join(BACKENDS)}")
    methods = _list(args.methods) if args.methods else tuple(METHODS)
    unknown = [m for m in methods if m not in METHODS]
    if not methods or unknown:
        return fail(f"unknown method {unknown[0] if unknown else args.methods!r}; use {', '.join(METHODS)}")
    try:
        levels = tuple(int(v) for v in _list(args.levels)) if args.levels else (
            QUICK_LEVELS if args.quick else DEFAULT_LEVELS)
    except ValueError:
        return fail(f"--levels {args.levels!r}: write whole numbers, e.g. 16,32,64")
    if not levels or min(levels) < 3:
        return fail("--levels must be whole numbers of at least 3")
    size = args.size or (128 if args.quick else 256)
    if not 8 <= size <= 4096:
        return fail(f"--size {size}: use 8..4096 pixels")
    if args.tolerance is not None and args.tolerance <= 0 and args.metric != "psnr":
        return fail("--tolerance must be positive")
    try:
        scene = load_bench_scene(args.scene) if args.scene else default_bench_scene(size)
    except SceneError as error:
        return fail(str(error))
    if args.scene or args.size:
        scene = scene.resized(size, size) if args.size or not args.scene else scene

    def progress(text: str) -> None:
        if not args.quiet:
            print(f"glslx bench: {text}", file=sys.stderr, flush=True)

    options = BenchOptions(methods=methods, levels=levels, backends=backends, metric=args.metric,
                           tolerance=args.tolerance)
    try:
        result = run_bench(scene, options, progress)
    except Exception as error:  # a back end that cannot start (no EGL), a program it rejects
        return fail(f"{type(error).__name__}: {error}")
    paths = write_outputs(result, args.out, scene)
    for line in summary_lines(result):
        print(line, file=out)
    for _kind, path in paths.items():
        print(f"wrote {path}", file=out)
    if args.tolerance is not None and result.tolerance is None:
        print(f"no configuration has {args.metric} under {args.tolerance:g}", file=out)
        return EXIT_NONE_UNDER
    return EXIT_OK
