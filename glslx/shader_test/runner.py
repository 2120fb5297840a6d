"""Executing a piglit ``.shader_test`` on the numpy interpreter.

The test's shaders are checked with glslx's own front end and linker (a
compile or link error is what ``link error`` expects); then the ``[test]``
commands run in order against a 250x250 RGBA8 window (``SIZE w h`` in
``[require]`` changes it), like piglit's ``shader_runner -auto -fbo``:

* ``draw rect x y w h`` draws a quad in normalised device coordinates
  (``ortho``: window pixels; ``tex``: with texture coordinates), as a
  triangle strip of (x, y, 0, 1) vertices;
* ``probe ...`` reads pixels with origin at the bottom left and compares
  each channel "within tolerance" (piglit's ``piglit_tolerance``, 0.01 by
  default, ``tolerance`` sets it);
* fixed-function state commands set :class:`~glslx.render.state.FixedFunctionState`.

A test without a vertex shader gets the fixed-function vertex stage as a
shader (``ftransform``, colours and texture coordinates passed through); a
test without a fragment shader the fixed-function colour pass-through.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from ..piglit import ShaderTest, read_shader_test
from ..records import record
from . import commands as C

PASS, FAIL, SKIP = "pass", "fail", "skip"

PASSTHROUGH_VERTEX = "attribute vec4 piglit_vertex;\nvoid main() { gl_Position = piglit_vertex; }\n"
#: shader_runner's pass-through vertex shader of an ES 1.00 test.
PASSTHROUGH_VERTEX_ES = "#version 100\n" + PASSTHROUGH_VERTEX


def passthrough_vertex(glsl_version: int) -> str:
    return PASSTHROUGH_VERTEX_ES if glsl_version == 100 else PASSTHROUGH_VERTEX
FIXED_FUNCTION_VERTEX = """
void main()
{
    gl_Position = ftransform();
    gl_FrontColor = gl_Color;
    gl_BackColor = gl_Color;
    gl_FrontSecondaryColor = gl_SecondaryColor;
    gl_BackSecondaryColor = gl_SecondaryColor;
    gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
    gl_TexCoord[1] = gl_TextureMatrix[1] * gl_MultiTexCoord1;
    gl_FogFragCoord = abs((gl_ModelViewMatrix * gl_Vertex).z);
}
"""
FIXED_FUNCTION_FRAGMENT = "void main() { gl_FragColor = gl_Color; }\n"


@record
class Outcome:
    result: str
    reason: str = ""
    seconds: float = 0.0


class TestFailure(Exception):
    """A ``[test]`` command that cannot run (piglit reports these as fail)."""


def with_version(text: str, glsl_version: int) -> str:
    """piglit adds ``#version`` from the GLSL requirement when the shader has
    none (``#version 100`` for ``GLSL ES >= 1.00``)."""
    if "#version" in text:
        return text
    return f"#version {glsl_version}\n#line 1\n{text}" if glsl_version != 110 else text


def program_sources(test: ShaderTest, glsl_version: int) -> tuple[list[tuple[str, str, str]], str | None]:
    """(name, text, stage) of the program a test links, the interpreter's
    way (the test's own sections first, then the stand-ins for a missing
    stage), and the reason when a section's stage is not supported."""
    sources = []
    for number, section in enumerate(test.shaders):
        if section.stage not in ("vertex", "fragment"):
            return [], f"{section.stage} shaders are not supported"
        sources.append((f"{test.path.name}:{section.stage}{number}", with_version(section.text, glsl_version),
                        section.stage))
    add_stand_in_stages(sources, test, glsl_version)
    return sources, None


def add_stand_in_stages(sources: list, test, glsl_version) -> None:
    """Append the stages a test leaves to shader_runner: its pass-through
    vertex shader (``[vertex shader passthrough]``), else the fixed-function
    stand-ins for a missing vertex or fragment stage.  Both back ends'
    runners build their programs with it."""
    stages = {stage for _, _, stage in sources}
    if test.passthrough_vertex:
        sources.append(("passthrough.vert", passthrough_vertex(glsl_version), "vertex"))
        stages.add("vertex")
    if "vertex" not in stages:
        sources.append(("fixed-function.vert", FIXED_FUNCTION_VERTEX, "vertex"))
    if "fragment" not in stages:
        sources.append(("fixed-function.frag", FIXED_FUNCTION_FRAGMENT, "fragment"))


def compile_program(test: ShaderTest, glsl_version: int, options=None):
    """(the :class:`glslx.program.Program`, error message or None);
    ``options`` (:class:`glslx.source_options.SourceOptions`) apply to the
    test's own shader sections."""
    from ..program import Program

    sources, unsupported = program_sources(test, glsl_version)
    if unsupported is not None:
        return Program(), unsupported
    own = {name for name, _, _ in sources[:len(test.shaders)]}
    program = Program.from_sources(sources, options=lambda name: options if name in own else None, align=False)
    for fe in program.all_shaders_of("vertex") + program.all_shaders_of("fragment"):
        errors = [d for d in fe.diagnostics if d.is_error]
        if errors or fe.analysis is None:
            message = errors[0].message if errors else "no analysis"
            return program, f"compile error in {fe.source.path}: {message}"
    errors = [d for d in program.link_diagnostics if d.is_error]
    if errors:
        return program, f"link error: {errors[0].message}"
    return program, None


def run_shader_test(path: Path, float_dtype=np.float32, options=None) -> Outcome:
    """Run one test file; never raises."""
    start = time.perf_counter()
    from ..interp.pipeline import InterpreterLimit

    try:
        outcome = _run(Path(path), float_dtype, options)
    except InterpreterLimit as error:  # a bound of the interpreter, said plainly
        outcome = Outcome(FAIL, str(error))
    except Exception as error:  # an interpreter limitation, reported as a failure
        outcome = Outcome(FAIL, f"{type(error).__name__}: {error}")
    outcome.seconds = time.perf_counter() - start
    return outcome


@record
class LoadedTest:
    """A ``.shader_test`` read for running: its sections, its ``[require]``
    and the command lines of ``[test]`` (comments and blank lines dropped)."""

    test: ShaderTest
    requirements: C.Requirements
    lines: list[str]

    @property
    def link_error_expected(self) -> bool:
        return any(ln.startswith("link error") for ln in self.lines)

    def outcome(self, failures: list[str]) -> "Outcome":
        """The verdict of a run of the ``[test]`` commands: a pass of a test
        that probes nothing says so (shader_runner passes it: the program
        linked and every command ran, but no pixel or value was compared)."""
        if failures:
            return Outcome(FAIL, "; ".join(failures))
        if not any(ln.split()[0] in ("probe", "relative") for ln in self.lines):
            return Outcome(PASS, "nothing probed: the program links and every command runs")
        return Outcome(PASS)


def load_test(path: Path) -> LoadedTest:
    test = read_shader_test(path)
    lines = [ln.strip() for ln in test.sections.get("test", [])]
    return LoadedTest(test, C.parse_requirements(test.sections.get("require", [])),
                      [ln for ln in lines if ln and not ln.startswith("#")])


#: Neither back end runs a geometry stage (GL_EXT_geometry_shader4 or GLSL
#: 1.50): a test with one fails with this reason rather than drawing
#: without it, so no geometry test passes unexecuted.
GEOMETRY_NOT_EXECUTED = ("M067 geometry shaders are not executed: neither the interpreter nor the GL back end "
                         "runs a geometry stage (glslx checks, links and translates them only)")


def shader_runner_verdict(loaded: LoadedTest) -> Outcome | None:
    """The verdict shader_runner reaches before drawing anything, or None
    when the ``[test]`` commands decide.  Both back ends apply it:

    * a geometry shader section: fail (M067, glslx does not execute that
      stage), before the requirements (a skip would hide why);
    * a ``[require]`` that this back end cannot meet: skip;
    * a ``[vertex shader file]``, ``[fragment program]`` or similar section
      (a shader glslx does not read): fail, rather than run the
      fixed-function stand-in in its place;
    * a shader without a ``GLSL >= x.yz`` requirement: fail (shader_runner:
      "GLSL version requirement missing");
    * a ``[test]`` section but no shader: fail (no program to run it with);
    * no ``[test]`` section: a compile-only test -- pass when every shader
      compiles, fail on the first that does not.  shader_runner returns
      pass here without linking or drawing, and so does glslx; the reason
      says so, so the pass is not read as more than it is.
    """
    test, req = loaded.test, loaded.requirements
    if any(section.stage == "geometry" for section in test.shaders):
        return Outcome(FAIL, GEOMETRY_NOT_EXECUTED)
    if req.skip_reason:
        return Outcome(SKIP, req.skip_reason)
    unsupported = [name for name in test.sections if name.endswith("shader file") or name.endswith(" program")]
    if unsupported:
        return Outcome(FAIL, f"[{unsupported[0]}] sections are not supported (only shaders given inline)")
    if test.shaders and not req.glsl_required:
        return Outcome(FAIL, "GLSL version requirement missing: add `GLSL >= 1.10` to [require]")
    if not test.has_program:
        return Outcome(FAIL, "no shader section: no program to run the [test] commands with")
    if test.has_test_section:
        return None
    from ..program import Program

    supported = []  # the sections before the first of a stage glslx does not run
    for number, section in enumerate(test.shaders):
        if section.stage not in ("vertex", "fragment"):
            break
        supported.append((f"{test.path.name}:{section.stage}{number}",
                          with_version(section.text, req.glsl_version), section.stage))
    for fe in Program.from_sources(supported, align=False).shaders:
        errors = [d for d in fe.diagnostics if d.is_error]
        if errors or fe.analysis is None:
            message = errors[0].message if errors else "no analysis"
            return Outcome(FAIL, f"compile error in {fe.source.path}: {message}")
    if len(supported) < len(test.shaders):
        return Outcome(FAIL, f"{test.shaders[len(supported)].stage} shaders are not supported")
    return Outcome(PASS, "no [test] section: every shader compiles (shader_runner's rule; not linked, nothing drawn)")


def _run(path: Path, float_dtype, options=None) -> Outcome:
    from ..interp.pipeline import Framebuffer, LinkedProgram
    from .execute import Session

    loaded = load_test(path)
    test, req, lines = loaded.test, loaded.requirements, loaded.lines
    verdict = shader_runner_verdict(loaded)
    if verdict is not None:
        return verdict
    program, error = compile_program(test, req.glsl_version, options)
    if error is not None:
        if loaded.link_error_expected:
            return Outcome(PASS, "link error as expected")
        return Outcome(FAIL, error)
    if loaded.link_error_expected:
        return Outcome(FAIL, "a link error was expected but the program links")
    session = Session(LinkedProgram.of(program, float_dtype), Framebuffer(req.width, req.height), test)
    failures = []
    for line in lines:
        if not session.execute(line) and len(failures) < 3:
            failures.append(session.last_failure)
    return loaded.outcome(failures)
