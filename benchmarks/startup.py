"""Start-up of ``glslx check`` on one small program, against bare Python.

In a new virtual environment with glslx installed from a wheel of this
checkout (byte code compiled on install; :func:`parse.installed_glslx`), the
lecture program alone in a directory, each command a new process:

* ``python -c pass`` (the floor);
* cold: ``glslx check --no-cache --no-summary lambert.frag`` (the partner
  ``lambert.vert`` found on disk and linked; nothing cached);
* warm: ``glslx check --no-summary lambert.frag`` with its results cache
  filled by one run before (the second run of a pre-commit hook on an
  unchanged file).

CPU time (user + system of the child) and wall time, min and median of
``RUNS`` runs each, interleaved, and the ratios to bare Python.  No timing is
asserted anywhere; the figures go to the ``startup`` section of RESULTS.md:

    .venv/bin/python benchmarks/startup.py
"""

from __future__ import annotations

import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from parse import installed_glslx, write_results_section  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
RUNS = 21


def _run(command: list[str], cwd: Path, env: dict) -> tuple[float, float]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(command, cwd=cwd, env=env, capture_output=True, check=False)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime, wall


def main() -> None:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONDONTWRITEBYTECODE", "PYTHONPATH",
                                                             "GLSLX_NO_CACHE", "GLSLX_CACHE_DIR")}
    with tempfile.TemporaryDirectory() as tmp:
        python, script = installed_glslx(Path(tmp))
        program = Path(tmp) / "program"
        program.mkdir()
        for name in ("lambert.vert", "lambert.frag"):
            shutil.copy(ROOT / "corpus" / "lambert" / name, program / name)
        commands = {
            "python": [str(python), "-c", "pass"],
            "cold": [str(script), "check", "--no-cache", "--no-summary", "lambert.frag"],
            "warm": [str(script), "check", "--no-summary", "lambert.frag"],
        }
        for command in commands.values():
            _run(command, program, env)  # the file cache warm; the results cache filled
        samples: dict[str, list] = {name: [] for name in commands}
        for _ in range(RUNS):
            for name, command in commands.items():
                samples[name].append(_run(command, program, env))
    result = {}
    for name, values in samples.items():
        cpu = [c for c, _ in values]
        wall = [w for _, w in values]
        result[name] = {"cpu_min_ms": round(1000 * min(cpu), 1), "cpu_median_ms": round(1000 * statistics.median(cpu), 1),
                        "wall_min_ms": round(1000 * min(wall), 1),
                        "wall_median_ms": round(1000 * statistics.median(wall), 1)}
    for name in ("cold", "warm"):
        for key in ("cpu_min_ms", "cpu_median_ms", "wall_min_ms", "wall_median_ms"):
            result[name][key.replace("_ms", "_ratio")] = round(result[name][key] / result["python"][key], 2)
    result["load"] = round(os.getloadavg()[0], 1)
    write_results_section("startup", render_markdown(result))
    print(result)


def render_markdown(r: dict) -> str:
    rows = []
    for name, label in (("python", "`python -c pass`"), ("cold", "`glslx check --no-cache lambert.frag` (cold)"),
                        ("warm", "`glslx check lambert.frag` (results cache warm)")):
        e = r[name]
        ratio = "" if name == "python" else (f"**{e['cpu_min_ratio']}x** / {e['cpu_median_ratio']}x "
                                             f"| {e['wall_min_ratio']}x / {e['wall_median_ratio']}x")
        rows.append(f"| {label} | {e['cpu_min_ms']} / {e['cpu_median_ms']} | {e['wall_min_ms']} / {e['wall_median_ms']} "
                    f"| {ratio or '1 | 1'} |\n")
    return ("## Start-up (`benchmarks/startup.py`)\n\n"
            "A wheel install in a new virtual environment, the lecture program alone in a directory "
            f"(`lambert.vert` found on disk and linked), a new process each time, {RUNS} runs of each command "
            "interleaved; min / median. Goal (issue 14): cold within 4x of bare Python.\n\n"
            "| command | CPU ms | wall ms | CPU ratio to Python | wall ratio |\n|---|---:|---:|---:|---:|\n"
            + "".join(rows)
            + f"\nShared 2-CPU machine, load average {r['load']} at the end: compare the ratios, not the times. "
              "Command: `.venv/bin/python benchmarks/startup.py`.\n")


if __name__ == "__main__":
    main()
