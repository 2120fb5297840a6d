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

from ..records import record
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


@record(frozen=True)
class _Frame:
    """What a bench frame feeds a renderer: the scene's size and background,
    the method's uniforms (set once: they do not change between frames), no
    textures."""

    width: int
    height: int
    background: tuple
    uniforms: dict
    textures: tuple = ()


class BenchRenderer:
    """A method's program built once on one back end (a
    :class:`glslx.render.renderer.Renderer`); :meth:`frame` draws the
    prepared draw list and reads the pixels back."""

    def __init__(self, method: Method, backend, sources=None, check: bool = True):
        from ..program import Program

        texts = sources or method.sources()
        self.method = method
        self.backend = backend
        self.program = Program.from_sources(list(zip(method.names, texts, ("vertex", "fragment"))), align=False,
                                            semantic=check)
        if check:
            for fe in self.program.shaders:
                errors = [d for d in fe.diagnostics if d.is_error]
                if errors or fe.analysis is None:
                    raise ValueError(f"{fe.source.path} does not compile: "
                                     f"{errors[0].message if errors else 'no analysis'}")
        backend.build(self.program)
        self.renderer = backend.name

    def frame(self, scene, draws) -> np.ndarray:
        self.backend.prepare(self.program, _Frame(scene.width, scene.height, scene.background, self.method.uniforms))
        for state, attrs, count in draws:
            self.backend.draw(state, attrs, count, "GL_TRIANGLES")
        return self.backend.read()

    def close(self):
        self.backend.close()


def make_renderer(method: Method, backend: str, sources=None):
    if backend in ("interp32", "interp64"):
        from ..interp.renderer import InterpreterRenderer

        dtype = np.float32 if backend == "interp32" else np.float64
        return BenchRenderer(method, InterpreterRenderer(dtype, levels=False), sources)
    if backend == "gl":
        from ..gl.renderer import GLRenderer

        return BenchRenderer(method, GLRenderer(), sources, check=False)
    raise ValueError(f"unknown back end {backend!r}; use {', '.join(BACKENDS)}")


def render_once(method: Method, backend: str, scene, attributes_hook=None, sources=None) -> np.ndarray:
    """One image of a verify ``scene`` (RGBA8, row 0 at the bottom)."""
    renderer = make_renderer(method, backend, sources)
    try:
        return renderer.frame(scene, draw_list(scene, method, attributes_hook))
    finally:
        renderer.close()
