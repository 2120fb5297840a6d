"""The benchmark: every method x tessellation level x back end, timed and
measured against the exact image.

Time per frame: the median of the timed frames after one untimed first
frame (which compiles nothing -- programs are built beforehand -- but
warms caches and the driver).  The interpreter takes seconds per frame at
the finest levels, so it gets up to :data:`INTERP_FRAMES` timed frames
and stops after :data:`INTERP_BUDGET_S` seconds of them (at least one);
GL gets :data:`GL_FRAMES`.  Error: :mod:`.metrics` of the first frame
against :func:`~glslx.bench.reference.render_reference` of the method's
lighting model.

Results: ``bench.csv`` (one row per configuration), ``bench.json`` (rows,
Pareto front, tolerance answer, the machine), ``bench.png`` (error against
time, log-log) and ``error-maps.png`` (:mod:`.charts`).
"""

from __future__ import annotations

import csv
import json
import platform
import statistics
import time
from pathlib import Path

from ..records import field, record
from .methods import METHODS
from .metrics import METRICS, cheapest_under, error_metrics, pareto_front
from .reference import render_reference
from .render import BACKENDS, backend_series, draw_list, make_renderer
from .shapes import DEFAULT_LEVELS, BenchScene

INTERP_FRAMES = 3
INTERP_BUDGET_S = 1.0
GL_FRAMES = 7


@record
class BenchOptions:
    methods: tuple = tuple(METHODS)
    levels: tuple = DEFAULT_LEVELS
    backends: tuple = BACKENDS
    metric: str = "mean_abs"
    tolerance: float | None = None
    error_map_level: int | None = None  # default: the second level


@record
class BenchResult:
    rows: list
    front: list  # indices into rows
    tolerance: dict | None
    scene: str
    size: tuple
    metric: str
    seconds: float
    renderers: dict = field(default_factory=dict)
    images: dict = field(default_factory=dict)  # (method, level, series) -> RGBA8, for the error maps
    references: dict = field(default_factory=dict)  # method -> Reference

    def as_dict(self) -> dict:
        return {"scene": self.scene, "size": list(self.size), "metric": self.metric,
                "seconds": round(self.seconds, 3), "renderers": self.renderers,
                "machine": {"python": platform.python_version(), "platform": platform.platform(),
                            "processor": platform.processor() or platform.machine()},
                "rows": self.rows, "pareto_front": [self.rows[i]["config"] for i in self.front],
                "tolerance": _tolerance_dict(self.tolerance)}


def _tolerance_dict(answer):
    if answer is None:
        return None
    return {"metric": answer["metric"], "tolerance": answer["tolerance"], "config": answer["row"]["config"],
            "frame_ms": answer["row"]["frame_ms"], "error": answer["row"]["errors"][answer["metric"]],
            "finest": answer["finest"]["config"], "finest_frame_ms": answer["finest"]["frame_ms"],
            "saving": round(answer["saving"], 3)}


def _time_frames(renderer, scene, draws, backend: str):
    first = renderer.frame(scene, draws)
    times = []
    limit = GL_FRAMES if backend == "gl" else INTERP_FRAMES
    spent = 0.0
    while len(times) < limit:
        start = time.perf_counter()
        renderer.frame(scene, draws)
        times.append(time.perf_counter() - start)
        spent += times[-1]
        if backend != "gl" and spent > INTERP_BUDGET_S:
            break
    return first, times


def run_bench(scene: BenchScene, options: BenchOptions = BenchOptions(), progress=None) -> BenchResult:
    start = time.perf_counter()
    say = progress or (lambda text: None)
    references = {}
    for name in options.methods:
        model = METHODS[name].model
        if model not in references:
            say(f"reference ({'Blinn-Phong' if model.specular else 'Lambert'}), {scene.width}x{scene.height}")
            references[model] = render_reference(scene, model)
    map_level = options.error_map_level or (options.levels[1] if len(options.levels) > 1 else options.levels[0])
    rows, images, renderers = [], {}, {}
    scenes = {level: scene.at_level(level) for level in options.levels}
    for backend in options.backends:
        for name in options.methods:
            method = METHODS[name]
            renderer = make_renderer(method, backend)
            series = backend_series(backend, renderer.renderer)
            renderers[series] = renderer.renderer
            try:
                for level in options.levels:
                    vscene = scenes[level]
                    draws = draw_list(vscene, method)
                    image, times = _time_frames(renderer, vscene, draws, backend)
                    errors = error_metrics(references[method.model], image, vscene.background)
                    frame = statistics.median(times)
                    triangles = sum(obj.mesh.triangle_count for obj in vscene.objects)
                    row = {"config": f"{name}/{level}/{series}", "method": name, "level": level,
                           "backend": series, "triangles": triangles, "frame_s": frame,
                           "frame_ms": round(frame * 1000, 3), "frames": len(times),
                           "errors": {k: round(v, 6) if v != float("inf") else v
                                      for k, v in errors.as_dict().items()}}
                    rows.append(row)
                    if level == map_level:
                        images[(name, level, series)] = image
                    say(f"{series:12s} {name:12s} level {level:3d}: {row['frame_ms']:9.2f} ms/frame, "
                        f"mean |err| {errors.mean_abs * 255:6.2f}/255, PSNR {errors.psnr:5.1f} dB")
            finally:
                renderer.close()
    front = mark_pareto_front(rows, options.metric)
    answer = cheapest_under(rows, options.tolerance, options.metric) if options.tolerance is not None else None
    return BenchResult(rows, front, answer, scene.name, (scene.width, scene.height), options.metric,
                       time.perf_counter() - start, renderers, images, references)


def _metric_value(row, metric):
    v = row["errors"][metric]
    return -v if metric == "psnr" else v


def mark_pareto_front(rows: list, metric: str) -> list:
    """Indices of the rows on the Pareto front of frame time against
    ``metric`` (lower is better; PSNR is negated); sets each row's ``pareto``."""
    front = pareto_front([(r["frame_s"], _metric_value(r, metric)) for r in rows])
    for i, r in enumerate(rows):
        r["pareto"] = i in front
    return front


CSV_COLUMNS = ("method", "level", "backend", "triangles", "frame_ms", "frames") + METRICS + ("pareto",)


def write_outputs(result: BenchResult, out_dir, scene: BenchScene) -> dict:
    """bench.csv, bench.json, bench.png and error-maps.png under ``out_dir``."""
    from .charts import error_map_chart, error_time_chart

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = {"csv": out / "bench.csv", "json": out / "bench.json", "chart": out / "bench.png",
             "error_maps": out / "error-maps.png"}
    with open(paths["csv"], "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(CSV_COLUMNS)
        for r in result.rows:
            writer.writerow([r["method"], r["level"], r["backend"], r["triangles"], r["frame_ms"], r["frames"]]
                            + [r["errors"][m] for m in METRICS] + [int(r["pareto"])])
    paths["json"].write_text(json.dumps(result.as_dict(), indent=2) + "\n")
    error_time_chart(result, paths["chart"])
    error_map_chart(result, paths["error_maps"])
    return paths


def summary_lines(result: BenchResult) -> list[str]:
    lines = [f"{len(result.rows)} configurations in {result.seconds:.1f} s; metric {result.metric}"]
    lines.append("Pareto front (time -> error): " + ", ".join(
        f"{result.rows[i]['config']} ({result.rows[i]['frame_ms']:.1f} ms, "
        f"{result.rows[i]['errors'][result.metric]:.4g})" for i in result.front))
    t = result.tolerance
    if t is not None:
        r = t["row"]
        lines.append(f"cheapest under {t['metric']} < {t['tolerance']:g}: {r['config']} ({r['frame_ms']:.2f} ms, "
                     f"{t['metric']} {r['errors'][t['metric']]:.4g}); {t['saving']:.2f}x faster than "
                     f"{t['finest']['config']} ({t['finest']['frame_ms']:.2f} ms)")
    return lines
