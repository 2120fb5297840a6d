"""Frame time of the numpy interpreter against the GL back end.

One run renders two scenes with per-vertex (Gouraud) and per-fragment
(Phong) lighting: the original program on the interpreter, its translation
on the headless GL context (Mesa llvmpipe here; the vendor driver on a GPU
machine).

* the 512x512 sphere (:func:`glslx.verify.scene.sphere_scene`, 960
  triangles: fragment work) with ``corpus/lambert/lambert.*`` and
  ``corpus/lambert/phong.*``;
* the lecture's four objects of ``glslx bench`` at tessellation level 128
  (49,280 triangles, 256x256: per-triangle and per-vertex work) with the
  bench's ``gouraud`` and ``phong`` methods.

Each frame is clear + draw + read back.  The two back ends' frames are
interleaved (one interpreter frame, then a few GL frames, round after
round), so both see the same machine load; reported: the median wall time
and the median process CPU time (llvmpipe's threads included) per frame
and back end, and the ratios interpreter / GL.  The GL_RENDERER is printed
and recorded, so the results say which driver they come from.

    python benchmarks/render.py              # writes benchmarks/results/render.json
                                             # and the render section of RESULTS.md
    python benchmarks/render.py --device-note "1x H100"   # adds a note on the machine
    python benchmarks/render.py --no-write --profile 25   # and where an interpreter frame's time goes
    python benchmarks/render.py --scenes sphere           # one scene (sphere, bench49k)
    python benchmarks/render.py --from-json gpu/render.json --section render-gpu
        # a render.json written on another machine (the GPU batch) into its own section
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from parse import write_results_section  # noqa: E402

PROGRAMS = {"per-vertex (Gouraud)": "lambert", "per-fragment (Phong)": "phong"}
BENCH_METHODS = {"per-vertex (Gouraud)": "gouraud", "per-fragment (Phong)": "phong"}
BENCH_LEVEL = 128
SCENES = ("sphere", "bench49k")


def _timed(render) -> tuple[float, float]:
    """(wall, process CPU) seconds of one frame."""
    wall, cpu = time.perf_counter(), time.process_time()
    render()
    return time.perf_counter() - wall, time.process_time() - cpu


def _interleaved(interp, gl, interp_frames: int, gl_frames: int):
    """Frames of both back ends, interleaved: per round one interpreter frame
    and its share of the GL frames."""
    per_round = max(1, -(-gl_frames // interp_frames))
    a, b = [], []
    for _ in range(interp_frames):
        a.append(_timed(interp))
        for _ in range(per_round):
            b.append(_timed(gl))
    return a, b


def profile_frames(render, count: int, top: int) -> str:
    """cProfile of ``count`` frames: the ``top`` functions by own time."""
    import cProfile
    import io
    import pstats

    profiler = cProfile.Profile()
    profiler.enable()
    for _ in range(count):
        render()
    profiler.disable()
    out = io.StringIO()
    pstats.Stats(profiler, stream=out).sort_stats("tottime").print_stats(top)
    return out.getvalue()


def _sphere_pairs(size: int, ctx):
    """(label, program, triangles, interpreter frame, GL frame, release) of the sphere scene."""
    from glslx.verify.run import prepare_gl, prepare_interpreter
    from glslx.verify.scene import sphere_scene

    scene = sphere_scene(size, size)
    for label, stem in PROGRAMS.items():
        vs = (ROOT / "corpus/lambert" / f"{stem}.vert").read_text()
        fs = (ROOT / "corpus/lambert" / f"{stem}.frag").read_text()
        # Compiled once per back end; a frame is clear + draw + read back only.
        interp_program = prepare_interpreter(vs, fs)
        gl_program = prepare_gl(vs, fs, ctx)
        yield (label, f"corpus/lambert/{stem}.vert+frag", scene.objects[0].mesh.triangle_count,
               lambda p=interp_program: p.render(scene), lambda p=gl_program: p.render(scene), gl_program.release)


def _bench_pairs(size: int, ctx):
    """The same for the lecture scene of ``glslx bench`` at level 128."""
    import numpy as np

    from glslx.bench.methods import METHODS
    from glslx.bench.render import BenchRenderer, draw_list
    from glslx.bench.shapes import default_bench_scene
    from glslx.gl.renderer import GLRenderer
    from glslx.interp.renderer import InterpreterRenderer

    scene = default_bench_scene(size).at_level(BENCH_LEVEL)
    triangles = sum(obj.mesh.triangle_count for obj in scene.objects)
    for label, name in BENCH_METHODS.items():
        method = METHODS[name]
        draws = draw_list(scene, method)  # vertex arrays prepared once, as an application would
        # each back end's Renderer under the one bench driver, as `glslx bench` builds them
        interp = BenchRenderer(method, InterpreterRenderer(np.float32, levels=False))
        gl = BenchRenderer(method, GLRenderer(ctx), check=False)
        yield (label, f"bench method {name}", triangles, lambda r=interp, d=draws: r.frame(scene, d),
               lambda r=gl, d=draws: r.frame(scene, d), gl.close)


def measure(interp_frames: int, gl_frames: int, size: int, profile_top: int = 0, scenes=SCENES,
            bench_size: int = 256) -> dict:
    from glslx.gl.context import describe, renderer, shared_context
    from glslx.verify.compare import compare

    ctx = shared_context()
    rows = []
    sources = {"sphere": (f"sphere(32, 16), {size}x{size}", _sphere_pairs(size, ctx)),
               "bench49k": (f"glslx bench lecture scene, level {BENCH_LEVEL}, {bench_size}x{bench_size}",
                            _bench_pairs(bench_size, ctx))}
    for key in scenes:
        scene_name, pairs = sources[key]
        for label, program, triangles, interp_frame, gl_frame, release in pairs:
            try:
                original, translated = interp_frame(), gl_frame()  # warm-up frames
                interp, gl = _interleaved(interp_frame, gl_frame, interp_frames, gl_frames)
                if profile_top:  # after the timed frames, so the measurement is unchanged
                    print(f"-- {scene_name}, {label}: interpreter, {interp_frames} frames --")
                    print(profile_frames(interp_frame, interp_frames, profile_top))
            finally:
                release()
            (w_interp, c_interp), (w_gl, c_gl) = ([statistics.median(x) for x in zip(*t)] for t in (interp, gl))
            diff = compare(original, translated)
            rows.append({"scene": scene_name, "shading": label, "program": program, "triangles": triangles,
                         "interpreter_ms": round(w_interp * 1000, 2), "gl_ms": round(w_gl * 1000, 2),
                         "ratio": round(w_interp / w_gl, 1),
                         "interpreter_cpu_ms": round(c_interp * 1000, 2), "gl_cpu_ms": round(c_gl * 1000, 2),
                         "cpu_ratio": round(c_interp / c_gl, 1) if c_gl > 0 else None,
                         "interpreter_frames": len(interp), "gl_frames": len(gl),
                         "pixels_over_tolerance": diff.pixels_over})
    from glslx.interp.memory import retain_freed_memory

    try:
        load = os.getloadavg()[0]
    except OSError:
        load = None
    return {"scene": ", ".join(sources[k][0] for k in scenes), "renderer": renderer(ctx), "driver": describe(ctx),
            "keeps_freed_memory": retain_freed_memory(), "cpus": os.cpu_count(), "load_average": load,
            "python": platform.python_version(), "machine": platform.machine(), "rows": rows}


def markdown(result: dict, note: str | None) -> str:
    rows = result["rows"]
    lines = ["## Render: interpreter vs GL", "",
             f"GL_RENDERER: `{result['renderer']}`" + (f"; machine: {note}" if note else ""), "",
             f"Driver (renderer / vendor / GL version): `{result['driver']}`", "",
             "| scene | triangles | shading | interpreter frame (ms) | GL frame (ms) | interpreter / GL "
             "| CPU: interpreter / GL | pixels over verify's tolerance |",
             "|---|---:|---|---:|---:|---:|---:|---:|"]
    for row in rows:
        cpu = f"{row['cpu_ratio']}x" if row.get("cpu_ratio") else ""
        lines.append(f"| {row.get('scene', result['scene'])} | {row.get('triangles', '')} | {row['shading']} "
                     f"| {row['interpreter_ms']} | {row['gl_ms']} | {row['ratio']}x | {cpu} "
                     f"| {row.get('pixels_over_tolerance', '')} |")
    load = result.get("load_average")
    machine = (f" on {result['cpus']} CPUs (load average {load:.1f} at the end)" if result.get("cpus") and load
               is not None else "")
    lines += ["", "Frame = clear + draw + read back; median of "
              f"{rows[0]['interpreter_frames']} interpreter and {rows[0]['gl_frames']} GL frames per row, "
              + ("the two back ends' frames interleaved in one run" + machine + " (`python benchmarks/render.py`). "
                 "CPU = process CPU time per frame (llvmpipe's threads included). "
                 if "cpu_ratio" in rows[0] else "in one run (`python benchmarks/render.py`). ")
              + "The interpreter "
              + ("keeps freed memory between frames (glibc `mallopt`, `glslx/interp/memory.py`; "
                 "`GLSLX_KEEP_FREED_MEMORY=0` turns that off)." if result.get("keeps_freed_memory")
                 else "ran without keeping freed memory between frames."), ""]
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--interp-frames", type=int, default=5)
    parser.add_argument("--gl-frames", type=int, default=21)
    parser.add_argument("--size", type=int, default=512, help="the sphere scene's size (default 512)")
    parser.add_argument("--bench-size", type=int, default=256,
                        help="the level-128 bench scene's size (default 256, as glslx bench)")
    parser.add_argument("--scenes", default=",".join(SCENES), help=f"comma-separated: {', '.join(SCENES)}")
    parser.add_argument("--device-note", default=None, help="a note on the machine, recorded with the results")
    parser.add_argument("--no-write", action="store_true", help="print only")
    parser.add_argument("--profile", type=int, default=0, metavar="N",
                        help="also print the N functions taking the most time in the interpreter's frames "
                             "(cProfile, after the measurement)")
    parser.add_argument("--from-json", metavar="RENDER_JSON",
                        help="measure nothing: write this render.json (another machine's run) into RESULTS.md")
    parser.add_argument("--section", default="render", help="the RESULTS.md section written (default render)")
    args = parser.parse_args(argv)
    if args.from_json:
        result = json.loads(Path(args.from_json).read_text())
        write_results_section(args.section, markdown(result, result.get("device_note")))
        return 0
    scenes = tuple(s.strip() for s in args.scenes.split(",") if s.strip())
    unknown = [s for s in scenes if s not in SCENES]
    if unknown or not scenes:
        parser.error(f"--scenes: unknown {unknown[0] if unknown else args.scenes!r}; use {', '.join(SCENES)}")
    result = measure(args.interp_frames, args.gl_frames, args.size, args.profile, scenes, args.bench_size)
    result["device_note"] = args.device_note
    print(f"GL_RENDERER: {result['renderer']}")
    for row in result["rows"]:
        print(f"{row['scene'][:24]:24} {row['shading']:22} interpreter {row['interpreter_ms']:9.2f} ms   "
              f"GL {row['gl_ms']:8.2f} ms   ratio {row['ratio']}x   CPU ratio {row['cpu_ratio']}x")
    if not args.no_write:
        out = Path(__file__).parent / "results" / "render.json"
        out.parent.mkdir(exist_ok=True)
        out.write_text(json.dumps(result, indent=2) + "\n")
        write_results_section(args.section, markdown(result, args.device_note))
    return 0


if __name__ == "__main__":
    sys.exit(main())
