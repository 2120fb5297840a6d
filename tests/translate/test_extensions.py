"""Extensions mapped onto the target's core features (or M004 where it has none).

Each case is an extension's construct in a 1.10 or ES 1.00 shader, with the
core spelling each target must get: the translation passes glslx's own
self-check (M014 otherwise) and, where glslangValidator is installed, the
reference compiler too.
"""

from __future__ import annotations

import shutil
import subprocess

import pytest

from glslx.translate import translate

ES = "#version 100\nprecision mediump float;\n"
CASES = {
    # ARB_texture_rectangle: no directive needed in 1.10 (its issue 15); core sampler2DRect from 1.40.
    "rectangle": ("#version 110\nuniform sampler2DRect r;\nuniform sampler2DRectShadow d;\n"
                  "void main() { gl_FragColor = texture2DRect(r, vec2(3.0)) + shadow2DRectProj(d, vec4(1.0)); }\n",
                  {"330 core": ["texture(r, vec2(3.0))", "textureProj(p0, p1)"]}),
    # ARB_shader_texture_lod: the Lod names in a fragment shader, the Grad names -> textureGrad.
    "shader_texture_lod": ("#version 110\n#extension GL_ARB_shader_texture_lod : require\nuniform sampler2D t;\n"
                           "void main() { gl_FragColor = texture2DLod(t, vec2(0.5), 1.0)"
                           " + texture2DGradARB(t, vec2(0.5), vec2(0.1), vec2(0.1)); }\n",
                           {"330 core": ["textureLod(t, vec2(0.5), 1.0)", "textureGrad(t, vec2(0.5)"],
                            "300 es": ["textureLod(t, vec2(0.5), 1.0)", "textureGrad(t, vec2(0.5)"]}),
    # EXT_texture_array: the array samplers are core from 1.30 (ES 3.00: 2D arrays only).
    "texture_array": ("#version 110\n#extension GL_EXT_texture_array : enable\nuniform sampler2DArray a;\n"
                      "uniform sampler2DArrayShadow s;\n"
                      "void main() { gl_FragColor = texture2DArray(a, vec3(0.5, 0.5, 1.0)) + shadow2DArray(s, vec4(0.5)); }\n",
                      {"330 core": ["texture(a, vec3(0.5, 0.5, 1.0))"], "300 es": ["texture(a, vec3(0.5, 0.5, 1.0))"]}),
    # ARB_draw_buffers / EXT_draw_buffers: gl_FragData[i] -> one output per index.
    "arb_draw_buffers": ("#version 110\n#extension GL_ARB_draw_buffers : require\n"
                         "void main() { gl_FragData[0] = vec4(1.0); gl_FragData[1] = vec4(0.5); }\n",
                         {"330 core": ["layout(location = 1) out vec4 glx_FragData1;"]}),
    "ext_draw_buffers": (ES.replace("\n", "\n#extension GL_EXT_draw_buffers : require\n", 1)
                         + "void main() { gl_FragData[0] = vec4(1.0); gl_FragData[3] = vec4(0.5); }\n",
                         {"330 core": ["glx_FragData3 = vec4(0.5);"], "300 es": ["glx_FragData3 = vec4(0.5);"]}),
    # OES_standard_derivatives: dFdx/dFdy/fwidth are core in 3.30 and ES 3.00.
    "standard_derivatives": (ES.replace("\n", "\n#extension GL_OES_standard_derivatives : enable\n", 1)
                             + "varying vec2 uv;\nvoid main() { gl_FragColor = vec4(dFdx(uv.x), fwidth(uv.y), 0.0, 1.0); }\n",
                             {"330 core": ["dFdx(uv.x)"], "300 es": ["dFdx(uv.x)"]}),
    # EXT_shader_texture_lod: *LodEXT / *GradEXT -> textureLod / textureGrad.
    "ext_shader_texture_lod": (ES.replace("\n", "\n#extension GL_EXT_shader_texture_lod : enable\n", 1)
                               + "uniform sampler2D t;\nuniform samplerCube c;\nvoid main() { gl_FragColor = "
                               "texture2DLodEXT(t, vec2(0.5), 2.0) + textureCubeGradEXT(c, vec3(1.0), vec3(0.0), vec3(0.0)); }\n",
                               {"330 core": ["textureLod(t, vec2(0.5), 2.0)", "textureGrad(c, vec3(1.0)"],
                                "300 es": ["textureLod(t, vec2(0.5), 2.0)"]}),
    # EXT_frag_depth: gl_FragDepthEXT -> gl_FragDepth.
    "frag_depth": (ES.replace("\n", "\n#extension GL_EXT_frag_depth : enable\n", 1)
                   + "void main() { gl_FragDepthEXT = 0.25; gl_FragColor = vec4(1.0); }\n",
                   {"330 core": ["gl_FragDepth = 0.25;"], "300 es": ["gl_FragDepth = 0.25;"]}),
    # OES_texture_3D: sampler3D and texture3D* are core in ES 3.00.
    "texture_3d": (ES.replace("\n", "\n#extension GL_OES_texture_3D : enable\n", 1)
                   + "uniform sampler3D v;\nvoid main() { gl_FragColor = texture3D(v, vec3(0.5)); }\n",
                   {"330 core": ["texture(v, vec3(0.5))"], "300 es": ["texture(v, vec3(0.5))"]}),
    # OES_EGL_image_external: ES 3.00 spells it GL_OES_EGL_image_external_essl3.
    "egl_image_external": (ES.replace("\n", "\n#extension GL_OES_EGL_image_external : require\n", 1)
                           + "uniform samplerExternalOES video;\nvoid main() { gl_FragColor = texture2D(video, vec2(0.5)); }\n",
                           {"300 es": ["#extension GL_OES_EGL_image_external_essl3 : require", "texture(video, vec2(0.5))"]}),
}


def _compiles_with_glslang(text: str, tmp_path) -> None:
    validator = shutil.which("glslangValidator")
    if validator is None:  # never a silent pass: scripts/setup installs it
        pytest.fail("glslangValidator is not installed (run scripts/setup)")
    path = tmp_path / "a.frag"
    path.write_text(text)
    done = subprocess.run([validator, str(path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


def _cases():
    for name, (source, expected) in CASES.items():
        for target, lines in expected.items():
            yield pytest.param(source, target, lines, id=f"{name}-{target}")


@pytest.mark.parametrize("source, target, lines", list(_cases()))
def test_extension_maps_onto_the_target_core(source, target, lines, tmp_path):
    result = translate([("a.frag", source, "fragment")], target, synthesize=False)
    assert result.ok, [f"{d.code} {d.message}" for d in result.diagnostics]
    text = result.sources["a.frag"]
    for line in lines:
        assert line in text, f"{line!r} not in the {target} translation:\n{text}"
    for legacy in ("texture2DRect", "GradARB", "LodEXT", "GradEXT", "gl_FragDepthEXT", "texture2DArray(",
                   "#extension GL_EXT_", "#extension GL_ARB_", "#extension GL_OES_standard", "#extension GL_OES_texture_3D"):
        assert legacy not in text, f"{legacy!r} left in the {target} translation:\n{text}"
    _compiles_with_glslang(text, tmp_path)


@pytest.mark.parametrize("source, target, what", [
    (CASES["egl_image_external"][0], "330 core", "external-image sampler"),
    (CASES["rectangle"][0], "300 es", "rectangle textures"),
    ("#version 110\n#extension GL_EXT_texture_array : enable\nuniform sampler1DArray a;\n"
     "void main() { gl_FragColor = texture1DArray(a, vec2(0.5, 1.0)); }\n", "300 es", "1D array textures"),
])
def test_extension_without_a_target_equivalent_is_m004(source, target, what):
    result = translate([("a.frag", source, "fragment")], target, synthesize=False)
    assert not result.ok
    found = [d for d in result.diagnostics if d.code == "M004"]
    assert found and what in found[0].message, [f"{d.code} {d.message}" for d in result.diagnostics]


@pytest.mark.parametrize("target", ["330 core", "300 es"])
def test_a_version_line_the_source_lacked_goes_above_its_extension_lines(target, tmp_path):
    """GLSL 1.10 §3.3: "The #version directive must occur in a shader before
    anything else, except for comments and white space"; the generated
    declarations still go after the ``#extension`` lines the translation
    keeps (here the include directive's, which the engine expands)."""
    from glslx.source_options import SourceOptions

    (tmp_path / "tint.glsl").write_text("vec4 tint() { return vec4(0.5); }\n")
    source = ("// a shader without #version\n#extension GL_GOOGLE_include_directive : require\n"
              '#include "tint.glsl"\nvoid main() { gl_FragColor = tint(); }\n')
    options = SourceOptions(include_dirs=(str(tmp_path),))
    result = translate({"a.frag": source}, target, options=options)
    assert result.ok, [d.message for d in result.diagnostics if d.is_error]
    lines = result.sources["a.frag"].splitlines()
    version = next(i for i, line in enumerate(lines) if line.startswith("#version"))
    extension = next(i for i, line in enumerate(lines) if line.startswith("#extension"))
    declared = next(i for i, line in enumerate(lines) if "glx_FragColor;" in line)
    assert version < extension < declared


@pytest.mark.parametrize("target", ["330 core", "300 es"])
def test_tests_of_a_core_extension_macro_keep_the_branch_the_source_compiled(target, tmp_path):
    """GLSL ES 1.00 §3.4: a supported extension's name "is defined as a
    macro"; once the directive is dropped (the functionality is core in the
    target) no compiler promises the macro, so ``#ifdef
    GL_OES_standard_derivatives`` would switch to the fallback branch: the
    tests are written as the source evaluated them."""
    source = (ES + "#ifdef GL_OES_standard_derivatives\n#extension GL_OES_standard_derivatives : enable\n#endif\n"
              "varying float d;\nvoid main() {\n#if defined(GL_OES_standard_derivatives) && GL_EXT_frag_depth\n"
              "    float w = fwidth(d);\n#elif !defined GL_OES_standard_derivatives\n    float w = 0.5;\n#else\n"
              "    float w = 0.01;\n#endif\n#ifndef GL_OES_standard_derivatives\n    w = 1.0;\n#endif\n"
              "    gl_FragColor = vec4(w);\n}\n")
    result = translate([("a.frag", source, "fragment")], target, synthesize=False)
    assert result.ok, [f"{d.code} {d.message}" for d in result.diagnostics]
    text = result.sources["a.frag"]
    assert "GL_OES_standard_derivatives" not in text and "GL_EXT_frag_depth" not in text, text
    assert "#if 1\n#endif" in text and "#if 1 && 1\n" in text and "#elif !1\n" in text and "#if 0\n    w = 1.0;" in text
    _compiles_with_glslang(text, tmp_path)


def test_a_desktop_source_saw_no_es_extension_macro():
    source = ("#version 110\n#ifdef GL_OES_standard_derivatives\nthis is skipped on the desktop\n#endif\n"
              "void main() { gl_FragColor = vec4(1.0); }\n")
    result = translate([("a.frag", source, "fragment")], "300 es", synthesize=False)
    assert result.ok, [f"{d.code} {d.message}" for d in result.diagnostics]
    assert "#if 0\nthis is skipped" in result.sources["a.frag"]


def test_gl_frag_data_indexed_with_a_loop_index_is_refused_for_es_and_translated_for_desktop(tmp_path):
    """ES 3.00 fragment outputs take constant indices only (glslang: "variable
    indexing fragment shader output array ... not supported with this
    profile: es"): M055 instead of a translation that does not compile."""
    source = (ES.replace("\n", "\n#extension GL_EXT_draw_buffers : require\n", 1)
              + "void main() { for (int i = 0; i < 4; i++) gl_FragData[i] = vec4(float(i) / 4.0); }\n")
    refused = translate([("a.frag", source, "fragment")], "300 es", synthesize=False)
    assert not refused.ok and [d.code for d in refused.diagnostics if d.is_error] == ["M055"]
    translated = translate([("a.frag", source, "fragment")], "330 core", synthesize=False)
    assert translated.ok, [f"{d.code} {d.message}" for d in translated.diagnostics]
    _compiles_with_glslang(translated.sources["a.frag"], tmp_path)
