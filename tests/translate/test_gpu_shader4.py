"""GL_EXT_gpu_shader4 translated onto GLSL 1.30+ core (330/410/450) and ES 3.00.

GLSL 1.30 made the extension's additions core under their final names:
``uint`` for "unsigned int", ``out`` for a fragment shader's ``varying out``,
``flat in``/``flat out`` for ``flat varying``, the overloaded ``textureOffset
textureGrad texelFetch textureSize ...`` for ``texture2DOffset
texture2DGrad texelFetch2D textureSize2D ...``, ``trunc`` for ``truncate``;
the directive goes.  ES 3.00 has most of it, not ``noperspective``, 1D,
rectangle or buffer textures, or a fragment ``gl_PrimitiveID``: M004.  Each
translation passes glslx's self-check and, where installed, glslangValidator.
"""

from __future__ import annotations

import shutil
import subprocess

import pytest

from glslx.translate import translate

ON = "#version 110\n#extension GL_EXT_gpu_shader4 : require\n"
DESKTOP = ("330 core", "410 core", "450 core")
ALL = DESKTOP + ("300 es",)

CASES = {
    "unsigned_int": (
        ON + "flat varying unsigned int v;\nuniform unsigned int w;\n"
        "void main() { unsigned int t = 1u; unsigned int u = unsigned int(2.5) + t + w + v;"
        " gl_FragColor = vec4(float(u % 3u), float(7 & 3), float(1 << 2), float(~0)); }\n",
        ALL, ["flat in uint v;", "uniform uint w;", "uint t = 1u;", "uint(2.5)"]),
    "varying_out": (
        ON + "flat varying ivec4 i;\nvarying out ivec4 color;\nvoid main() { color = i; }\n",
        ALL, ["out ivec4 color;", "flat in ivec4 i;"]),
    "lookups": (
        ON + "uniform isampler2D s;\nuniform sampler2D f;\nuniform usampler3D u;\nvarying vec2 uv;\n"
        "void main() { ivec4 a = texture2DOffset(s, uv, ivec2(1)) + texelFetch2D(s, ivec2(0), 0);"
        " vec4 b = texture2DProjGradOffset(f, vec3(uv, 1.0), vec2(0.0), vec2(0.0), ivec2(-1));"
        " ivec2 n = textureSize2D(f, 0); uvec4 c = texelFetch3DOffset(u, ivec3(0), 0, ivec3(1));"
        " gl_FragColor = vec4(a) + b + vec4(n, 0, 0) + vec4(c) + vec4(truncate(uv.x)); }\n",
        ALL, ["textureOffset(s, uv, ivec2(1))", "texelFetch(s, ivec2(0), 0)", "textureProjGradOffset(f,",
              "textureSize(f, 0)", "texelFetchOffset(u,", "trunc(uv.x)"]),
    "shadow_offset": (
        ON + "uniform sampler2DShadow d;\nvarying vec3 p;\n"
        "void main() { gl_FragColor = shadow2DOffset(d, p, ivec2(1)) + shadow2DLodOffset(d, p, 0.0, ivec2(1)); }\n",
        ALL, ["vec4(vec3(textureOffset(d, p, ivec2(1))), 1.0)", "vec4(vec3(textureLodOffset(d, p, 0.0, ivec2(1))), 1.0)"]),
    "rect_and_1d": (
        ON + "uniform isampler2DRect r;\nuniform usampler1D o;\nuniform samplerBuffer b;\n"
        "void main() { gl_FragColor = vec4(texelFetch2DRect(r, ivec2(1))) + vec4(texture1DProjOffset(o, vec2(0.5), 1))"
        " + texelFetchBuffer(b, 3) + vec4(float(textureSizeBuffer(b))); }\n",
        DESKTOP, ["texelFetch(r, ivec2(1))", "textureProjOffset(o, vec2(0.5), 1)", "texelFetch(b, 3)", "textureSize(b)"]),
    "interpolation": (
        ON + "noperspective varying float t;\ncentroid noperspective varying vec2 c;\n"
        "void main() { gl_FragColor = vec4(t, c, 1.0); }\n",
        DESKTOP, ["noperspective in float t;", "noperspective centroid in vec2 c;"]),
    "ids": (
        ON + "attribute vec4 pos;\nattribute ivec2 cell;\nflat varying int id;\n"
        "void main() { id = gl_VertexID + gl_InstanceID + cell.x; gl_Position = pos; }\n",
        ALL, ["in ivec2 cell;", "flat out int id;", "gl_VertexID + gl_InstanceID"]),
}


def _cases():
    for name, (source, targets, lines) in CASES.items():
        for target in targets:
            yield pytest.param(name, source, target, lines, id=f"{name}-{target}")


@pytest.mark.parametrize("name, source, target, lines", list(_cases()))
def test_gpu_shader4_maps_onto_the_core_language(name, source, target, lines, tmp_path):
    stage = "vertex" if name == "ids" else "fragment"
    file = "a.vert" if stage == "vertex" else "a.frag"
    result = translate([(file, source, stage)], target, synthesize=False)
    assert result.ok, [f"{d.code} {d.message}" for d in result.diagnostics]
    text = result.sources[file]
    for line in lines:
        assert line in text, f"{line!r} not in the {target} translation:\n{text}"
    for legacy in ("GL_EXT_gpu_shader4", "unsigned", "varying", "texture2DOffset", "texelFetch2D", "textureSize2D",
                   "truncate", "shadow2D"):
        assert legacy not in text, f"{legacy!r} left in the {target} translation:\n{text}"
    validator = shutil.which("glslangValidator")
    if validator:
        path = tmp_path / file
        path.write_text(text)
        done = subprocess.run([validator, str(path)], capture_output=True, text=True)
        assert done.returncode == 0, done.stdout + done.stderr


def test_varying_out_is_a_fragment_output_of_the_manifest():
    result = translate([("a.frag", CASES["varying_out"][0], "fragment")], "330 core", synthesize=False)
    outputs = result.manifest["stages"]["fragment"]["outputs"]
    assert [o["name"] for o in outputs] == ["color"]
    assert outputs[0]["type"] == "ivec4" and "glBindFragDataLocation" in outputs[0]["legacy"]


def test_a_plain_fragment_out_under_the_extension_is_an_output_too():
    # piglit's open-coded-bitfieldReverse: `out vec4 piglit_fragcolor;` in a
    # 1.20 shader with the extension, which Mesa takes as `varying out`.
    source = ("#version 120\n#extension GL_EXT_gpu_shader4 : require\nout vec4 c;\nuniform unsigned int v;\n"
              "void main() { c = vec4(float(v >> 1)); }\n")
    result = translate([("a.frag", source, "fragment")], "330 core", synthesize=False)
    assert result.ok, [f"{d.code} {d.message}" for d in result.diagnostics]
    assert "out vec4 c;" in result.sources["a.frag"] and "uniform uint v;" in result.sources["a.frag"]
    assert [o["name"] for o in result.manifest["stages"]["fragment"]["outputs"]] == ["c"]


@pytest.mark.parametrize("source, what", [
    (CASES["rect_and_1d"][0], "rectangle textures"),
    (CASES["interpolation"][0], "noperspective"),
    (ON + "void main() { gl_FragColor = vec4(float(gl_PrimitiveID)); }\n", "gl_PrimitiveID"),
    (ON + "varying out vec4 a;\nvarying out vec4 b;\nvoid main() { a = vec4(1.0); b = a; }\n", "layout(location)"),
    (ON + "uniform usamplerBuffer b;\nvoid main() { gl_FragColor = vec4(texelFetchBuffer(b, 0)); }\n",
     "buffer textures"),
])
def test_what_es_300_lacks_is_m004(source, what):
    result = translate([("a.frag", source, "fragment")], "300 es", synthesize=False)
    assert not result.ok
    found = [d for d in result.diagnostics if d.code == "M004"]
    assert found and any(what in d.message for d in found), [f"{d.code} {d.message}" for d in result.diagnostics]


def test_the_array_shadow_offset_needs_glsl_430():
    # GLSL 1.30-4.20 have no textureOffset on sampler2DArrayShadow (glslang:
    # "TextureOffset does not support sampler2DArrayShadow : version <= 420").
    source = ON + "uniform sampler2DArrayShadow s;\nvoid main() { gl_FragColor = shadow2DArrayOffset(s, vec4(0.5), ivec2(1)); }\n"
    result = translate([("a.frag", source, "fragment")], "330 core", synthesize=False)
    assert [d.code for d in result.diagnostics if d.is_error] == ["M004"]
    assert translate([("a.frag", source, "fragment")], "450 core", synthesize=False).ok


@pytest.mark.piglit
def test_piglit_gpu_shader4_compiler_tests_translate_for_330_core():
    """Every test of piglit's ext_gpu_shader4 compiler suite translates (and
    passes the self-check) for 330 core, but the two whose lookup 330 lacks."""
    from glslx.piglit import compiler_tests, piglit_root

    root = piglit_root()
    if root is None:
        pytest.skip("piglit is not installed")
    trees = [t for t in ("tests/spec/ext_gpu_shader4", "generated_tests/spec/ext_gpu_shader4") if (root / t).is_dir()]
    tests = [t for t in compiler_tests(root, *trees) if t.stage in ("vertex", "fragment")]
    assert len(tests) >= 1000
    failed = {}
    for test in tests:
        file = "a.vert" if test.stage == "vertex" else "a.frag"
        result = translate([(file, test.text, test.stage)], "330 core", synthesize=True)
        if not result.ok:
            failed[test.path.name] = sorted({d.code for d in result.diagnostics if d.is_error})
    assert failed == {"tex-shadow2DArrayOffset-sampler2DArrayShadow-vec4.frag": ["M004"],
                      "tex-shadow2DArrayOffset-sampler2DArrayShadow-vec4.vert": ["M004"]}
