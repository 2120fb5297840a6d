"""Second opinion on a translation: ``glslangValidator`` (strict about
``#version 330 core`` and later), and the piglit programs the conformance
suite translates.

:func:`validate` writes each stage with a ``.vert``/``.frag`` suffix and
runs ``glslangValidator -l`` on the program (compile every stage, then link).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor

from ..records import record

SUFFIX = {"vertex": ".vert", "fragment": ".frag", "geometry": ".geom"}

#: shader_runner's generated vertex shader for ``[vertex shader passthrough]``
#: below GLSL 1.30.
PASSTHROUGH_VERTEX = "attribute vec4 piglit_vertex;\nvoid main() { gl_Position = piglit_vertex; }\n"


def glslang() -> str | None:
    return shutil.which("glslangValidator")


@record
class Verdict:
    ok: bool
    detail: str = ""


def validate(stages: list[tuple[str, str]], *, program_dir: str | None = None) -> Verdict:
    """``stages``: (stage, text).  Compile and link with glslangValidator."""
    tool = glslang()
    if tool is None:
        return Verdict(False, "glslangValidator is not installed")
    with tempfile.TemporaryDirectory(dir=program_dir) as tmp:
        paths = []
        counts: dict[str, int] = {}
        for stage, text in stages:
            counts[stage] = counts.get(stage, 0) + 1
            path = os.path.join(tmp, f"s{counts[stage]}{SUFFIX[stage]}")
            with open(path, "w", encoding="utf-8", errors="surrogateescape") as f:
                f.write(text)
            paths.append(path)
        run = subprocess.run([tool, "-l", *paths], capture_output=True, text=True)
        output = (run.stdout + run.stderr).replace(tmp + os.sep, "")
        return Verdict(run.returncode == 0, output.strip())


def piglit_program(test) -> list[tuple[str, str, str]]:
    """(name, text, stage) of each shader of a ``.shader_test``."""
    items = []
    if test.passthrough_vertex:
        items.append(("passthrough.vert", PASSTHROUGH_VERTEX, "vertex"))
    counts: dict[str, int] = {}
    for section in test.shaders:
        counts[section.stage] = counts.get(section.stage, 0) + 1
        n = counts[section.stage]
        items.append((f"shader{'' if n == 1 else n}{SUFFIX.get(section.stage, '.glsl')}", section.text, section.stage))
    return items


def check_piglit_test(test, target: str) -> tuple[str, str]:
    """("pass" | "translate" | "glslang", detail) for one piglit program."""
    from .api import translate

    try:
        result = translate(piglit_program(test), target)
    except Exception as error:  # a crash is a failure to report, not to hide
        return "crash", f"{type(error).__name__}: {error}"
    if not result.ok:
        return "translate", "; ".join(f"{d.code} {d.message}" for d in result.diagnostics if d.is_error)[:300]
    stages = []
    items = {name: stage for name, _, stage in piglit_program(test)}
    for name, text in result.sources.items():
        stage = items.get(name) or ("vertex" if name.endswith(".vert") else "fragment")
        stages.append((stage, text))
    verdict = validate(stages)
    if not verdict.ok:
        return "glslang", verdict.detail[:400]
    return "pass", ""


def check_many(tests, target: str, workers: int | None = None) -> dict:
    workers = workers or min(16, (os.cpu_count() or 2))
    with ThreadPoolExecutor(workers) as pool:
        return dict(zip(tests, pool.map(lambda t: check_piglit_test(t, target), tests)))
