"""``W`` rules: lint warnings, mostly the lecture's advice on legacy GLSL."""
