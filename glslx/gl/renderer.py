"""The GL back end's renderer (the :class:`glslx.render.renderer.Renderer`
protocol): the program translated and linked once on the headless context
(:class:`~glslx.gl.backend.GLProgram`), frames drawn into an RGBA8
:class:`~glslx.gl.render.RenderTarget` kept between frames of one size.
"""

from __future__ import annotations

import numpy as np

from ..interp.texture import scene_textures
from ..render.uniforms import same_uniforms


class GLRenderer:
    """``ctx``: the moderngl context (default: the process's shared one);
    ``configurations``: as :func:`glslx.translate.translate` takes them
    (``"auto"``: every configuration translated and merged, rendered in the
    one the source options give)."""

    def __init__(self, ctx=None, configurations=None):
        from .context import renderer, shared_context

        self.ctx = ctx or shared_context()
        self.configurations = configurations
        self.name = renderer(self.ctx)
        self.source = None  # the glslx.program.Program built
        self.program = None  # its glslx.gl.backend.GLProgram
        self.target = None
        self.textures = None
        self._uniforms = None  # the uniforms set last

    def build(self, program) -> None:
        """Translate and link ``program`` (a :class:`glslx.program.Program`,
        read with its own source options) unless it is the one built."""
        from .backend import GLProgram

        if program is self.source:
            return
        self.program = GLProgram(self.ctx, [(s.source.path, s.source.text, s.stage) for s in program.shaders],
                                 options=program.options, configurations=self.configurations)
        self.source = program
        self._uniforms = None

    def prepare(self, program, scene) -> None:
        from .render import RenderTarget

        self.build(program)
        uniforms = dict(getattr(scene, "uniforms", None) or {})
        if not same_uniforms(uniforms, self._uniforms):  # a reused program keeps no other frame's values
            self.program.reset_uniforms()
            for name, values in uniforms.items():
                self.program.set_uniform(name, values)
            self._uniforms = uniforms
        self.textures = scene_textures(scene)
        if self.target is not None and (self.target.width, self.target.height) != (scene.width, scene.height):
            self.close()
        if self.target is None:
            self.target = RenderTarget(self.ctx, scene.width, scene.height)
        self.target.clear(scene.background, 1.0)

    def set_uniforms(self, uniforms: dict) -> None:
        """Set ``uniforms`` (path -> numbers) for the draws that follow (an
        object's engine matrices), the others as they are."""
        for name, values in uniforms.items():
            self.program.set_uniform(name, values)

    def draw(self, state, attributes: dict, count: int, mode: str = "GL_TRIANGLES") -> None:
        self.program.draw(self.target, state, attributes, count, mode, self.textures)

    def read(self) -> np.ndarray:
        self.ctx.finish()
        self.target.invalidate()
        return self.target.read_bytes().copy()

    def close(self) -> None:
        if self.target is not None:
            self.target.release()
            self.target = None
