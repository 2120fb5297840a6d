"""The driver (Mesa) compiles and links the translation of a program whose
ES 1.00 shaders both carry ``#pragma STDGL invariant(all)``: Mesa rejects the
pragma in a GLSL 1.20+/ES 3.00 fragment shader ("pragma `invariant(all)'
cannot be used in a fragment shader"), and glslang, which ignores pragmas,
does not; so this is checked on GL itself."""

from __future__ import annotations

import pytest

import glslx
from glslx.gl.context import shared_context

TARGETS = ("330 core", "410 core", "450 core", "300 es")
VS = "#pragma STDGL invariant(all)\nattribute vec2 aPos;\nvoid main() { gl_Position = vec4(aPos, 0.0, 1.0); }\n"
FS = "#pragma STDGL invariant(all)\nprecision mediump float;\nvoid main() { gl_FragColor = vec4(1.0, 0.5, 0.25, 1.0); }\n"


@pytest.mark.parametrize("target", TARGETS)
def test_translation_of_invariant_all_in_both_stages_links_on_the_driver(target):
    ctx = shared_context()
    if target.endswith("core") and ctx.version_code < int(target.split()[0]):
        pytest.fail(f"the GL context ({ctx.version_code}) cannot compile GLSL {target}")
    result = glslx.translate({"a.vert": VS, "a.frag": FS}, target)
    assert result.ok, [(d.code, d.message) for d in result.diagnostics]
    # raises moderngl.Error with the driver's log when it rejects a stage
    program = ctx.program(vertex_shader=result.sources["a.vert"], fragment_shader=result.sources["a.frag"])
    program.release()
