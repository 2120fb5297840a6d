"""piglit ``.shader_test`` files on the GL back end.

The test's shaders (with the same fixed-function stand-ins the
interpreter's runner uses for a missing stage) are translated to GLSL 3.30
core (or, ``target="300 es"``, to GLSL ES 3.00, which a desktop driver with
GL_ARB_ES3_compatibility compiles too), the shaders of a stage merged into
one source and 1D textures made 2D textures of height 1, and linked on the
process's one headless context; the ``[test]``
commands run through the interpreter runner's parsing and command
execution (:class:`glslx.shader_test.execute.Session`), with drawing,
clearing, uniforms and probes going to GL instead:

* ``draw rect`` / ``draw arrays`` draw through :class:`~glslx.gl.backend.GLProgram`;
* ``uniform`` writes the translated program's uniform (renamed where the
  translation renamed it);
* ``probe`` reads the framebuffer back (``glReadPixels``) and compares it
  with piglit's tolerance, as on the interpreter;
* ``link error`` passes when the translation or the driver rejects the
  program.

A translation the driver rejects, or a command the GL back end cannot run,
is a failure with the reason; nothing is retried on the interpreter.
"""

from __future__ import annotations

import time
from pathlib import Path

from ..gl.backend import GLFramebuffer, GLProgram, ProgramError
from ..gl.context import shared_context
from . import commands as C
from .execute import Session
from .runner import (
    FAIL,
    PASS,
    Outcome,
    add_stand_in_stages,
    load_test,
    shader_runner_verdict,
    with_version,
)

TARGET = "330 core"


def test_sources(test, glsl_version: int) -> list[tuple[str, str, str]]:
    """(name, text, stage) of the program a test links, the runner's way."""
    sources = []
    for number, section in enumerate(test.shaders):
        if section.stage not in ("vertex", "fragment"):
            raise ProgramError(f"{section.stage} shaders are not supported")
        ext = "vert" if section.stage == "vertex" else "frag"
        sources.append((f"{test.path.stem}-{number}.{ext}", with_version(section.text, glsl_version), section.stage))
    add_stand_in_stages(sources, test, glsl_version)
    return sources


class GLSession(Session):
    """The interpreter runner's command execution, drawing on GL."""

    def execute(self, line: str) -> bool:
        words = line.split()
        if words[0] == "clear" and not (len(words) > 1 and words[1] == "color"):
            self.fb.clear(self.clear_color, 1.0)
            return True
        return super().execute(line)

    def _draw(self, words, line) -> bool:
        if words[1] == "rect":
            attrs = C.rect_attributes(words, line, self.fb.width, self.fb.height)
            self.program.draw(self.fb.target, self.state, attrs, 4, "GL_TRIANGLE_STRIP", self.textures)
            return True
        if words[1] == "arrays":
            mode, first, count = words[2], int(words[3]), int(words[4])
            attrs = {name: data[first:first + count] for name, data in self.vertex_data.columns.items()}
            self.program.draw(self.fb.target, self.state, attrs, count, mode, self.textures)
            return True
        self.last_failure = f"unsupported draw `{line}`"
        return False

    def _uniform(self, words) -> bool:
        values = C.parse_uniform_values(words[1], words[3:])
        self.program.set_uniform(words[2], values)
        return True  # an inactive uniform: GL ignores location -1


def run_shader_test(path, ctx=None, target: str = TARGET, options=None) -> Outcome:
    """Run one test file on GL; never raises.  ``target``: the translation
    target ("300 es" runs where the driver compiles ES 3.00 shaders in a
    desktop context, GL_ARB_ES3_compatibility)."""
    start = time.perf_counter()
    try:
        outcome = _run(Path(path), ctx, target, options)
    except Exception as error:  # a back-end limitation, reported as a failure
        outcome = Outcome(FAIL, f"{type(error).__name__}: {error}")
    outcome.seconds = time.perf_counter() - start
    return outcome


def _run(path: Path, ctx, target: str = TARGET, options=None) -> Outcome:
    loaded = load_test(path)
    test, req, lines = loaded.test, loaded.requirements, loaded.lines
    verdict = shader_runner_verdict(loaded)
    if verdict is not None:
        return verdict
    ctx = ctx or shared_context()
    try:
        flat = any(line.split()[0] == "shade" and line.split()[-1] == "flat" for line in lines)
        modes = [line.split()[3] for line in lines if len(line.split()) > 3 and line.split()[0] == "texparameter"
                 and line.split()[1] in ("1D", "2D", "Rect", "1DArray", "2DArray")
                 and line.split()[2] == "depth_mode"]
        program = GLProgram(ctx, test_sources(test, req.glsl_version), target, synthesize=False, flat_colors=flat,
                            depth_mode=modes[-1] if modes else "luminance", options=options)
    except ProgramError as error:
        if loaded.link_error_expected:
            return Outcome(PASS, "link error as expected")
        return Outcome(FAIL, str(error))
    if loaded.link_error_expected:
        return Outcome(FAIL, "a link error was expected but the program links")
    program.reset_uniforms()
    fb = GLFramebuffer(ctx, req.width, req.height)
    try:
        fb.clear((0.0, 0.0, 0.0, 0.0))
        session = GLSession(program, fb, test)
        failures = []
        for line in lines:
            if not session.execute(line) and len(failures) < 3:
                failures.append(session.last_failure)
    finally:
        fb.release()
    return loaded.outcome(failures)


def outcome_row(job):
    """``(path, result, reason, seconds)`` for ``glslx shader-test --backend gl``;
    ``job``: a path, or ``(path, SourceOptions)``."""
    path, options = job if isinstance(job, tuple) else (job, None)
    outcome = run_shader_test(path, options=options)
    return path, outcome.result, outcome.reason, outcome.seconds
