"""The ``Renderer`` protocol: one renderer per back end, driven alike by
verify and bench.

A renderer builds a :class:`glslx.program.Program` for its back end once
(the interpreter compiles the legacy program; the GL back end translates
it and links the translation on the driver) and draws frames with it:

* :meth:`Renderer.prepare` ``(program, scene)`` begins a frame of
  ``scene``: the program built on first use (again only for another
  program), the framebuffer sized ``scene.width`` x ``scene.height`` and
  cleared to ``scene.background`` (depth 1.0), the scene's uniforms
  (``scene.uniforms``, path -> numbers: :mod:`glslx.render.uniforms`) and
  2D textures (``scene.textures``) bound;
* :meth:`Renderer.set_uniforms` ``(uniforms)`` sets uniforms (path ->
  numbers) for the draws that follow: an object's engine matrices
  (:mod:`glslx.verify.engine`);
* :meth:`Renderer.draw` ``(state, attributes, count, mode)`` draws
  ``count`` vertices of ``attributes`` (name -> (count, k) arrays) under a
  :class:`~glslx.render.state.FixedFunctionState`;
* :meth:`Renderer.read` returns the frame: (height, width, 4) uint8, row 0
  at the bottom, as ``glReadPixels`` reads an RGBA8 framebuffer back.

:func:`render_scene` is the frame verify draws: every object of a verify
scene with its own state and mesh.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable


@runtime_checkable
class Renderer(Protocol):
    #: the back end in words (``numpy interpreter (float32)``, GL_RENDERER)
    name: str

    def prepare(self, program, scene) -> None: ...

    def set_uniforms(self, uniforms: dict) -> None: ...

    def draw(self, state, attributes: dict, count: int, mode: str = "GL_TRIANGLES") -> None: ...

    def read(self): ...

    def close(self) -> None: ...


def render_scene(renderer: Renderer, program, scene, progress=None, label: str = ""):
    """One frame of a verify ``scene``: prepare, draw every object with its
    fixed-function state and mesh, read back.  ``progress(text)`` hears of
    each object, in the words of ``label`` (a format with ``name``,
    ``number``, ``count`` and ``triangles``)."""
    renderer.prepare(program, scene)
    for i, obj in enumerate(scene.objects):
        if progress is not None:
            progress(label.format(name=obj.mesh.name, number=i + 1, count=len(scene.objects),
                                  triangles=obj.mesh.triangle_count))
        state = scene.fixed_function_state(obj)
        attrs = scene.object_attributes(obj)
        renderer.set_uniforms(scene.object_uniforms(obj, state))
        renderer.draw(state, attrs, len(attrs["gl_Vertex"]), "GL_TRIANGLES")
    return renderer.read()
