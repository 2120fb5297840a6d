"""Mesa's results on piglit's glsl-1.10 execution tests, as the interpreter's yardstick.

Runs piglit's own ``shader_runner`` (Mesa, headless: ``PIGLIT_PLATFORM=
surfaceless_egl``, ``-auto -fbo``) over the same trees the interpreter's
conformance suite runs (``tests/spec/glsl-1.10/execution``,
``generated_tests/spec/glsl-1.10/execution`` and
``tests/spec/glsl-1.10/preprocessor/*.shader_test``), in parallel, and writes
``tests/conformance/mesa_execution_results.json``: test path (relative to the
piglit root) -> ``"pass"``, ``"fail"``, ``"skip"`` or ``"crash"``.

    python benchmarks/mesa_execution_baseline.py [-j N]
    python benchmarks/mesa_execution_baseline.py --es    # glsl-es-1.00/execution
    python benchmarks/mesa_execution_baseline.py --glsl120  # glsl-1.20 execution trees
    python benchmarks/mesa_execution_baseline.py --extensions  # the extension suites' execution tests

``--es`` runs ``tests/spec/glsl-es-1.00/execution`` with ``shader_runner_gles2``
(an ES 2.0 context) and writes ``mesa_es100_execution_results.json``;
``--glsl120`` runs ``tests/spec/glsl-1.20/execution`` and
``generated_tests/spec/glsl-1.20/execution`` and writes
``mesa_120_execution_results.json``; ``--extensions`` runs the execution
tests of the extension suites (``EXTENSION_TREES``) and writes
``mesa_extensions_execution_results.json``.

The interpreter's acceptance rate is its passes among the tests Mesa passes.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from glslx.piglit import piglit_root  # noqa: E402

OUTPUT = ROOT / "tests" / "conformance" / "mesa_execution_results.json"
ES_OUTPUT = ROOT / "tests" / "conformance" / "mesa_es100_execution_results.json"
ES_TREES = ("tests/spec/glsl-es-1.00/execution",)
GLSL120_OUTPUT = ROOT / "tests" / "conformance" / "mesa_120_execution_results.json"
GLSL120_TREES = ("tests/spec/glsl-1.20/execution", "generated_tests/spec/glsl-1.20/execution")
EXTENSIONS_OUTPUT = ROOT / "tests" / "conformance" / "mesa_extensions_execution_results.json"
EXTENSION_TREES = ("tests/spec/arb_texture_rectangle", "tests/spec/arb_shader_texture_lod/execution",
                   "tests/spec/ext_texture_array", "tests/spec/ext_gpu_shader4/execution")
TREES = ("tests/spec/glsl-1.10/execution", "generated_tests/spec/glsl-1.10/execution")
PREPROCESSOR = "tests/spec/glsl-1.10/preprocessor"
_RESULT = re.compile(r'PIGLIT: \{"result": "(\w+)"')


def execution_tests(root: Path) -> list[Path]:
    """The shader_test files of the glsl-1.10 execution trees, sorted."""
    paths = [p for tree in TREES for p in (root / tree).rglob("*.shader_test")]
    paths += (root / PREPROCESSOR).glob("*.shader_test")
    return sorted(paths)


def run_one(runner: Path, path: Path, timeout: float) -> str:
    env = dict(os.environ, PIGLIT_PLATFORM="surfaceless_egl")
    try:
        done = subprocess.run([str(runner), str(path), "-auto", "-fbo"], capture_output=True,
                              text=True, env=env, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout"
    match = _RESULT.search(done.stdout)
    if match:
        return match.group(1)
    return {0: "pass", 1: "fail", 77: "skip"}.get(done.returncode, "crash")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 2)
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument("--es", action="store_true", help="the GLSL ES 1.00 execution tests on shader_runner_gles2")
    parser.add_argument("--glsl120", action="store_true", help="the GLSL 1.20 execution tests")
    parser.add_argument("--extensions", action="store_true", help="the extension suites' execution tests")
    args = parser.parse_args(argv)
    root = piglit_root()
    if root is None:
        print("piglit is not installed", file=sys.stderr)
        return 2
    runner = root / "bin" / ("shader_runner_gles2" if args.es else "shader_runner")
    if args.es or args.glsl120 or args.extensions:
        trees = ES_TREES if args.es else GLSL120_TREES if args.glsl120 else EXTENSION_TREES
        tests = sorted(p for tree in trees for p in (root / tree).rglob("*.shader_test"))
    else:
        tests = execution_tests(root)
    output = (ES_OUTPUT if args.es else GLSL120_OUTPUT if args.glsl120
              else EXTENSIONS_OUTPUT if args.extensions else OUTPUT)
    with ThreadPoolExecutor(args.jobs) as pool:
        results = list(pool.map(lambda p: run_one(runner, p, args.timeout), tests))
    table = {str(p.relative_to(root)): r for p, r in zip(tests, results)}
    output.write_text(json.dumps(table, indent=1, sort_keys=True) + "\n")
    counts: dict[str, int] = {}
    for r in results:
        counts[r] = counts.get(r, 0) + 1
    print(f"{len(tests)} tests: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
