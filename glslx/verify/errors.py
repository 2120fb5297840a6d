"""The error a verify scene raises (:mod:`glslx.verify.scene` when a scene
file cannot be used, :mod:`glslx.verify.engine` when its tables name what
the program does not declare)."""


class SceneError(ValueError):
    """A scene file that cannot be used; the message says what to fix."""
