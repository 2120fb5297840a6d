"""``glslx verify``: a legacy program on the interpreter against its
translation on a real GL driver, over a scene (:mod:`.scene`), compared
within a stated tolerance (:mod:`.compare`) by :func:`.run.verify`.

Importing this package imports nothing heavy; :mod:`.run` brings in numpy,
moderngl and pillow.
"""
