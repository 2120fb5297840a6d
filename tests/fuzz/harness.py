"""Run glslx's check, translate and interpreter on mutated inputs and sort
what happens into outcomes.

An input is *fine* when glslx answers with diagnostics (any exit status) in
bounded time.  It is a *crash* when an exception escapes the public entry
points (:func:`glslx.checking.check_files` and the report renderer for
check, :func:`glslx.translate` for translate, the shader_test session for the
interpreter) or the time limit passes.  A translation is *invalid* when
translate succeeds (no error diagnostic) on a program that ``glslx check``
accepts and ``glslangValidator -l`` rejects the translated program.
"""

from __future__ import annotations

import random
import signal
import tempfile
import traceback
from dataclasses import dataclass, field
from pathlib import Path

from . import mutator

ROOT = Path(__file__).resolve().parents[2]
TARGETS = ("330 core", "300 es", "410 core", "450 core")


class InputTimeout(Exception):
    pass


def _alarm(signum, frame):
    raise InputTimeout()


@dataclass
class Program:
    """A seed program: (name, text, stage) per shader, and the ``[test]``
    lines when it comes from a ``.shader_test``."""

    name: str
    shaders: list[tuple[str, str, str]]
    test_lines: list[str] = field(default_factory=list)
    require: list[str] = field(default_factory=list)
    #: the shader the mutation changed
    mutated: int = 0


def seed_programs(limit: int | None = None) -> list[Program]:
    """The corpus (``corpus/``) programs and piglit's GLSL 1.10 execution
    tests, in a stable order."""
    from glslx.piglit import piglit_root, read_shader_test
    from glslx.stages import stage_from_filename, stem_of

    programs: list[Program] = []
    groups: dict[tuple, list] = {}
    for path in sorted((ROOT / "corpus").rglob("*")):
        stage = stage_from_filename(path.name) if path.is_file() else None
        if stage in ("vertex", "fragment"):
            groups.setdefault((path.parent, stem_of(path.name)), []).append(
                (path.name, path.read_text(encoding="utf-8", errors="surrogateescape"), stage))
    programs += [Program(f"corpus/{d.name}/{stem}", shaders) for (d, stem), shaders in groups.items()]
    root = piglit_root()
    if root is not None:
        for tree in ("tests/spec/glsl-1.10/execution", "generated_tests/spec/glsl-1.10/execution"):
            for path in sorted((root / tree).rglob("*.shader_test")):
                test = read_shader_test(path)
                shaders = []
                counts: dict[str, int] = {}
                for section in test.shaders:
                    if section.stage not in ("vertex", "fragment"):
                        break
                    counts[section.stage] = counts.get(section.stage, 0) + 1
                    n = counts[section.stage]
                    suffix = ".vert" if section.stage == "vertex" else ".frag"
                    shaders.append((f"shader{'' if n == 1 else n}{suffix}", section.text, section.stage))
                else:
                    if shaders:
                        programs.append(Program(str(path.relative_to(root)), shaders,
                                                [ln.rstrip("\n") for ln in test.sections.get("test", [])],
                                                [ln.rstrip("\n") for ln in test.sections.get("require", [])]))
    return programs[:limit] if limit else programs


def mutated_program(rng: random.Random, programs: list[Program]) -> Program:
    seed = programs[rng.randrange(len(programs))]
    other = programs[rng.randrange(len(programs))]
    shaders = list(seed.shaders)
    i = rng.randrange(len(shaders))
    name, text, stage = shaders[i]
    other_text = other.shaders[rng.randrange(len(other.shaders))][1]
    shaders[i] = (name, mutator.mutate(rng, text, other_text), stage)
    lines = seed.test_lines
    if lines and rng.random() < 0.3:
        lines = mutator.mutate_test_section(rng, lines)
    return Program(seed.name, shaders, lines, seed.require, i)


# -- the three entry points --------------------------------------------------------------------
def _selection():
    from glslx.checking import full_code_table
    from glslx.rules.selection import Selection

    return Selection.build(table=full_code_table())


_SELECTION = None


def run_check(program: Program, full: bool = True):
    """Check and link the program and render the report in every format:
    the diagnostics (never raises for bad input)."""
    global _SELECTION
    from glslx import output
    from glslx.checking import check_files, full_code_table

    if _SELECTION is None:
        _SELECTION = _selection()
    inputs = [(f"fz/{name}", text.encode("utf-8", errors="surrogateescape"), stage)
              for name, text, stage in program.shaders]
    reports = check_files(inputs, lambda path: _SELECTION.for_path(path), link=True, one_program=True)
    diagnostics = [d for r in reports for d in r.diagnostics]
    context = output.OutputContext(table=full_code_table(), color=False)
    for fmt in ("full", "concise") if full else ("concise",):
        output.render(fmt, diagnostics, context)
    return diagnostics


def run_translate(program: Program, target: str, fmt: bool = False):
    import glslx

    return glslx.translate([(n, t, s) for n, t, s in program.shaders], target, format=fmt)


def glslang_verdict(translation, program: Program):
    from glslx.translate.validate import validate

    stages = {name: stage for name, _, stage in program.shaders}
    items = []
    for name, text in translation.sources.items():
        stage = stages.get(name) or ("vertex" if name.endswith(".vert") else "fragment")
        items.append((stage, text))
    return validate(items)


def run_interp(program: Program) -> str:
    """Run the program's ``.shader_test`` on the interpreter through
    :func:`glslx.shader_test.runner.run_shader_test` (which reports every
    problem as an outcome) in a 32x32 window unless the test sets ``SIZE``:
    its outcome and reason.  Raises :class:`InterpreterCrash` when the reason
    is an exhausted resource (memory, recursion) rather than a diagnostic."""
    from glslx.shader_test import runner

    require = list(program.require)
    if not any(line.strip().startswith("SIZE") for line in require):
        require.append("SIZE 32 32")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "fz.shader_test"
        body = ["[require]", *require]
        for _name, text, stage in program.shaders:
            body += [f"[{stage} shader]", text.replace("\r", "")]
        body += ["[test]", *program.test_lines]
        path.write_bytes(("\n".join(body) + "\n").encode("utf-8", errors="surrogateescape"))
        outcome = runner.run_shader_test(path)
    if outcome.reason.startswith(("MemoryError", "RecursionError")):
        raise InterpreterCrash(outcome.reason)
    return f"{outcome.result}: {outcome.reason[:80]}"


class InterpreterCrash(Exception):
    pass


# -- one input, with its time limit --------------------------------------------------------------
@dataclass
class Finding:
    kind: str          # "crash" | "timeout" | "invalid"
    where: str         # "check" | "translate" | "interp" | "glslang"
    program: Program
    detail: str
    target: str = ""


def guarded(fn, *args, seconds: int = 20):
    """``(result, None)`` or ``(None, (kind, detail))`` for an exception or a
    timeout.  The limit is CPU time of this process (``ITIMER_PROF``), so a
    busy machine does not turn a slow answer into a false hang."""
    old = signal.signal(signal.SIGPROF, _alarm)
    signal.setitimer(signal.ITIMER_PROF, seconds)
    try:
        return fn(*args), None
    except InputTimeout:
        return None, ("timeout", f"over {seconds} s of CPU time")
    except RecursionError as error:
        return None, ("crash", f"RecursionError: {error}")
    except Exception:
        return None, ("crash", traceback.format_exc(limit=-6))
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0)
        signal.signal(signal.SIGPROF, old)


def has_errors(diagnostics) -> bool:
    return any(d.is_error for d in diagnostics)
