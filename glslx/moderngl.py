"""Legacy GLSL programs on a moderngl context: :func:`program`.

A thin re-export of :mod:`glslx.gl.moderngl_helper` (importing it imports
numpy and moderngl)::

    import glslx.moderngl
    prog = glslx.moderngl.program(ctx, vertex_shader=vs, fragment_shader=fs)
    prog.legacy.modelview = m
"""

from .gl.moderngl_helper import Legacy, LegacyProgram, program

__all__ = ["program", "LegacyProgram", "Legacy"]
