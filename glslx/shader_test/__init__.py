"""Running piglit ``.shader_test`` files on a glslx back end (the interpreter for now)."""
