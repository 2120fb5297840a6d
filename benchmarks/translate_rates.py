"""Translation rates over piglit's GLSL 1.10 execution programs, per target.

    python benchmarks/translate_rates.py [TARGET ...]  (default: all four)

For each program: translate (exit 0?), then glslangValidator -l on the
output (compiles and links?).  Writes tests/conformance/translate_report.md;
the rows and failure lists of targets not run this time are kept from the
report as it was.
"""

from __future__ import annotations

import collections
import os
import re
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from glslx.piglit import piglit_root, shader_tests  # noqa: E402
from glslx.translate.target import TARGET_NAMES  # noqa: E402
from glslx.translate.validate import check_piglit_test  # noqa: E402

TREES = ("tests/spec/glsl-1.10/execution", "generated_tests/spec/glsl-1.10/execution")
REPORT = Path(__file__).resolve().parents[1] / "tests" / "conformance" / "translate_report.md"
_ROW = re.compile(r"^\| (\d+ (?:core|es)) \|")
_SECTION = re.compile(r"^## (\d+ (?:core|es)) failures")


def _work(job):
    test, target = job
    return check_piglit_test(test, target)


def _reason(kind: str, detail: str) -> str:
    if kind == "glslang":
        m = re.search(r"ERROR: [^\n]*?: ('[^']*' : [^\n]*)", detail)
        return "glslang: " + (m.group(1)[:90] if m else detail[:90])
    m = re.findall(r"\b([ME]\d{3}) ([^;]*)", detail)
    return kind + ": " + (f"{m[0][0]} {re.sub(r'`[^`]*`', '`…`', m[0][1])[:80]}" if m else detail[:90])


def previous_report(path: Path = REPORT) -> tuple[dict[str, str], dict[str, list[str]]]:
    """The table row and the failure section of each target in the report."""
    rows: dict[str, str] = {}
    sections: dict[str, list[str]] = {}
    if not path.exists():
        return rows, sections
    current = None
    for line in path.read_text().splitlines():
        if (m := _ROW.match(line)) is not None:
            rows[m.group(1)] = line
        elif (m := _SECTION.match(line)) is not None:
            current = m.group(1)
            sections[current] = ["", line, ""]
        elif current is not None and line.startswith("- "):
            sections[current].append(line)
    return rows, sections


def main(targets: list[str]) -> int:
    root = piglit_root()
    if root is None:
        print("piglit is not installed", file=sys.stderr)
        return 2
    unknown = [t for t in targets if t not in TARGET_NAMES]
    if unknown:
        print(f"unknown target {unknown[0]!r}; use one of {', '.join(TARGET_NAMES)}", file=sys.stderr)
        return 2
    tests = shader_tests(root, *TREES)
    rows, sections = previous_report()
    for target in targets:
        start = time.time()
        with ProcessPoolExecutor(min(16, os.cpu_count() or 1)) as pool:
            results = list(pool.map(_work, [(t, target) for t in tests], chunksize=16))
        counts = collections.Counter(kind for kind, _ in results)
        rate = 100.0 * counts["pass"] / len(tests)
        rows[target] = (f"| {target} | {counts['pass']} | {counts['translate']} | {counts['glslang']} | "
                        f"{counts['crash']} | {rate:.1f}% |")
        reasons = collections.Counter(_reason(k, d) for k, d in results if k != "pass")
        sections[target] = ["", f"## {target} failures ({time.time() - start:.0f} s)", ""]
        sections[target] += [f"- {n} × {reason}" for reason, n in reasons.most_common()] or ["- none"]
        print(rows[target], flush=True)
    order = [t for t in TARGET_NAMES if t in rows]
    lines = ["# Translation of piglit GLSL 1.10 execution programs", "",
             f"{len(tests)} programs (`{TREES[0]}`, `{TREES[1]}`). A program passes when `glslx translate` "
             "exits 0 and `glslangValidator -l` compiles and links every output stage.", "",
             "| target | pass | not translated (exit 1) | rejected by glslang | crash | rate |",
             "|---|---|---|---|---|---|"]
    lines += [rows[t] for t in order]
    for target in order:
        lines += sections.get(target, [])
    REPORT.write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:] or list(TARGET_NAMES)))
