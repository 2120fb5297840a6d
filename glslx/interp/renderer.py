"""The interpreter's renderer (the :class:`glslx.render.renderer.Renderer`
protocol): the legacy program compiled once for numpy, frames drawn into
an RGBA8 :class:`~glslx.interp.pipeline.Framebuffer`.

With ``diagnose`` every operation checks for NaN and infinities while it
runs (:mod:`glslx.interp.nonfinite`); ``watch`` holds what it found.
"""

from __future__ import annotations

import numpy as np

from ..render.uniforms import same_uniforms
from .texture import scene_textures
from .uniforms import set_uniforms


class InterpreterRenderer:
    """``float_dtype``: the arithmetic (float32 as GL's, or float64);
    ``levels``: the framebuffer stores the 8-bit levels (kept between
    frames of one size) rather than floats (a new one each frame)."""

    def __init__(self, float_dtype=np.float32, *, levels: bool = True, diagnose: bool = False):
        from .nonfinite import Watch

        self.float_dtype = float_dtype
        self.levels = levels
        self.watch = Watch() if diagnose else None
        self.name = f"numpy interpreter ({np.dtype(float_dtype).name})"
        self.source = None  # the glslx.program.Program built
        self.program = None  # its glslx.interp.pipeline.LinkedProgram
        self.framebuffer = None
        self.textures = None
        self._uniforms = None  # the uniforms set last

    def build(self, program) -> None:
        """Compile ``program`` (a :class:`glslx.program.Program` whose
        shaders compile) unless it is the one built."""
        from .nonfinite import watching
        from .pipeline import LinkedProgram

        if program is self.source:
            return
        with watching(self.watch):
            self.program = LinkedProgram.of(program, self.float_dtype)
        self.source = program
        self._uniforms = None

    def prepare(self, program, scene) -> None:
        from .pipeline import Framebuffer

        self.build(program)
        uniforms = dict(getattr(scene, "uniforms", None) or {})
        if not same_uniforms(uniforms, self._uniforms):  # the values of names not given stay as they were
            set_uniforms(self.program, uniforms)
            self._uniforms = uniforms
        self.textures = scene_textures(scene)
        fb = self.framebuffer
        if not self.levels or fb is None or (fb.width, fb.height) != (scene.width, scene.height):
            fb = self.framebuffer = Framebuffer(scene.width, scene.height, levels=self.levels)
        fb.clear(scene.background)
        if self.watch is not None:
            self.watch.reset()

    def set_uniforms(self, uniforms: dict) -> None:
        """Set ``uniforms`` (path -> numbers) for the draws that follow (an
        object's engine matrices), the others as they are."""
        set_uniforms(self.program, uniforms)

    def draw(self, state, attributes: dict, count: int, mode: str = "GL_TRIANGLES") -> None:
        from .nonfinite import watching
        from .pipeline import draw

        with watching(self.watch):
            draw(self.program, self.framebuffer, state, attributes, count, mode, self.textures)

    def read(self) -> np.ndarray:
        color = self.framebuffer.color
        if self.framebuffer.levels:
            return color.copy()  # the RGBA8 levels, as GL reads them back
        return np.round(np.clip(color, 0, 1) * 255).astype(np.uint8)

    def close(self) -> None:
        self.framebuffer = None
