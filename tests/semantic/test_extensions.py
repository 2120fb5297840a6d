"""The ``#extension`` directive and the extensions legacy and WebGL code enables.

GLSL 1.10 §3.3: "The initial state of the compiler is as if the directive
``#extension all : disable`` was issued"; "Directives that occur later
override those seen earlier"; ``disable`` behaves "as if the extension
extension_name is not part of the language definition".  Each extension's
own specification names the types, functions and variables it adds and the
stages that have them.
"""

from __future__ import annotations

from glslx.frontend import run_front_end
from glslx.source import SourceFile
from glslx.syntax.pp_extensions import enabled_extensions, warned_extensions
from glslx.version import Version

from .test_basics import assert_clean

RECT = "uniform sampler2DRect s;\nvoid main() { gl_FragColor = texture2DRect(s, vec2(1.0)); }\n"


def all_errors(text: str, stage: str = "fragment") -> list[str]:
    front = run_front_end(SourceFile("t.frag", text), stage)
    return [d.code for d in front.diagnostics if d.is_error]


# -- GL_ARB_texture_rectangle without a directive ---------------------------------

def test_rectangle_textures_need_no_directive_in_110_and_120():
    # ARB_texture_rectangle issue 15: written before #extension existed, the
    # extension needs no directive (Mesa and ANGLE accept such shaders).
    for version in ("110", "120"):
        assert all_errors(f"#version {version}\n" + RECT) == []
    assert all_errors(RECT) == []


def test_rectangle_textures_disabled_by_their_directive_are_rejected():
    errors = all_errors("#version 110\n#extension GL_ARB_texture_rectangle : disable\n" + RECT)
    assert errors, "sampler2DRect after `disable` must be an error"


def test_a_disabled_rectangle_type_says_which_extension_to_enable():
    front = run_front_end(SourceFile("t.frag", "#version 110\n#extension GL_ARB_texture_rectangle : disable\n" + RECT),
                          "fragment")
    reserved = [d for d in front.diagnostics if d.code == "S003"]
    assert reserved and "#extension GL_ARB_texture_rectangle : enable" in (reserved[0].help or "")


def test_rectangle_textures_disabled_by_all_disable_are_rejected():
    # piglit glsl-1.10 compiler test: `#extension all: disable` then sampler2DRect fails.
    assert all_errors("#version 110\n#extension all : disable\n" + RECT)


def test_rectangle_textures_are_not_in_es_100_without_a_directive():
    assert all_errors("#version 100\nprecision mediump float;\n" + RECT)


# -- behaviours, in order ---------------------------------------------------------

V110, V100 = Version(110, "desktop"), Version(100, "es")


class _D:
    def __init__(self, name, behavior):
        self.name, self.behavior = name, behavior


def test_a_later_directive_overrides_an_earlier_one():
    ext = "GL_ARB_shader_texture_lod"
    assert ext in enabled_extensions([_D(ext, "require")], V110)
    assert ext not in enabled_extensions([_D(ext, "enable"), _D(ext, "disable")], V110)
    assert ext in enabled_extensions([_D(ext, "disable"), _D(ext, "warn")], V110)


def test_all_disable_turns_off_what_was_enabled_before_it():
    ext = "GL_OES_standard_derivatives"
    assert enabled_extensions([_D(ext, "enable"), _D("all", "disable")], V100) == frozenset()


def test_all_warn_enables_every_supported_extension_with_warnings():
    enabled = enabled_extensions([_D("all", "warn")], V100)
    assert "GL_OES_standard_derivatives" in enabled and "GL_EXT_frag_depth" in enabled
    assert "GL_OES_standard_derivatives" in warned_extensions([_D("all", "warn")], V100)
    assert not warned_extensions([_D("all", "warn"), _D("GL_EXT_frag_depth", "enable")], V100) & {"GL_EXT_frag_depth"}


def test_derivatives_need_their_extension_in_es_100():
    # ES 1.00 §8.8 / OES_standard_derivatives: dFdx, dFdy, fwidth exist only
    # when the extension is enabled, and only in fragment shaders.
    body = "varying vec2 v;\nvoid main() { gl_FragColor = vec4(dFdx(v.x)); }\n"
    head = "#version 100\nprecision mediump float;\n"
    assert "E076" in all_errors(head + body)
    assert_clean(head.replace("\n", "\n#extension GL_OES_standard_derivatives : enable\n", 1) + body)


# -- built-in variables and constants behind an extension ---------------------------

ES_HEAD = "#version 100\nprecision mediump float;\n"


def _with(ext: str) -> str:
    return f"#version 100\n#extension {ext} : enable\nprecision mediump float;\n"


def test_frag_depth_ext_exists_only_with_its_extension_and_in_fragment_shaders():
    # EXT_frag_depth: "gl_FragDepthEXT" is a fragment-shader output of the extension.
    body = "void main() { gl_FragDepthEXT = 0.5; gl_FragColor = vec4(1.0); }\n"
    assert all_errors(ES_HEAD + body)
    assert all_errors(_with("GL_EXT_frag_depth") + body) == []
    assert all_errors(_with("GL_EXT_frag_depth") + "void main() { gl_FragDepthEXT = 0.5; gl_Position = vec4(0.0); }\n",
                      stage="vertex")


def test_ext_draw_buffers_raises_gl_max_draw_buffers_in_es_100():
    # ES 1.00: gl_MaxDrawBuffers is 1; EXT_draw_buffers makes it MAX_DRAW_BUFFERS_EXT (4 taken).
    body = "void main() { gl_FragData[3] = vec4(1.0); }\n"
    assert "E112" in all_errors(ES_HEAD + body)
    assert all_errors(_with("GL_EXT_draw_buffers") + body) == []


def test_external_image_sampler_needs_its_extension():
    body = "uniform samplerExternalOES v;\nvoid main() { gl_FragColor = texture2D(v, vec2(0.5)); }\n"
    assert all_errors(ES_HEAD + body)
    assert all_errors(_with("GL_OES_EGL_image_external") + body) == []


def test_texture_array_types_and_lookups_need_their_extension_in_110():
    body = "uniform sampler2DArray a;\nvoid main() { gl_FragColor = texture2DArray(a, vec3(0.5)); }\n"
    assert all_errors("#version 110\n" + body)
    assert all_errors("#version 110\n#extension GL_EXT_texture_array : enable\n" + body) == []


def test_rectangle_gradient_lookups_come_with_shader_texture_lod():
    body = ("uniform sampler2DRect r;\nvoid main() { gl_FragColor = "
            "texture2DRectGradARB(r, vec2(1.0), vec2(1.0), vec2(1.0)); }\n")
    assert all_errors("#version 110\n" + body)
    assert all_errors("#version 110\n#extension GL_ARB_shader_texture_lod : require\n" + body) == []


def _warnings(text: str, stage: str = "fragment") -> list[str]:
    front = run_front_end(SourceFile("t.frag", text), stage)
    return [d.code for d in front.diagnostics if not d.is_error]


def test_warn_behaves_as_enable_and_warns_at_each_use():
    # GLSL 1.10 §3.3 "warn: ... except issue warnings on any detectable use".
    text = ("#version 100\n#extension GL_OES_standard_derivatives : warn\nprecision mediump float;\n"
            "varying vec2 v;\nvoid main() { gl_FragColor = vec4(dFdx(v.x), dFdy(v.y), 0.0, 1.0); }\n")
    assert all_errors(text) == []
    assert _warnings(text).count("E400") == 2
    assert "E400" not in _warnings(text.replace(": warn", ": enable"))


def test_warn_on_an_extension_type_and_variable():
    text = ("#version 100\n#extension all : warn\nprecision mediump float;\nuniform samplerExternalOES v;\n"
            "void main() { gl_FragDepthEXT = 0.5; gl_FragColor = texture2D(v, vec2(0.5)); }\n")
    assert all_errors(text) == []
    assert _warnings(text).count("E400") == 3


def test_an_extension_whose_additions_are_not_checked_is_said_at_its_directive(monkeypatch):
    # Every known extension is checked now; the mechanism stays for the next one.
    from glslx.semantic import checker
    from glslx.syntax import pp_extensions

    text = "#extension GL_ARB_draw_buffers : require\nvoid main() { gl_Position = vec4(0.0); }\n"
    assert "E401" not in _warnings(text, "vertex")
    monkeypatch.setattr(checker, "FEATURES_NOT_IMPLEMENTED", {"GL_ARB_draw_buffers": "everything"})
    assert "E401" in _warnings(text, "vertex")
    assert "E401" not in _warnings(text.replace("require", "disable"), "vertex")
    assert pp_extensions.FEATURES_NOT_IMPLEMENTED == {}
