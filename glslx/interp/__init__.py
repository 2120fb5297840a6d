"""The numpy interpreter: runs a legacy GLSL program for many invocations at once.

The AST and its :class:`~glslx.semantic.analysis.Analysis` are compiled once
(:mod:`.compile`) into Python closures over numpy arrays; control flow runs
SIMT-style under execution masks (:mod:`.simt`).  :mod:`.pipeline` draws
primitives through the GL rules of :mod:`.raster` (triangle set-up,
clipping), :mod:`.spans` (coverage and interpolation planes of many
triangles at once) and :mod:`.fragments` (depth test, interpolation,
fragment stage, RGBA8 writes), with fixed-function state from :mod:`.state`
and textures from :mod:`.texture`.

Importing this package imports numpy; the lint path never does.
"""
