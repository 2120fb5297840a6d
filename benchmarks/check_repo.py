"""``glslx check`` as users run it, against glslangValidator on the same files.

Two corpora, each written out as a directory of shader files:

* **piglit**: every shader of piglit's ``glsl-1.10`` trees (compiler tests
  and the shader sections of the ``.shader_test`` files; 12 lines a file on
  average, where process start-up weighs);
* **real-world-style**: the large programs of ``corpus/large`` (two
  fixed-function emulations with eight lights, one of them the whole
  OpenGL 2.1 vertex and fragment pipeline; a forward renderer with a light
  array of structs; a skinned character with linear and dual-quaternion
  skinning, parallax and PCF shadows; a Gerstner-wave ocean in GLSL ES 1.00;
  a procedural-materials noise library; terrain; a post-processing chain:
  20-532 lines a file, 3.7k lines in all) laid out as a repository of
  ``COPIES`` directories, one copy of every program in each (each copy's text
  differs by its first comment line, so no result can be shared between
  copies).  ``COPIES`` keeps that repository at about 75k lines, the size of
  the shipped-project corpus of issue 14, so one run stays a few minutes.

Both tools run as whole processes, paired in one run (glslx, then
glslangValidator, ``REPEATS`` times):

* glslx cold: one ``python -m glslx check --no-cache -j 1 FILE...`` process,
  rules and linking on (files with one stem form a program), the default
  output format, written to a pipe;
* glslx warm: the same command with the results cache (``.glslx_cache`` in the
  corpus directory, filled by one run before the measured ones) and the
  default ``-j``: a re-run with nothing changed;
* glslangValidator: one process per batch of ``BATCH`` files (its fastest
  use), each file compiled on its own.

glslx runs with its byte code compiled (as a wheel install leaves it; the
environment's ``PYTHONDONTWRITEBYTECODE`` is dropped).  ``--modes
pure,mypyc`` measures glslx twice in the same paired runs: ``pure`` with
every module from its source (:func:`glslx.native.use_sources`, where the
build is present), ``mypyc`` with the modules of ``scripts/build-mypyc``
compiled (refused when the build is absent); the two modes' outputs are
checked byte-identical, and each mode has its own rows.  Reported: the median
and the spread (min-max) of CPU time (user + system of the child processes,
workers included) and wall time, the ratios, and, from a separate
in-process run over the same files, lines/s of each phase (preprocess,
parse, analysis, link, each lint rule) and the share of each.

    .venv/bin/python benchmarks/check_repo.py   # writes benchmarks/results/check_repo.json
                                                # and the check_repo section of RESULTS.md
"""

from __future__ import annotations

import json
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from parse import collect as collect_piglit  # noqa: E402
from parse import write_results_section  # noqa: E402

LARGE = ROOT / "corpus" / "large"
#: 20 copies of corpus/large's 3.7k lines: a repository of about 75k lines.
COPIES = 20
BATCH = 200
REPEATS = 5


def collect_large(workdir: Path) -> list[Path]:
    """``COPIES`` directories, each holding every program of ``corpus/large``."""
    files = []
    sources = sorted(p for p in LARGE.iterdir() if p.suffix in (".vert", ".frag"))
    for copy in range(COPIES):
        directory = workdir / f"module{copy:03d}"
        directory.mkdir(parents=True)
        for source in sources:
            path = directory / source.name
            path.write_text(f"// module {copy}\n" + source.read_text())
            files.append(path)
    return files


def count_lines(files: list[Path]) -> int:
    return sum(p.read_bytes().count(b"\n") + 1 for p in files)


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


#: The children's environment: byte code written and read, as for an installed package.
ENV = {key: value for key, value in os.environ.items() if key not in ("PYTHONDONTWRITEBYTECODE", "GLSLX_NO_CACHE",
                                                                    "GLSLX_CACHE_DIR")}


def _timed(commands: list[list[str]], cwd: Path) -> tuple[float, float, list[int]]:
    """Wall and CPU seconds of running ``commands`` one after the other."""
    cpu0, wall0 = _children_cpu(), time.perf_counter()
    codes = [subprocess.run(c, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=ENV,
                            check=False).returncode for c in commands]
    return time.perf_counter() - wall0, _children_cpu() - cpu0, codes


MODES = ("pure", "mypyc")
#: ``python -m glslx`` with every module of the mypyc build loaded from its source.
_PURE_MAIN = ("import runpy, glslx.native; glslx.native.use_sources(); "
              "runpy.run_module('glslx', run_name='__main__', alter_sys=True)")


def _build_present() -> bool:
    from glslx.native import MODULES

    code = "from glslx.native import compiled_modules; print(len(compiled_modules()))"
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    count = int(run.stdout)
    if count not in (0, len(MODULES)):
        raise SystemExit(f"the mypyc build is incomplete ({count} of {len(MODULES)} modules): "
                         "run scripts/build-mypyc again, or scripts/build-mypyc --clean")
    return count == len(MODULES)


def python_prefix(mode: str) -> list[str]:
    """The interpreter command line that runs glslx in ``mode``."""
    if mode == "mypyc":
        return [sys.executable, "-m", "glslx"]
    return [sys.executable, "-c", _PURE_MAIN] if BUILD_PRESENT else [sys.executable, "-m", "glslx"]


BUILD_PRESENT = False


def glslx_command(files: list[Path], workdir: Path, *options: str, mode: str = "pure") -> list[list[str]]:
    return [[*python_prefix(mode), "check", *options, *(str(p.relative_to(workdir)) for p in files)]]


def _output(command: list[str], cwd: Path) -> tuple[int, bytes, bytes]:
    run = subprocess.run(command, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=ENV, check=False)
    return run.returncode, run.stdout, run.stderr


def glslang_commands(files: list[Path], workdir: Path) -> list[list[str]]:
    names = [str(p.relative_to(workdir)) for p in files]
    return [["glslangValidator", *names[i : i + BATCH]] for i in range(0, len(names), BATCH)]


def _key(mode: str, name: str) -> str:
    """Result keys: the pure mode's as they always were, the other modes' prefixed."""
    return name if mode == "pure" else f"{mode}_{name}"


def paired(files: list[Path], workdir: Path, modes: tuple[str, ...] = ("pure",)) -> dict:
    """``REPEATS`` paired whole-process runs of glslx cold, glslx warm (in
    each of ``modes``) and glslangValidator over ``files``."""
    env_ok = {0, 1}
    runs = defaultdict(list)
    commands = []
    reference = None
    for mode in modes:
        cold = glslx_command(files, workdir, "--no-cache", "-j", "1", mode=mode)
        warm = glslx_command(files, workdir, mode=mode)
        _timed(cold, workdir)  # byte code and the file cache warm, as after a first run
        first = _output(warm[0], workdir)  # fills the results cache
        if first != _output(cold[0], workdir) or first != _output(warm[0], workdir):
            raise SystemExit(f"glslx check ({mode}): the warm run's output differs from the cold run's")
        if reference is not None and first != reference:
            raise SystemExit(f"glslx check: the {mode} mode's output differs from the {modes[0]} mode's")
        reference = first
        commands += [(_key(mode, "glslx"), cold), (_key(mode, "glslx_warm"), warm)]
    theirs = glslang_commands(files, workdir)
    for _ in range(REPEATS):
        for name, command in commands:
            wall, cpu, codes = _timed(command, workdir)
            if not set(codes) <= env_ok:
                raise SystemExit(f"glslx check exited {codes}: the benchmark measures a failed run")
            runs[f"{name}_wall"].append(wall)
            runs[f"{name}_cpu"].append(cpu)
        wall, cpu, _ = _timed(theirs, workdir)
        runs["glslang_wall"].append(wall)
        runs["glslang_cpu"].append(cpu)
    result: dict = {"modes": list(modes)}
    for key, values in runs.items():
        result[key] = {"median": round(statistics.median(values), 4), "min": round(min(values), 4),
                       "max": round(max(values), 4)}
    for mode in modes:
        for name in ("glslx", "glslx_warm"):
            prefix = _key(mode, "" if name == "glslx" else "warm_")
            cpu, wall = result[_key(mode, f"{name}_cpu")], result[_key(mode, f"{name}_wall")]
            result[f"{prefix}cpu_ratio"] = round(cpu["median"] / result["glslang_cpu"]["median"], 2)
            result[f"{prefix}wall_ratio"] = round(wall["median"] / result["glslang_wall"]["median"], 2)
    result["warm_output_identical"] = True
    result["modes_output_identical"] = len(modes) > 1
    return result


def phases(files: list[Path]) -> dict[str, float]:
    """Seconds spent in each phase of ``glslx check`` over ``files``, in this
    process, with the calls the command makes in its order: the front end
    per file, the linker per program, then the rules of the default
    selection on each file without errors, given the programs it is linked
    in (a fragment shader's rules read what the vertex shader wrote)."""
    from glslx.diagnostics import Severity  # noqa: F401  (the check path's imports, loaded before timing)
    from glslx.frontend import (
        FrontEnd,  # noqa: I001
        collection_paused,
        front_end_bytes,
    )
    from glslx.link import link
    from glslx.link.grouping import group_files
    from glslx.program import Program
    from glslx.rules.context import RuleContext
    from glslx.rules.registry import all_rules
    from glslx.rules.selection import OPT_IN
    from glslx.semantic import analyze
    from glslx.source import SourceFile
    from glslx.stages import stage_from_filename
    from glslx.syntax.parser import parse
    from glslx.syntax.preprocess import preprocess

    front_end_bytes(str(files[0]), files[0].read_bytes())  # tables built once, as in the command
    seconds: dict[str, float] = defaultdict(float)
    fronts = {}
    rules = [rule for rule in all_rules() if rule.code not in OPT_IN]  # the default selection
    clock = time.process_time  # CPU time: the machine is shared, wall time of a phase is noise
    for path in files:
        stage = stage_from_filename(path.name)
        source = SourceFile.from_bytes(str(path), path.read_bytes())
        front = FrontEnd(source, stage)
        with collection_paused():  # as run_front_end runs the three steps
            t0 = clock()
            pp = preprocess(source, stage=stage)
            t1 = clock()
            parsed = parse(pp)
            t2 = clock()
            seconds["preprocess"] += t1 - t0
            seconds["parse"] += t2 - t1
            front.preprocessed, front.unit = pp, parsed.unit
            front.diagnostics.extend(pp.diagnostics + parsed.diagnostics)
            if parsed.unit is not None and not front.has_errors:
                t0 = clock()
                front.analysis = analyze(parsed.unit, stage or "fragment", pp.version, source,
                                         extensions=pp.extensions)
                seconds["analysis"] += clock() - t0
                front.diagnostics.extend(front.analysis.diagnostics)
        fronts[str(path)] = front
    programs_with: dict[int, list] = {}
    t0 = clock()
    for group in group_files([(p, fronts[p].stage) for p in fronts]):
        program = Program([fronts[p] for p in group.given], name=group.name)
        link(program)
        for shader in program.shaders:
            programs_with.setdefault(id(shader), []).append(program)
    seconds["link"] += clock() - t0
    for front in fronts.values():
        if front.analysis is None or front.has_errors:
            continue
        context = RuleContext(source=front.source, stage=front.stage, version=front.version, unit=front.unit,
                              analysis=front.analysis, programs=tuple(programs_with.get(id(front), ())))
        for rule in rules:
            context.rule = rule
            t0 = clock()
            rule.check(context)
            seconds[f"rule {rule.code}"] += clock() - t0
    return dict(seconds)


def phase_table(seconds: dict[str, float], lines: int) -> dict:
    total = sum(seconds.values())
    rules = sum(v for k, v in seconds.items() if k.startswith("rule "))
    table = {name: {"seconds": round(value, 4), "lines_per_s": round(lines / value) if value else None,
                    "share": round(value / total, 4)}
             for name, value in seconds.items()}
    return {"phases": table, "total_seconds": round(total, 4), "rules_share": round(rules / total, 4)}


def phases_in(mode: str, files: list[Path], workdir: Path) -> dict[str, float]:
    """:func:`phases` in a new process running glslx in ``mode``."""
    listing = workdir.parent / f"{workdir.name}-files.txt"
    listing.write_text("\n".join(str(p) for p in files))
    script = [str(Path(__file__).resolve()), "--phases-of", str(listing), "--repeats", str(REPEATS)]
    if mode == "pure" and BUILD_PRESENT:
        code = ("import runpy, sys, glslx.native; glslx.native.use_sources(); sys.argv = sys.argv[1:]; "
                "runpy.run_path(sys.argv[0], run_name='__main__')")
        command = [sys.executable, "-c", code, *script]
    else:
        command = [sys.executable, *script]
    run = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, env=ENV, check=False)
    if run.returncode:
        raise SystemExit(f"the phases of {mode} failed:\n{run.stderr[-2000:]}")
    measured = json.loads(run.stdout)
    from glslx.native import MODULES

    if len(measured["compiled"]) != (len(MODULES) if mode == "mypyc" else 0):
        raise SystemExit(f"the {mode} phases ran with compiled modules {measured['compiled']}")
    return measured["seconds"]


def measure(name: str, files: list[Path], workdir: Path, modes: tuple[str, ...] = ("pure",)) -> dict:
    lines = count_lines(files)
    print(f"{name}: {len(files)} files, {lines:,} lines", file=sys.stderr)
    result = {"files": len(files), "lines": lines, "lines_per_file": round(lines / len(files), 1)}
    result.update(paired(files, workdir, modes))
    for mode in modes:
        table = phase_table(phases_in(mode, files, workdir), lines)
        if mode == "pure":
            result.update(table)
        else:
            result[f"{mode}_phases"] = table
    return result


def main() -> None:
    global REPEATS
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=REPEATS, help="paired runs of each tool (default %(default)s)")
    parser.add_argument("--corpus", choices=("all", "real-world-style", "piglit"), default="all",
                        help="measure one corpus only (default: both)")
    parser.add_argument("--modes", default="pure",
                        help="comma-separated glslx modes measured in the same runs: pure (every module from "
                             "source), mypyc (the build of scripts/build-mypyc); default %(default)s")
    parser.add_argument("--phases-of", type=Path, help=argparse.SUPPRESS)  # the child of phases_in
    options = parser.parse_args()
    if options.phases_of is not None:
        from glslx.native import compiled_modules

        # Each phase's least time over the passes: on a shared machine one
        # pass's phase times are noisy (other processes, not this one).
        files = [Path(p) for p in options.phases_of.read_text().split("\n")]
        passes = [phases(files) for _ in range(max(1, options.repeats))]
        seconds = {name: min(p[name] for p in passes) for name in passes[0]}
        print(json.dumps({"seconds": seconds, "compiled": compiled_modules()}))
        return
    REPEATS = options.repeats
    modes = tuple(dict.fromkeys(m.strip() for m in options.modes.split(",") if m.strip()))
    unknown = [m for m in modes if m not in MODES]
    if unknown or not modes:
        parser.error(f"--modes: unknown mode {unknown[0] if unknown else '(none)'} (choose from {', '.join(MODES)})")
    global BUILD_PRESENT
    BUILD_PRESENT = _build_present()
    if "mypyc" in modes and not BUILD_PRESENT:
        parser.error("--modes mypyc: the compiled modules are absent (run scripts/build-mypyc first)")
    import compileall

    compileall.compile_dir(str(ROOT / "glslx"), quiet=1)  # byte code, as a wheel install compiles it
    if shutil.which("glslangValidator") is None:
        raise SystemExit("glslangValidator is not installed (Debian package glslang-tools)")
    out = Path(__file__).parent / "results"
    previous = out / "check_repo.json"
    # One corpus at a time (--corpus) keeps the other's last figures.
    results = json.loads(previous.read_text()) if options.corpus != "all" and previous.exists() else {}
    results["load_start"] = round(os.getloadavg()[0], 1)
    with tempfile.TemporaryDirectory() as tmp:
        for name, collect in (("real-world-style", collect_large), ("piglit", collect_piglit)):
            if options.corpus not in ("all", name):
                continue
            workdir = Path(tmp) / name
            workdir.mkdir()
            results[name] = measure(name, collect(workdir), workdir, modes)
    results["modes"] = list(modes)
    results["python"] = platform.python_version()
    results["cpus"] = os.cpu_count()
    results["load"] = round(os.getloadavg()[0], 1)
    out.mkdir(exist_ok=True)
    (out / "check_repo.json").write_text(json.dumps(results, indent=2) + "\n")
    write_results_section("check_repo", render_markdown(results))
    print(json.dumps(results, indent=2))


def _spread(entry: dict) -> str:
    return f"{entry['median']:.3f} ({entry['min']:.3f}-{entry['max']:.3f})"


def _mode_entry(r: dict, mode: str) -> dict:
    """The figures of one mode in the shape of the pure mode's keys."""
    if mode == "pure":
        return r
    keys = ("glslx_cpu", "glslx_warm_cpu", "cpu_ratio", "warm_cpu_ratio", "wall_ratio", "warm_wall_ratio")
    entry = {key: r[_key(mode, key)] for key in keys}
    entry.update(r[f"{mode}_phases"])
    return entry


#: The issue's goal for the cold check of the real-world-style corpus.
GOAL_RATIO = 3.0


def render_markdown(results: dict) -> str:
    modes = results.get("modes", ["pure"])
    shown_modes = ",".join(modes)
    text = [
        "## `glslx check` on a repository of shaders (`benchmarks/check_repo.py`)\n\n",
        "Whole processes, paired in one run, median (min-max) of "
        f"{REPEATS}: cold = `python -m glslx check --no-cache -j 1 FILE...` (one process, rules and linking on, "
        "default output); warm = `python -m glslx check FILE...` again with its results cache filled and "
        "nothing changed (output checked byte-identical to the cold run's); "
        f"against `glslangValidator` in batches of {BATCH} files on the same files. "
        f"real-world-style = `corpus/large` laid out as {COPIES} directories of its programs; "
        "piglit = every shader of the glsl-1.10 trees. "
        "Mode pure = every glslx module from its Python source; mypyc = the modules of `scripts/build-mypyc` "
        "compiled (the two modes' outputs checked byte-identical in the run).\n\n",
        "| corpus | mode | files | lines | lines/file | glslx cold CPU s | glslx warm CPU s | glslang CPU s "
        "| cold CPU ratio | warm CPU ratio | cold wall ratio | warm wall ratio | rules' share |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    ]
    corpora = [name for name in ("real-world-style", "piglit") if name in results]
    for name in corpora:
        r = results[name]
        for mode in r.get("modes", ["pure"]):
            m = _mode_entry(r, mode)
            text.append(
                f"| {name} | {mode} | {r['files']} | {r['lines']:,} | {r['lines_per_file']} | {_spread(m['glslx_cpu'])} "
                f"| {_spread(m['glslx_warm_cpu'])} | {_spread(r['glslang_cpu'])} | **{m['cpu_ratio']}x** "
                f"| **{m['warm_cpu_ratio']}x** | {m['wall_ratio']}x | {m['warm_wall_ratio']}x "
                f"| {100 * m['rules_share']:.0f} % |\n")
    if "real-world-style" in results:
        r = results["real-world-style"]
        verdicts = []
        for mode in r.get("modes", ["pure"]):
            ratio = _mode_entry(r, mode)["cpu_ratio"]
            verdicts.append(f"{mode} {ratio}x: {'holds' if ratio <= GOAL_RATIO else 'does not hold'}")
        text.append(f"\nGoal (issue 14): cold CPU ratio <= {GOAL_RATIO:g}x on real-world-style. "
                    + "; ".join(verdicts) + ".\n")
    for name in corpora:
        r = results[name]
        for mode in r.get("modes", ["pure"]):
            m = _mode_entry(r, mode)
            text.append(f"\nPhases on {name}, {mode} (in-process, CPU time, each phase's least over {REPEATS} "
                        f"passes; {m['total_seconds']} s in all):\n\n"
                        "| phase | seconds | lines/s | share |\n|---|---:|---:|---:|\n")
            for phase, entry in sorted(m["phases"].items(), key=lambda item: -item[1]["seconds"]):
                rate = f"{entry['lines_per_s']:,}" if entry["lines_per_s"] else "-"
                text.append(f"| {phase} | {entry['seconds']} | {rate} | {100 * entry['share']:.1f} % |\n")
    text.append(f"\nPython {results['python']}, {results['cpus']} CPUs (shared; load average "
                f"{results.get('load_start', '?')} at the start, {results.get('load', '?')} at the end). "
                f"Command: `.venv/bin/python benchmarks/check_repo.py --repeats {REPEATS} --corpus all "
                f"--modes {shown_modes}`.\n")
    return "".join(text)


if __name__ == "__main__":
    main()
