"""What both back ends share: the fixed-function state, primitive assembly,
uniform paths, and the :class:`~glslx.render.renderer.Renderer` protocol.

* :mod:`.state` -- :class:`~glslx.render.state.FixedFunctionState`, the
  legacy GL state (matrices, lights, material, fog, clip planes, point
  size) a draw runs under; the interpreter reads it directly, the GL back
  end feeds it to the translation's uniforms;
* :mod:`.assembly` -- primitive assembly (OpenGL 2.1 §2.6.1);
* :mod:`.uniforms` -- uniform paths (``a[2].b``) and setting them;
* :mod:`.renderer` -- the ``Renderer`` protocol (``prepare(program,
  scene)``, ``draw(...)``, ``read()``) that the interpreter's renderer
  (:class:`glslx.interp.renderer.InterpreterRenderer`) and the GL back
  end's (:class:`glslx.gl.renderer.GLRenderer`) implement, and which
  verify and bench drive; the piglit runners sit side by side in
  :mod:`glslx.shader_test` (``runner.py`` and ``gl_backend.py``).

Importing this package imports nothing heavy; its modules import numpy.
"""
