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
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .compare import Comparison, Tolerance, compare
from .scene import Scene


PASS, FAIL, INCONCLUSIVE = "pass", "fail", "inconclusive"


@dataclass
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

    def __post_init__(self):
        if not self.verdict:
            self.verdict = PASS if self.passed else FAIL

    def summary(self) -> str:
        if self.error:
            return f"error: {self.error}"
        verdict = self.verdict.upper()
        text = f"{verdict}: {self.comparison.summary()} (tolerance {self.comparison.tolerance})"
        if self.verdict == INCONCLUSIVE:
            text += "\n  " + "\n  ".join(self.nonfinite.values())
            text += ("\n  the original program's result is undefined there, so the images say nothing about "
                     "the translation: set these uniforms in the scene ([uniforms]) or try another --seed")
        if self.verdict == FAIL and self.where:
            text += f"\n  differs: {self.where}"
        return text


def _progress(callback, text):
    if callback is not None:
        callback(text)


def _interp_program(vertex_text: str, fragment_text: str, names=("program.vert", "program.frag"), options=None):
    """The original program for the interpreter; the same one-file program
    (:mod:`glslx.conventions`) as both stages is read once per stage build."""
    from ..frontend import align_program_dialect, run_front_end
    from ..interp.pipeline import LinkedProgram
    from ..source import SourceFile

    from ..gl.backend import one_file_program
    from ..source_options import SourceOptions

    items = [(names[0], vertex_text, "vertex"), (names[1], fragment_text, "fragment")]
    one_file = one_file_program(items)
    builds = {b.stage: b.defines for b in one_file[2].builds} if one_file else {}
    fronts = []
    for name, text, stage in items:
        here = (options or SourceOptions()).merged(SourceOptions(defines=builds[stage])) if one_file else options
        fronts.append(run_front_end(SourceFile(name, text), stage, options=here))
    fronts = align_program_dialect(fronts, lambda front: options)
    for fe in fronts:
        errors = [d for d in fe.diagnostics if d.is_error]
        if errors or fe.analysis is None:
            raise ValueError(f"{fe.source.path} does not compile: {errors[0].message if errors else 'no analysis'}")
    return LinkedProgram([fronts[0]], [fronts[1]])


def _interp_textures(scene: Scene) -> dict:
    from ..interp.texture import Texture

    return {t.unit: Texture("2D", [np.asarray(t.image, float)[None]], min_filter=t.filter, mag_filter=t.filter,
                            wrap=["repeat"] * 3) for t in scene.textures}


def _set_interp_uniforms(program, uniforms: dict) -> None:
    from ..shader_test.commands import uniform_path
    from ..shader_test.execute import _set_path

    for name, values in uniforms.items():
        path = uniform_path(name)
        if path[0] in program.uniforms:
            t = program.uniform_types[path[0]]
            program.uniforms[path[0]] = _set_path(program.uniforms[path[0]], t, path[1:], list(values))


class InterpreterRenderer:
    """A program compiled once for the interpreter; :meth:`render` draws a
    scene with it (clear + draw + read back) as many times as wanted.

    With ``diagnose`` (what verify uses; timings leave it off), every
    operation checks for NaN and infinities while it runs
    (:mod:`glslx.interp.nonfinite`); after a frame :meth:`nonfinite`
    says where the first one came from, and ``owner`` holds, per pixel, the
    index of the scene object drawn last on it (-1: background)."""

    def __init__(self, vertex_text: str, fragment_text: str, names=("program.vert", "program.frag"),
                 diagnose: bool = False, options=None):
        from ..interp.nonfinite import Watch, watching

        self.watch = Watch() if diagnose else None
        with watching(self.watch):
            self.program = _interp_program(vertex_text, fragment_text, names, options)
        self._framebuffer = None
        self.owner = None

    def _framebuffer_for(self, width: int, height: int):
        """The framebuffer of this size (holding the RGBA8 levels), kept
        between frames; every frame clears it."""
        from ..interp.pipeline import Framebuffer

        fb = self._framebuffer
        if fb is None or (fb.width, fb.height) != (width, height):
            fb = self._framebuffer = Framebuffer(width, height, levels=True)
        return fb

    def render(self, scene: Scene, progress=None) -> np.ndarray:
        """(h, w, 4) uint8, row 0 at the bottom."""
        from ..interp.nonfinite import watching
        from ..interp.pipeline import draw

        program = self.program
        _set_interp_uniforms(program, scene.uniforms)
        textures = _interp_textures(scene)
        fb = self._framebuffer_for(scene.width, scene.height)
        fb.clear(scene.background)
        if self.watch is not None:
            self.watch.reset()
            self.owner = np.full((scene.height, scene.width), -1, np.int32)
        with watching(self.watch):
            for i, obj in enumerate(scene.objects):
                _progress(progress, f"interpreter: {obj.mesh.name} ({i + 1}/{len(scene.objects)}, "
                                    f"{obj.mesh.triangle_count} triangles)")
                attrs = obj.mesh.unindexed()
                before = fb.color.copy() if self.watch is not None else None
                draw(program, fb, scene.fixed_function_state(obj), attrs, len(attrs["gl_Vertex"]), "GL_TRIANGLES",
                     textures)
                if before is not None:
                    self.owner[np.any(fb.color != before, axis=2)] = i
        return fb.color.copy()  # the RGBA8 levels, as GL reads them back

    def nonfinite(self) -> str | None:
        """Where the last frame first computed NaN or an infinity, or None."""
        from ..interp.nonfinite import operation_text, uniforms_involved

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
        uniforms = uniforms_involved(event.node, compiler.analysis, compiler.unit)
        names = ", ".join(f"`{u}`" for u in uniforms) if uniforms else "none (from the inputs or constants)"
        return (f"`{operation_text(event.node)}`{where} computes {kinds} in {event.lanes} invocations; "
                f"uniforms involved: {names}")


def prepare_interpreter(vertex_text: str, fragment_text: str,
                        names=("program.vert", "program.frag"), diagnose: bool = False, options=None) -> InterpreterRenderer:
    """The original program compiled once for the interpreter (front end,
    analysis, closures); ``.render(scene)`` draws a frame."""
    return InterpreterRenderer(vertex_text, fragment_text, names, diagnose, options)


def render_interpreter(vertex_text: str, fragment_text: str, scene: Scene, progress=None,
                       names=("program.vert", "program.frag"), options=None) -> np.ndarray:
    """The original program on the interpreter: (h, w, 4) uint8, row 0 at the bottom."""
    return prepare_interpreter(vertex_text, fragment_text, names, options).render(scene, progress)


class GLRenderer:
    """A program translated and linked once on ``ctx``; :meth:`render`
    draws a scene with it (clear + draw + read back) as many times as
    wanted.  The render target is kept between frames of the same size;
    :meth:`release` frees it."""

    def __init__(self, vertex_text: str, fragment_text: str, ctx=None, names=("program.vert", "program.frag"),
                 options=None):
        from ..gl.backend import GLProgram
        from ..gl.context import shared_context

        self.ctx = ctx or shared_context()
        # every configuration translated and merged; rendered in the one the options give
        self.program = GLProgram(self.ctx, [(names[0], vertex_text, "vertex"), (names[1], fragment_text, "fragment")],
                                 options=options, configurations="auto")
        self._target = None
        self._target_size = None

    def _target_for(self, width: int, height: int):
        from ..gl.render import RenderTarget

        if self._target is not None and self._target_size != (width, height):
            self.release()
        if self._target is None:
            self._target = RenderTarget(self.ctx, width, height)
            self._target_size = (width, height)
        return self._target

    def render(self, scene: Scene, progress=None) -> np.ndarray:
        """(h, w, 4) uint8, row 0 at the bottom."""
        from ..interp.texture import Texture

        program = self.program
        program.reset_uniforms()
        for name, values in scene.uniforms.items():
            program.set_uniform(name, values)
        textures = {t.unit: Texture("2D", [np.asarray(t.image, float)[None]], min_filter=t.filter,
                                    mag_filter=t.filter, wrap=["repeat"] * 3) for t in scene.textures}
        target = self._target_for(scene.width, scene.height)
        target.clear(scene.background, 1.0)
        for i, obj in enumerate(scene.objects):
            _progress(progress, f"GL: {obj.mesh.name} ({i + 1}/{len(scene.objects)})")
            attrs = obj.mesh.unindexed()
            program.draw(target, scene.fixed_function_state(obj), attrs, len(attrs["gl_Vertex"]),
                         "GL_TRIANGLES", textures)
        self.ctx.finish()
        return target.read_bytes().copy()

    def release(self) -> None:
        if self._target is not None:
            self._target.release()
            self._target = None


def prepare_gl(vertex_text: str, fragment_text: str, ctx=None,
               names=("program.vert", "program.frag"), options=None) -> GLRenderer:
    """The translation linked once on ``ctx``; ``.render(scene)`` draws a frame."""
    return GLRenderer(vertex_text, fragment_text, ctx, names, options)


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
           options=None) -> VerifyResult:
    """Render the original with the interpreter and the translation with GL,
    compare, and (with ``out_dir``) write original/translated/diff PNGs.
    ``options``: how the sources are read (dialect, macros, includes,
    preludes: :class:`glslx.source_options.SourceOptions`).

    Uniforms and 2D textures the scene does not set get ``sets`` seeded
    sets of values (:mod:`.uniform_sets`; default
    :data:`~.uniform_sets.DEFAULT_SETS`), each rendered and compared.  The
    verdict: ``fail`` when a set whose original run stayed finite differs
    beyond the tolerance; else ``inconclusive`` when the original computed
    NaN or an infinity in some set (:mod:`glslx.interp.nonfinite`); else
    ``pass``.  The images written are those of the set that decided it."""
    from ..gl.context import renderer, shared_context
    from .uniform_sets import DEFAULT_SETS, uniform_sets

    seconds = {"interpreter": 0.0, "gl": 0.0}
    outcomes = []
    try:
        ctx = ctx or shared_context()
        interp = prepare_interpreter(vertex_text, fragment_text, names, diagnose=True, options=options)
        gl = prepare_gl(vertex_text, fragment_text, ctx, names, options)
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
                                 interp.owner.copy(), current))
        finally:
            gl.release()
    except Exception as error:  # a program either back end cannot run
        return VerifyResult(False, None, error=f"{type(error).__name__}: {error}", seconds=seconds)
    failing = [o for o in outcomes if o[4] is None and not o[3].passed]
    undefined = [o for o in outcomes if o[4] is not None]
    decided = failing[0] if failing else undefined[0] if undefined else outcomes[0]
    verdict = FAIL if failing else INCONCLUSIVE if undefined else PASS
    uset, original, translated, comparison, _, owner, current = decided
    result = VerifyResult(verdict == PASS, comparison, original, translated, renderer(ctx), seconds=seconds,
                          verdict=verdict, uniform_sets=chosen, decided_by=uset,
                          nonfinite={(o[0].index if o[0] else 0): f"{_set_name(o[0])}: {o[4]}" for o in undefined})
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
