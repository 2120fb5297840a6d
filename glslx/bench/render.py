"""Rendering a method over a scene on one back end, program built once.

A *frame* is what an application pays per picture: clear the framebuffer,
draw every object (its fixed-function state and vertex data prepared
beforehand, as vertex arrays would be), and read the pixels back.  The
program is compiled once per back end, outside the frames.

Back ends: ``interp32`` / ``interp64`` -- the numpy interpreter running the
legacy program with float32 / float64 arithmetic; ``gl`` -- its
translation on the headless GL context (Mesa llvmpipe here, the vendor
driver on a GPU machine; :func:`backend_series` names the series after
``GL_RENDERER``).
"""

from __future__ import annotations

import numpy as np

from .methods import Method, facet_normal_attributes

BACKENDS = ("interp32", "interp64", "gl")


def backend_series(backend: str, renderer: str = "") -> str:
    """``gl`` becomes ``gl-gpu`` when GL_RENDERER names NVIDIA, ``gl-llvmpipe``
    on Mesa's llvmpipe, ``gl-<first word>`` otherwise."""
    if backend != "gl":
        return backend
    low = renderer.lower()
    if "nvidia" in low:
        return "gl-gpu"
    if "llvmpipe" in low:
        return "gl-llvmpipe"
    return "gl-" + (low.split()[0] if low.split() else "unknown")


def draw_list(scene, method: Method, attributes_hook=None) -> list:
    """(state, attributes, count) per object of a verify scene."""
    out = []
    for obj in scene.objects:
        attrs = obj.mesh.unindexed()
        if method.facet_normals:
            attrs = facet_normal_attributes(attrs)
        if attributes_hook is not None:
            attrs = attributes_hook(attrs)
        out.append((scene.fixed_function_state(obj), attrs, len(attrs["gl_Vertex"])))
    return out


class InterpreterRenderer:
    def __init__(self, method: Method, dtype=np.float32, sources=None):
        from ..frontend import run_front_end
        from ..interp.pipeline import LinkedProgram
        from ..source import SourceFile
        from ..verify.run import _set_interp_uniforms

        texts = sources or method.sources()
        fronts = []
        for name, text, stage in zip(method.names, texts, ("vertex", "fragment")):
            fe = run_front_end(SourceFile(name, text), stage)
            errors = [d for d in fe.diagnostics if d.is_error]
            if errors or fe.analysis is None:
                raise ValueError(f"{name} does not compile: {errors[0].message if errors else 'no analysis'}")
            fronts.append(fe)
        self.program = LinkedProgram([fronts[0]], [fronts[1]], float_dtype=dtype)
        _set_interp_uniforms(self.program, method.uniforms)
        self.renderer = f"numpy interpreter ({np.dtype(dtype).name})"

    def frame(self, scene, draws) -> np.ndarray:
        from ..interp.pipeline import Framebuffer, draw

        fb = Framebuffer(scene.width, scene.height)
        fb.clear(scene.background)
        for state, attrs, count in draws:
            draw(self.program, fb, state, attrs, count, "GL_TRIANGLES")
        return np.round(np.clip(fb.color, 0, 1) * 255).astype(np.uint8)

    def close(self):
        pass


class GLRenderer:
    def __init__(self, method: Method, ctx=None, sources=None):
        from ..gl.backend import GLProgram
        from ..gl.context import renderer, shared_context

        self.ctx = ctx or shared_context()
        texts = sources or method.sources()
        self.program = GLProgram(self.ctx, [(method.names[0], texts[0], "vertex"),
                                            (method.names[1], texts[1], "fragment")])
        self.program.reset_uniforms()
        for name, values in method.uniforms.items():
            self.program.set_uniform(name, values)
        self.renderer = renderer(self.ctx)
        self._target = None

    def frame(self, scene, draws) -> np.ndarray:
        from ..gl.render import RenderTarget

        if self._target is None or (self._target.width, self._target.height) != (scene.width, scene.height):
            if self._target is not None:
                self._target.release()
            self._target = RenderTarget(self.ctx, scene.width, scene.height)
        target = self._target
        target.clear(scene.background, 1.0)
        for state, attrs, count in draws:
            self.program.draw(target, state, attrs, count, "GL_TRIANGLES")
        self.ctx.finish()
        target._cache = None
        return target.read_bytes().copy()

    def close(self):
        if self._target is not None:
            self._target.release()
            self._target = None


def make_renderer(method: Method, backend: str, sources=None):
    if backend == "interp32":
        return InterpreterRenderer(method, np.float32, sources)
    if backend == "interp64":
        return InterpreterRenderer(method, np.float64, sources)
    if backend == "gl":
        return GLRenderer(method, sources=sources)
    raise ValueError(f"unknown back end {backend!r}; use {', '.join(BACKENDS)}")


def render_once(method: Method, backend: str, scene, attributes_hook=None, sources=None) -> np.ndarray:
    """One image of a verify ``scene`` (RGBA8, row 0 at the bottom)."""
    renderer = make_renderer(method, backend, sources)
    try:
        return renderer.frame(scene, draw_list(scene, method, attributes_hook))
    finally:
        renderer.close()
