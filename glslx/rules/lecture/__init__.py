"""The lecture rules (``W001``-``W006``): positions, normals and the Lambert term.

They come from a computer-graphics lecture on legacy GLSL ("a position in
space, communicated as a varying, should be a vec3, not a vec4"; the normal
matrix; "the maximum of the Lambert cosine and zero"; location -1 for a
uniform that does not exist) and are built on :mod:`glslx.rules.dataflow`.
"""
