"""``verify``: the original legacy program on the interpreter against its
translation on GL, over one scene.

Both back ends draw the scene's objects, in order, with the depth test
(``GL_LESS``) into an RGBA8 framebuffer cleared to the background, under the
same fixed-function state (:meth:`~glslx.verify.scene.Scene.fixed_function_state`:
model-view = camera view * object model, the perspective projection, light
0 and the materials), the same vertex data (position, unit normal, texture
coordinate 0; glColor from the object) and the same user uniforms and
textures.  The images are compared (:mod:`.compare`) and written as
``original.png``, ``translated.png`` and ``diff.png``.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from ..records import field, record
from .compare import Comparison, Tolerance, compare
from .engine import bind
from .scene import Scene

PASS, FAIL, INCONCLUSIVE = "pass", "fail", "inconclusive"


@record
class VerifyResult:
    passed: bool
    comparison: Comparison | None
    original: np.ndarray | None = None  # (h, w, 4) uint8, row 0 at the bottom
    translated: np.ndarray | None = None
    renderer: str = ""
    images: dict = field(default_factory=dict)  # kind -> path written
    seconds: dict = field(default_factory=dict)  # back end -> seconds
    error: str | None = None
    #: "pass", "fail" or "inconclusive" (the original computes NaN or an infinity)
    verdict: str = ""
    #: the generated uniform sets (:class:`~.uniform_sets.UniformSet`), empty when the scene sets every uniform
    uniform_sets: list = field(default_factory=list)
    #: the set the images and numbers are of (None: the scene's own values)
    decided_by: object = None
    #: where the original first computed a non-finite value, per set index (0: the scene's own values)
    nonfinite: dict = field(default_factory=dict)
    #: where a failing comparison differs (objects, pixel region, uniform set)
    where: str = ""
    #: the pixels the original drew in a colour of its own in the frame the images are of (0: background alone)
    covered: int = 0
    #: the user attributes no scene stream feeds that reach where the original computed NaN or an
    #: infinity (they read GL's (0, 0, 0, 1): no uniform or seed changes them)
    unbound_involved: list = field(default_factory=list)
    #: whether some set's non-finite value is reached by no unbound attribute (uniforms or a seed may help)
    other_nonfinite: bool = False
    #: where the original reads a local that is never assigned (E440), when that made a FAIL inconclusive
    never_assigned: list = field(default_factory=list)

    def __post_init__(self):
        if not self.verdict:
            self.verdict = PASS if self.passed else FAIL

    def summary(self) -> str:
        if self.error:
            return f"error: {self.error}"
        verdict = self.verdict.upper()
        text = f"{verdict}: {self.comparison.summary()} (tolerance {self.comparison.tolerance})"
        if self.verdict == INCONCLUSIVE and self.never_assigned:
            text += "\n  " + "\n  ".join(self.never_assigned)
            text += ("\n  the original program's result is undefined there (a driver reads zero or garbage), "
                     "so the difference says nothing about the translation: initialise the variable")
        elif self.verdict == INCONCLUSIVE and self.nonfinite:
            text += "\n  " + "\n  ".join(self.nonfinite.values())
            advice = []
            if self.unbound_involved:
                advice.append(unbound_advice(self.unbound_involved))
            if self.other_nonfinite or not self.unbound_involved:
                advice.append("set these uniforms in the scene ([uniforms]) or try another --seed")
            text += ("\n  the original program's result is undefined there, so the images say nothing about "
                     "the translation: " + "; ".join(advice))
        elif self.verdict == INCONCLUSIVE:
            text += ("\n  the original program drew no pixel other than the background (every fragment "
                     "discarded or of the background's colour, or every primitive outside the view): a "
                     "translation that draws nothing would give the same image, so nothing was compared; "
                     "check the program's output, the scene's camera, objects and fixed-function state "
                     "(lights, fog), or give the scene another background")
        if self.verdict == FAIL and self.where:
            text += f"\n  differs: {self.where}"
        return text


def _never_assigned_reads(program) -> list[str]:
    """The original's reads of locals never assigned a value (E440), as
    ``path:line:col: message`` lines."""
    found = []
    for front in program.shaders:
        for d in front.diagnostics:
            if d.code == "E440":
                loc = d.source.location(d.span.start)
                found.append(f"{d.source.path}:{loc.line}:{loc.column}: {d.message}")
    return found


def unbound_advice(names) -> str:
    """What to do about user attributes ``names`` that no stream feeds."""
    from .engine import STREAMS

    quoted = ", ".join(f"`{n}`" for n in names)
    one = len(names) == 1
    return (f"attribute{'' if one else 's'} {quoted} {'has' if one else 'have'} no stream in this scene and "
            f"read{'s' if one else ''} (0, 0, 0, 1): map {'it' if one else 'them'} under [attributes] in the "
            f"scene to a mesh stream ({', '.join(STREAMS)}), e.g. {names[0]} = \"normal\"")


def _progress(callback, text):
    if callback is not None:
        callback(text)


def verify_program(vertex_text: str, fragment_text: str, names=("program.vert", "program.frag"), options=None):
    """The :class:`glslx.program.Program` of a vertex and a fragment shader,
    built once for both back ends; the same one-file program
    (:mod:`glslx.conventions`) as both stages is read once per stage build.
    ``ValueError`` when a shader does not compile."""
    from ..gl.backend import one_file_program
    from ..program import Program

    items = [(names[0], vertex_text, "vertex"), (names[1], fragment_text, "fragment")]
    one_file = one_file_program(items)
    builds = {b.stage: b.defines for b in one_file[2].builds} if one_file else None
    program = Program.from_sources(items, options=options, stage_defines=builds)
    for fe in program.shaders:
        errors = [d for d in fe.diagnostics if d.is_error]
        if errors or fe.analysis is None:
            raise ValueError(f"{fe.source.path} does not compile: {errors[0].message if errors else 'no analysis'}")
    return program


class InterpreterRenderer:
    """A program compiled once for the interpreter; :meth:`render` draws a
    scene with it (clear + draw + read back) as many times as wanted, on
    :class:`glslx.interp.renderer.InterpreterRenderer`.

    With ``diagnose`` (what verify uses; timings leave it off), every
    operation checks for NaN and infinities while it runs
    (:mod:`glslx.interp.nonfinite`); after a frame :meth:`nonfinite`
    says where the first one came from, and ``owner`` holds, per pixel, the
    index of the scene object drawn last on it (-1: background)."""

    def __init__(self, vertex_text: str, fragment_text: str, names=("program.vert", "program.frag"),
                 diagnose: bool = False, options=None, program=None):
        from ..interp.nonfinite import watching
        from ..interp.renderer import InterpreterRenderer as Backend

        self.backend = Backend(levels=True, diagnose=diagnose)
        self.watch = self.backend.watch
        with watching(self.watch):
            self.source = program or verify_program(vertex_text, fragment_text, names, options)
        self.backend.build(self.source)
        self.program = self.backend.program
        self.owner = None
        #: the pixels whose colour the last frame's draws changed (with ``diagnose``;
        #: else the pixels a fragment stored its depth in)
        self.covered = 0

    def render(self, scene: Scene, progress=None) -> np.ndarray:
        """(h, w, 4) uint8, row 0 at the bottom."""
        backend = self.backend
        backend.prepare(self.source, scene)
        if self.watch is not None:
            self.owner = np.full((scene.height, scene.width), -1, np.int32)
        for i, obj in enumerate(scene.objects):
            _progress(progress, f"interpreter: {obj.mesh.name} ({i + 1}/{len(scene.objects)}, "
                                f"{obj.mesh.triangle_count} triangles)")
            state = scene.fixed_function_state(obj)
            attrs = scene.object_attributes(obj)
            backend.set_uniforms(scene.object_uniforms(obj, state))
            before = backend.framebuffer.color.copy() if self.watch is not None else None
            backend.draw(state, attrs, len(attrs["gl_Vertex"]), "GL_TRIANGLES")
            if before is not None:
                self.owner[np.any(backend.framebuffer.color != before, axis=2)] = i
        if self.owner is not None:  # a draw changed the pixel's colour
            self.covered = int(np.count_nonzero(self.owner >= 0))
        else:  # a fragment passed the depth test (cleared to 1.0)
            self.covered = int(np.count_nonzero(backend.framebuffer.depth < 1.0))
        return backend.read()

    def nonfinite(self) -> "NonFinite | None":
        """Where the last frame first computed NaN or an infinity, or None."""
        from ..interp.nonfinite import inputs_involved, operation_text

        event = self.watch.first if self.watch is not None else None
        if event is None:
            return None
        compiler = event.compiler
        front = next((fe for fe in self.program.vertex_shaders + self.program.fragment_shaders
                      if fe.analysis is compiler.analysis), None)
        where = ""
        if front is not None:
            loc = front.source.location(event.node.span.start)
            where = f" at {front.source.path}:{loc.line}:{loc.column}"
        kinds = " and ".join(k for k, on in (("NaN", event.nan), ("an infinity", event.inf)) if on)
        vertex = [(fe.analysis, fe.unit) for fe in self.program.vertex_shaders]
        involved = inputs_involved(event.node, compiler.analysis, compiler.unit, vertex)
        uniforms = involved.uniforms
        if uniforms:
            names = ", ".join(f"`{u}`" for u in uniforms)
        else:
            names = "none" if involved.attributes else "none (from the inputs or constants)"
        text = (f"`{operation_text(event.node)}`{where} computes {kinds} in {event.lanes} invocations; "
                f"uniforms involved: {names}")
        if involved.attributes:
            text += "; attributes involved: " + ", ".join(f"`{a}`" for a in involved.attributes)
        return NonFinite(text, uniforms, involved.attributes)


@record
class NonFinite:
    """Where a frame of the original first computed NaN or an infinity
    (``text``), and the user uniforms and attributes that reach it."""

    text: str
    uniforms: list = field(default_factory=list)
    attributes: list = field(default_factory=list)

    def __str__(self) -> str:
        return self.text


def prepare_interpreter(vertex_text: str, fragment_text: str,
                        names=("program.vert", "program.frag"), diagnose: bool = False, options=None,
                        program=None) -> InterpreterRenderer:
    """The original program compiled once for the interpreter (front end,
    analysis, closures); ``.render(scene)`` draws a frame.  ``program``: the
    :class:`glslx.program.Program` of the texts, when built already."""
    return InterpreterRenderer(vertex_text, fragment_text, names, diagnose, options, program)


def render_interpreter(vertex_text: str, fragment_text: str, scene: Scene, progress=None,
                       names=("program.vert", "program.frag"), options=None) -> np.ndarray:
    """The original program on the interpreter: (h, w, 4) uint8, row 0 at the bottom."""
    return prepare_interpreter(vertex_text, fragment_text, names, options=options).render(scene, progress)


class GLRenderer:
    """A program translated and linked once on ``ctx``; :meth:`render`
    draws a scene with it (clear + draw + read back) as many times as
    wanted, on :class:`glslx.gl.renderer.GLRenderer`.  The render target is
    kept between frames of the same size; :meth:`release` frees it."""

    def __init__(self, vertex_text: str, fragment_text: str, ctx=None, names=("program.vert", "program.frag"),
                 options=None, program=None):
        from ..gl.renderer import GLRenderer as Backend
        from ..program import Program

        # every configuration translated and merged; rendered in the one the options give
        self.backend = Backend(ctx, configurations="auto")
        self.ctx = self.backend.ctx
        # the translator reads the sources itself: no front end runs here
        self.source = program or Program.from_sources(
            [(names[0], vertex_text, "vertex"), (names[1], fragment_text, "fragment")], options=options,
            semantic=False)
        self.backend.build(self.source)
        self.program = self.backend.program

    def render(self, scene: Scene, progress=None) -> np.ndarray:
        """(h, w, 4) uint8, row 0 at the bottom."""
        from ..render.renderer import render_scene

        return render_scene(self.backend, self.source, scene, progress, "GL: {name} ({number}/{count})")

    def release(self):
        self.backend.close()


def prepare_gl(vertex_text: str, fragment_text: str, ctx=None,
               names=("program.vert", "program.frag"), options=None, program=None) -> GLRenderer:
    """The translation linked once on ``ctx``; ``.render(scene)`` draws a frame."""
    return GLRenderer(vertex_text, fragment_text, ctx, names, options, program)


def render_gl(vertex_text: str, fragment_text: str, scene: Scene, ctx=None, progress=None,
              names=("program.vert", "program.frag"), options=None) -> np.ndarray:
    """The translation on GL: (h, w, 4) uint8, row 0 at the bottom."""
    renderer = prepare_gl(vertex_text, fragment_text, ctx, names, options)
    try:
        return renderer.render(scene, progress)
    finally:
        renderer.release()


def write_png(path: Path, image: np.ndarray) -> None:
    """A bottom-up RGBA8 framebuffer as a PNG (top row first)."""
    from PIL import Image

    from ..gl.render import to_image

    Image.fromarray(to_image(image), "RGBA").save(path)


def verify(vertex_text: str, fragment_text: str, scene: Scene, out_dir=None,
           tolerance: Tolerance = Tolerance(), progress=None, ctx=None,
           names=("program.vert", "program.frag"), seed: int = 0, sets: int | None = None,
           options=None, program=None) -> VerifyResult:
    """Render the original with the interpreter and the translation with GL,
    compare, and (with ``out_dir``) write original/translated/diff PNGs.
    ``options``: how the sources are read (dialect, macros, includes,
    preludes: :class:`glslx.source_options.SourceOptions`); ``program``: the
    :class:`glslx.program.Program` of the two texts read so, when built
    already (both back ends render it: no front end runs again here).

    Uniforms and samplers the scene does not set get ``sets`` seeded
    sets of values (:mod:`.uniform_sets`; default
    :data:`~.uniform_sets.DEFAULT_SETS`), each rendered and compared.  The
    verdict: ``fail`` when a set whose original run stayed finite differs
    beyond the tolerance; else ``inconclusive`` when the original computed
    NaN or an infinity in some set (:mod:`glslx.interp.nonfinite`); else
    ``pass`` -- unless the original changed no pixel from the background
    in any set whose run stayed finite (every fragment discarded or of the
    background's colour, the objects outside the view): a translation that
    draws nothing would compare equal, so that is ``inconclusive`` too.  The images written are those of the set that
    decided it."""
    from ..gl.context import renderer, shared_context
    from .uniform_sets import DEFAULT_SETS, uniform_sets

    seconds = {"interpreter": 0.0, "gl": 0.0}
    outcomes = []
    try:
        ctx = ctx or shared_context()
        interp = prepare_interpreter(vertex_text, fragment_text, names, diagnose=True, options=options,
                                     program=program)
        gl = prepare_gl(vertex_text, fragment_text, ctx, names, options, program=interp.source)
        if scene.bound_attributes is None:
            scene = bind(scene, interp.source)
        chosen = uniform_sets(interp.program.uniform_types, scene, seed, DEFAULT_SETS if sets is None else sets)
        try:
            for uset in chosen or [None]:
                current = uset.apply(scene) if uset is not None else scene
                start = time.perf_counter()
                original = interp.render(current, progress)
                seconds["interpreter"] += time.perf_counter() - start
                nonfinite = interp.nonfinite()
                start = time.perf_counter()
                translated = gl.render(current, progress)
                seconds["gl"] += time.perf_counter() - start
                outcomes.append((uset, original, translated, compare(original, translated, tolerance), nonfinite,
                                 interp.owner.copy(), current, interp.covered))
        finally:
            gl.release()
    except Exception as error:  # a program either back end cannot run
        return VerifyResult(False, None, error=f"{type(error).__name__}: {error}", seconds=seconds)
    failing = [o for o in outcomes if o[4] is None and not o[3].passed]
    undefined = [o for o in outcomes if o[4] is not None]
    # a set whose original drew nothing compares two backgrounds: it tests nothing
    drawn = [o for o in outcomes if o[4] is None and o[7]]
    decided = failing[0] if failing else undefined[0] if undefined else drawn[0] if drawn else outcomes[0]
    verdict = FAIL if failing else INCONCLUSIVE if undefined or not drawn else PASS
    unassigned = _never_assigned_reads(interp.source)
    if verdict == FAIL and unassigned:
        # the original's own result is undefined: a difference says nothing about the translation
        verdict = INCONCLUSIVE
    uset, original, translated, comparison, _, owner, current, covered = decided
    result = VerifyResult(verdict == PASS, comparison, original, translated, renderer(ctx), seconds=seconds,
                          verdict=verdict, uniform_sets=chosen, decided_by=uset, covered=covered,
                          nonfinite={(o[0].index if o[0] else 0): f"{_set_name(o[0])}: {o[4]}" for o in undefined})
    result.never_assigned = unassigned if verdict == INCONCLUSIVE and failing else []
    unbound = set(scene.unbound_attributes or ())
    result.unbound_involved = sorted({a for o in undefined for a in o[4].attributes if a in unbound})
    result.other_nonfinite = any(o[4].uniforms or not unbound.intersection(o[4].attributes) for o in undefined)
    if verdict == FAIL:
        result.where = where_it_differs(original, translated, tolerance, owner, current, uset)
    if out_dir is not None:
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        for kind, image in (("original", original), ("translated", translated), ("diff", comparison.diff)):
            path = out / f"{kind}.png"
            write_png(path, image)
            result.images[kind] = path
    return result


def _set_name(uset) -> str:
    return f"uniform set {uset.index} (--seed {uset.seed})" if uset is not None else "the scene's uniforms"


def where_it_differs(original, translated, tolerance: Tolerance, owner, scene: Scene, uset) -> str:
    """The objects (by the interpreter's image), the pixel region (origin at
    the bottom left, as GL reads pixels) and the uniform set of the pixels
    over the tolerance."""
    d = np.abs(original.astype(np.int16) - translated.astype(np.int16))
    over = np.any(d > tolerance.threshold, axis=2)
    if not over.any():
        return _set_name(uset)
    ys, xs = np.nonzero(over)
    counts = np.bincount(owner[over] + 1, minlength=len(scene.objects) + 1)
    parts = [f"{scene.objects[i - 1].mesh.name} #{i} ({n} px)" if i else f"background ({n} px)"
             for i, n in sorted(enumerate(counts), key=lambda item: -item[1]) if n]
    return (f"{', '.join(parts)}; pixels x {xs.min()}..{xs.max()}, y {ys.min()}..{ys.max()} "
            f"(origin bottom left); {_set_name(uset)}")


def stderr_progress(text: str) -> None:
    print(f"glslx verify: {text}", file=sys.stderr, flush=True)
