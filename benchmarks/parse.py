"""Preprocess + parse throughput of glslx against glslangValidator.

Both run over the same files in the same run: every shader of piglit's
``glsl-1.10`` trees (compiler tests and the shader sections of the
``.shader_test`` files), written out as files.  glslangValidator gets them
in batches (one process per batch of files, its fastest use); glslx
preprocesses and parses them all in one process.  Reported: lines/s and
files/s of each and their ratio (glslx's front end alone, and the full check
with semantic analysis), and the cold start of ``glslx check`` on
one small file (a new process each time, the grammar cache warm).

    .venv/bin/python benchmarks/parse.py  # writes benchmarks/results/parse.json
                                          # and the parse section of RESULTS.md
"""

from __future__ import annotations

import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from glslx.piglit import compiler_tests, piglit_root, shader_tests  # noqa: E402

TREES = ("tests/spec/glsl-1.10", "generated_tests/spec/glsl-1.10")
SUFFIX = {"vertex": ".vert", "fragment": ".frag", "geometry": ".geom"}
BATCH = 200
REPEATS = 3


def collect(workdir: Path) -> list[Path]:
    root = piglit_root()
    if root is None:
        raise SystemExit("piglit is not installed; run scripts/setup")
    files = []
    for index, test in enumerate(compiler_tests(root, *TREES)):
        path = workdir / f"c{index:05d}{SUFFIX[test.stage]}"
        path.write_text(test.text, errors="surrogateescape")
        files.append(path)
    for index, test in enumerate(shader_tests(root, *TREES)):
        for number, shader in enumerate(test.shaders):
            path = workdir / f"s{index:05d}_{number}{SUFFIX[shader.stage]}"
            path.write_text(shader.text, errors="surrogateescape")
            files.append(path)
    return files


def time_glslang(files: list[Path]) -> float:
    best = float("inf")
    for _ in range(REPEATS):
        start = time.perf_counter()
        for i in range(0, len(files), BATCH):
            subprocess.run(
                ["glslangValidator", *map(str, files[i : i + BATCH])],
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False,
            )
        best = min(best, time.perf_counter() - start)
    return best


def time_glslx(files: list[Path], semantic: bool) -> tuple[float, int]:
    """Best time to run the front end over ``files`` in this process:
    preprocess + parse, and with ``semantic`` the analysis too."""
    from glslx.frontend import run_front_end
    from glslx.source import SourceFile
    from glslx.stages import stage_from_filename

    data = [(str(p), p.read_bytes(), stage_from_filename(p.name)) for p in files]

    def once() -> int:
        return sum(
            run_front_end(SourceFile.from_bytes(path, raw), stage, semantic=semantic).has_errors
            for path, raw, stage in data
        )

    run_front_end(SourceFile.from_bytes(*data[0][:2]), data[0][2])  # build tables once, as a long-running process would
    best, errors = float("inf"), 0
    for _ in range(REPEATS):
        start = time.perf_counter()
        errors = once()
        best = min(best, time.perf_counter() - start)
    return best, errors


def installed_glslx(workdir: Path) -> tuple[Path, Path]:
    """A fresh virtual environment with glslx installed from a wheel of this
    checkout, as ``pip install glslx`` leaves it (byte code compiled on
    install): its ``python`` and its ``glslx`` script."""
    venv = workdir / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(workdir / "wheel"), str(ROOT)],
                   check=True, capture_output=True)
    (wheel,) = (workdir / "wheel").glob("glslx-*.whl")
    python = venv / "bin" / "python"
    # The check path never imports lark (the parser runs on generated tables), so no dependencies are needed.
    subprocess.run([str(python), "-m", "pip", "install", "-q", "--no-deps", str(wheel)], check=True, capture_output=True)
    return python, venv / "bin" / "glslx"


def cold_start(sample: Path) -> dict[str, float]:
    """Median wall time of ``glslx check`` in a new process, run by the
    console script of a wheel install (see :func:`installed_glslx`)."""
    with tempfile.TemporaryDirectory() as tmp:
        python, script = installed_glslx(Path(tmp))
        # The program alone in a directory (no configuration file above it) ...
        alone = Path(tmp) / "program"
        alone.mkdir()
        for partner in sample.parent.glob(sample.stem + ".*"):
            shutil.copy(partner, alone / partner.name)
        result = _time_cold(python, [str(script), "check", "--no-cache", "--no-summary", str(alone / sample.name)])
        # ... and where it is, in this checkout, whose pyproject.toml is read for [tool.glslx].
        in_repo = _time_cold(python, [str(script), "check", "--no-cache", "--no-summary", str(sample)])
        result["glslx_check_in_repo_ms"] = in_repo["glslx_check_ms"]
        return result


def _time_cold(python: Path, command: list[str]) -> dict[str, float]:
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env.pop("PYTHONPATH", None)
    subprocess.run(command, env=env, capture_output=True, check=False)  # warms the file cache
    times = []
    for _ in range(7):
        start = time.perf_counter()
        subprocess.run(command, env=env, capture_output=True, check=False)
        times.append(time.perf_counter() - start)
    python_only = []
    for _ in range(7):
        start = time.perf_counter()
        subprocess.run([str(python), "-c", "pass"], env=env, capture_output=True, check=False)
        python_only.append(time.perf_counter() - start)
    return {"glslx_check_ms": 1000 * statistics.median(times), "python_startup_ms": 1000 * statistics.median(python_only),
            "command": "glslx check (wheel install in a new virtual environment)"}


def main() -> None:
    if shutil.which("glslangValidator") is None:
        raise SystemExit("glslangValidator is not installed (Debian package glslang-tools)")
    with tempfile.TemporaryDirectory() as tmp:
        files = collect(Path(tmp))
        lines = sum(p.read_text(errors="surrogateescape").count("\n") + 1 for p in files)
        glslang_s = time_glslang(files)
        glslx_s, glslx_errors = time_glslx(files, semantic=False)
        check_s, check_errors = time_glslx(files, semantic=True)
    cold = cold_start(ROOT / "corpus" / "lambert" / "lambert.frag")
    result = {
        "files": len(files),
        "lines": lines,
        "glslang_seconds": round(glslang_s, 4),
        "glslx_seconds": round(glslx_s, 4),
        "glslang_lines_per_s": round(lines / glslang_s),
        "glslx_lines_per_s": round(lines / glslx_s),
        "glslang_files_per_s": round(len(files) / glslang_s),
        "glslx_files_per_s": round(len(files) / glslx_s),
        "ratio_glslx_to_glslang": round(glslang_s / glslx_s, 3),
        "glslx_files_with_errors": glslx_errors,
        "check_seconds": round(check_s, 4),
        "check_lines_per_s": round(lines / check_s),
        "ratio_check_to_glslang": round(glslang_s / check_s, 3),
        "check_files_with_errors": check_errors,
        "cold_check_ms": round(cold["glslx_check_ms"], 1),
        "cold_check_with_config_ms": round(cold["glslx_check_in_repo_ms"], 1),
        "python_startup_ms": round(cold["python_startup_ms"], 1),
        "cold_command": cold["command"],
        "python": platform.python_version(),
        "cpus": os.cpu_count(),
    }
    out = Path(__file__).parent / "results"
    out.mkdir(exist_ok=True)
    (out / "parse.json").write_text(json.dumps(result, indent=2) + "\n")
    write_results_section("parse", render_markdown(result))
    print(json.dumps(result, indent=2))


def render_markdown(r: dict) -> str:
    return (
        "## Preprocess + parse (`benchmarks/parse.py`)\n\n"
        f"{r['files']} shaders, {r['lines']:,} lines: every shader of piglit's glsl-1.10 trees. "
        f"Best of {REPEATS} runs; glslangValidator in batches of {BATCH} files per process, "
        "glslx in one process (parser built once).\n\n"
        "| tool | seconds | lines/s | files/s |\n|---|---:|---:|---:|\n"
        f"| glslangValidator (compile) | {r['glslang_seconds']} | {r['glslang_lines_per_s']:,} | {r['glslang_files_per_s']:,} |\n"
        f"| glslx (preprocess + parse) | {r['glslx_seconds']} | {r['glslx_lines_per_s']:,} | {r['glslx_files_per_s']:,} |\n"
        f"| glslx check (preprocess + parse + semantic analysis) | {r['check_seconds']} | {r['check_lines_per_s']:,} | |\n\n"
        f"**Ratio glslx / glslangValidator (lines/s): preprocess + parse {r['ratio_glslx_to_glslang']}, "
        f"full check {r['ratio_check_to_glslang']}** (goal >= 0.5 for each). glslangValidator does the full compile "
        "(preprocess, parse, semantic checks, intermediate tree) in both comparisons.\n\n"
        f"Cold `glslx check lambert.frag` ({r['cold_command']}; new process, the partner `lambert.vert` "
        "found on disk and linked, median of 7): "
        f"**{r['cold_check_ms']} ms** for the program alone in a directory, {r['cold_check_with_config_ms']} ms in this "
        f"checkout (its `pyproject.toml` is read for `[tool.glslx]`); Python's own start-up is "
        f"{r['python_startup_ms']} ms (goal < 100 ms).\n"
    )


def write_results_section(name: str, body: str) -> None:
    """Replace the section ``name`` of RESULTS.md, keeping the others."""
    path = Path(__file__).parent / "RESULTS.md"
    text = path.read_text() if path.exists() else "# Benchmark results\n\nWritten by the scripts in `benchmarks/`; ratios, not absolute times.\n"
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    block = f"{begin}\n{body}{end}"
    if begin in text:
        head, rest = text.split(begin, 1)
        text = head + block + rest.split(end, 1)[1]
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    path.write_text(text)


if __name__ == "__main__":
    main()
