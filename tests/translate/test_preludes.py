"""The engine's preludes (``--prelude``) are translated with the sources:
prelude + translation compiles and links in the target."""

from __future__ import annotations

import io
import json
from contextlib import redirect_stderr, redirect_stdout

import pytest

from glslx.cli import main
from glslx.source_options import SourceOptions, for_driver
from glslx.translate import translate
from glslx.translate.validate import glslang, validate

VERT_PRELUDE = ("precision highp float;\nuniform mat4 modelViewMatrix;\nuniform mat4 projectionMatrix;\n"
                "attribute vec3 position;\nattribute vec2 uv;\n")
FRAG_PRELUDE = "precision highp float;\nuniform vec3 cameraPosition;\n"
VERT = ("varying vec2 vUv;\nvoid main() {\n    vUv = uv;\n"
        "    gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);\n}\n")
FRAG = "varying vec2 vUv;\nvoid main() { gl_FragColor = vec4(vUv, cameraPosition.x, 1.0); }\n"


def _options(name: str) -> SourceOptions:
    return SourceOptions(preludes=(("prefix.vert.glsl", VERT_PRELUDE),) if name.endswith(".vert")
                         else (("prefix.frag.glsl", FRAG_PRELUDE),))


@pytest.mark.parametrize("target", ["330 core", "300 es"])
def test_a_preludes_attributes_are_translated_into_the_prelude(target):
    result = translate({"m.vert": VERT, "m.frag": FRAG}, target, options=_options)
    assert result.ok, [d.message for d in result.diagnostics]
    prelude = result.preludes["prefix.vert.glsl"]
    assert "attribute" not in prelude and "in vec3 position;" in prelude and "in vec2 uv;" in prelude
    assert result.preludes["prefix.frag.glsl"] == FRAG_PRELUDE  # nothing to translate: as it was
    assert "position" not in result.sources["m.vert"].split("void main")[0]  # declared by the prelude only
    entries = {e["file"]: e for e in result.manifest["preludes"]}
    assert entries["prefix.vert.glsl"] == {"file": "prefix.vert.glsl", "output": "prefix.vert.glsl",
                                           "stages": ["m.vert"], "translated": True}
    assert entries["prefix.frag.glsl"]["translated"] is False


@pytest.mark.skipif(glslang() is None, reason="glslangValidator is not installed (scripts/setup installs it)")
@pytest.mark.parametrize("target", ["330 core", "300 es"])
def test_glslang_compiles_and_links_the_translation_after_its_translated_preludes(target):
    result = translate({"m.vert": VERT, "m.frag": FRAG}, target, options=_options)
    stages = [(stage, for_driver(result.sources[name], name, _options(name).with_preludes(result.preludes)))
              for stage, name in (("vertex", "m.vert"), ("fragment", "m.frag"))]
    assert "in vec3 position;" in stages[0][1]
    verdict = validate(stages)
    assert verdict.ok, verdict.detail
    legacy = [(stage, for_driver(result.sources[name], name, _options(name)))
              for stage, name in (("vertex", "m.vert"), ("fragment", "m.frag"))]
    if target == "300 es":  # glslang takes a 330 core `attribute` with a deprecation warning
        assert not validate(legacy).ok  # the legacy prelude before the translation: `attribute` is refused


def test_a_prelude_two_stages_translate_differently_is_an_error():
    shared = "varying vec2 vUv;\n"
    vert = "void main() { vUv = gl_Vertex.xy; gl_Position = gl_Vertex; }\n"
    frag = "void main() { gl_FragColor = vec4(vUv, 0.0, 1.0); }\n"
    result = translate({"m.vert": vert, "m.frag": frag}, "330 core",
                       options=SourceOptions(preludes=(("common.glsl", shared),)))
    assert not result.ok
    errors = [d for d in result.diagnostics if d.is_error]
    assert [d.code for d in errors] == ["M053"]
    assert "common.glsl translates differently for m.vert and for m.frag" in errors[0].message


def test_an_included_file_to_translate_is_still_m019(tmp_path):
    (tmp_path / "decl.glsl").write_text("attribute vec3 position;\n")
    vert = ("#version 120\n#extension GL_GOOGLE_include_directive : require\n#include \"decl.glsl\"\n"
            "void main() { gl_Position = vec4(position, 1.0); }\n")
    result = translate({str(tmp_path / "m.vert"): vert}, "330 core", options=SourceOptions())
    assert [d.code for d in result.diagnostics if d.is_error] == ["M019"]


def test_translate_writes_the_translated_preludes_next_to_the_sources(tmp_path):
    for name, text in (("m.vert", VERT), ("m.frag", FRAG), ("prefix.vert.glsl", VERT_PRELUDE),
                       ("prefix.frag.glsl", FRAG_PRELUDE)):
        (tmp_path / name).write_text(text)
    (tmp_path / "glslx.toml").write_text('[per-file-options]\n"*.vert" = { prelude = ["prefix.vert.glsl"] }\n'
                                         '"*.frag" = { prelude = ["prefix.frag.glsl"] }\n')
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        code = main(["translate", str(tmp_path / "m.vert"), str(tmp_path / "m.frag"), "-o", str(tmp_path / "out")])
    assert code == 0, err.getvalue()
    written = sorted(p.name for p in (tmp_path / "out").iterdir())
    assert written == ["interface.json", "m.frag", "m.vert", "prefix.frag.glsl", "prefix.vert.glsl"]
    assert "layout(location = 0) in vec3 position;" in (tmp_path / "out" / "prefix.vert.glsl").read_text()
    manifest = json.loads((tmp_path / "out" / "interface.json").read_text())
    assert [e["output"] for e in manifest["preludes"]] == ["prefix.vert.glsl", "prefix.frag.glsl"]
    # the original prelude is left as it is
    assert (tmp_path / "prefix.vert.glsl").read_text() == VERT_PRELUDE


def _engine_dir(tmp_path):
    for name, text in (("m.vert", VERT), ("m.frag", FRAG), ("prefix.vert.glsl", VERT_PRELUDE),
                       ("prefix.frag.glsl", FRAG_PRELUDE)):
        (tmp_path / name).write_text(text)
    (tmp_path / "glslx.toml").write_text('[per-file-options]\n"*.vert" = { prelude = ["prefix.vert.glsl"] }\n'
                                         '"*.frag" = { prelude = ["prefix.frag.glsl"] }\n')


def test_diff_and_in_place_take_the_translated_prelude_along(tmp_path):
    _engine_dir(tmp_path)
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        assert main(["translate", "--diff", str(tmp_path / "m.vert"), str(tmp_path / "m.frag")]) == 0
    assert "-attribute vec3 position;\n-attribute vec2 uv;\n+layout(location = 0) in vec3 position;" in out.getvalue()
    with redirect_stdout(io.StringIO()), redirect_stderr(err):
        assert main(["translate", "--in-place", str(tmp_path / "m.vert"), str(tmp_path / "m.frag")]) == 0
    assert "in vec3 position;" in (tmp_path / "prefix.vert.glsl").read_text()
    assert (tmp_path / "prefix.frag.glsl").read_text() == FRAG_PRELUDE  # unchanged, not rewritten
    assert (tmp_path / "m.vert").read_text().startswith("#version 330 core\n")


def test_every_configuration_reads_the_one_translated_prelude():
    vert = ("varying vec2 vUv;\nvoid main() {\n#ifdef USE_UV\n    vUv = uv;\n#else\n    vUv = vec2(0.0);\n#endif\n"
            "    gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);\n}\n")
    result = translate({"m.vert": vert, "m.frag": FRAG}, "330 core", options=_options, configurations="all")
    assert result.ok, [d.message for d in result.diagnostics]
    assert "in vec2 uv;" in result.preludes["prefix.vert.glsl"]
    assert "#ifdef USE_UV" in result.sources["m.vert"]
    if glslang() is not None:
        for macros in ("", "#define USE_UV 1\n"):
            stages = [(stage, for_driver(result.sources[name], name, _options(name).with_preludes(result.preludes))
                       .replace("#version 330 core\n", "#version 330 core\n" + macros, 1))
                      for stage, name in (("vertex", "m.vert"), ("fragment", "m.frag"))]
            verdict = validate(stages)
            assert verdict.ok, verdict.detail


def test_a_prelude_declaration_under_a_macro_is_translated_in_the_configurations_that_make_it_active():
    """three.js's prefix declares ``attribute vec4 tangent;`` under
    ``#ifdef USE_TANGENT``: the configuration with the macro translates it,
    the others leave it alone, and the one prelude serves them all."""
    prelude = VERT_PRELUDE + "#ifdef USE_TANGENT\nattribute vec4 tangent;\n#endif\n"
    vert = ("varying vec2 vUv;\nvoid main() {\n    vUv = uv;\n#ifdef USE_TANGENT\n    vUv += tangent.xy;\n#endif\n"
            "    gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);\n}\n")

    def options(name):
        return SourceOptions(preludes=(("prefix.vert.glsl", prelude),)) if name.endswith(".vert") else _options(name)

    result = translate({"m.vert": vert, "m.frag": FRAG}, "330 core", options=options, configurations="all")
    assert result.ok, [d.message for d in result.diagnostics]
    text = result.preludes["prefix.vert.glsl"]
    assert "attribute" not in text and "in vec4 tangent;" in text and "#ifdef USE_TANGENT" in text
    if glslang() is not None:
        for macros in ("", "#define USE_TANGENT 1\n"):
            stages = [(stage, for_driver(result.sources[name], name, options(name).with_preludes(result.preludes))
                       .replace("#version 330 core\n", "#version 330 core\n" + macros, 1))
                      for stage, name in (("vertex", "m.vert"), ("fragment", "m.frag"))]
            verdict = validate(stages)
            assert verdict.ok, verdict.detail


def test_a_shared_prelude_that_translates_differently_is_an_error_under_configurations_too():
    vert = "void main() {\n#ifdef A\n    vUv = gl_Vertex.xy;\n#endif\n    gl_Position = gl_Vertex;\n}\n"
    frag = "void main() { gl_FragColor = vec4(vUv, 0.0, 1.0); }\n"
    result = translate({"m.vert": vert, "m.frag": frag}, "330 core", configurations="all",
                       options=SourceOptions(preludes=(("common.glsl", "varying vec2 vUv;\n"),)))
    assert not result.ok and "M053" in {d.code for d in result.diagnostics if d.is_error}


def test_translate_to_standard_output_prints_each_translated_prelude_after_the_sources(tmp_path):
    _engine_dir(tmp_path)
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        assert main(["translate", str(tmp_path / "m.vert"), str(tmp_path / "m.frag")]) == 0
    text = out.getvalue()
    heads = [line for line in text.splitlines() if line.startswith("// ==== ")]
    assert heads == [f"// ==== {tmp_path / 'm.vert'}", f"// ==== {tmp_path / 'm.frag'}",
                     f"// ==== {tmp_path / 'prefix.vert.glsl'} (prelude)",
                     f"// ==== {tmp_path / 'prefix.frag.glsl'} (prelude)"]
    assert "layout(location = 0) in vec3 position;" in text.split("prefix.vert.glsl (prelude)")[1]
