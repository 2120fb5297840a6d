"""The GL back end: translated programs rendered by a real driver.

A legacy program is translated (:func:`glslx.translate.translate`) for the
context's core version, built with moderngl on a headless EGL context
(:mod:`.context`: Mesa llvmpipe on a plain machine, the vendor driver on a
GPU machine), fed the values of the legacy state its interface manifest
lists (:mod:`.legacy_state`, from the
:class:`~glslx.render.state.FixedFunctionState` both back ends share) and drawn into an RGBA8 framebuffer (:mod:`.render`).
:mod:`.backend` is the program/framebuffer pair the piglit runner drives
(:mod:`glslx.shader_test.gl_backend`); :mod:`.moderngl_helper` is the application
helper behind :func:`glslx.moderngl.program`.

Importing this package imports nothing heavy; the modules below import
numpy and moderngl, and the lint path never loads them.
"""
