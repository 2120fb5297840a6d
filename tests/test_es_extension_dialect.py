"""Files without #version that enable a GLSL ES extension are ES 1.00; an
extension of the other dialect says why it is refused; P083 with include
directories says the directive is still required.

GLSL ES 1.00 §3.4: "Shaders that do not include a #version directive will be
treated as targeting version 1.00"; GLSL 1.10 §3.3: "... version 1.10".
"""

import os
import re

from test_sources import codes, run, write  # the dialect tests' helpers

from glslx import api
from glslx.source_options import SourceOptions

# the glslsandbox / ISF / WebGL header: the precision line is inactive when
# the file is read as desktop GLSL, the extension line is not
SANDBOX_FRAG = """\
#ifdef GL_ES
precision mediump float;
#endif
#extension GL_OES_standard_derivatives : enable
uniform vec2 resolution;
void main() { gl_FragColor = vec4(fwidth(gl_FragCoord.xy / resolution), 0.0, 1.0); }
"""
PLAIN_VERT = """\
attribute vec4 position;
void main() { gl_Position = position; }
"""
PAGES = os.path.join(os.path.dirname(__file__), "..", "glslx", "docs", "codes", "P.md")


# -- detection ---------------------------------------------------------------


def test_a_gl_es_guarded_header_with_an_es_extension_is_read_as_es_with_a_note_naming_the_extension():
    front = api.parse(SANDBOX_FRAG, "sandbox.frag", "fragment")
    assert front.version.is_es and front.version.number == 100
    found = api.check(SANDBOX_FRAG, "sandbox.frag", "fragment")
    assert "P045" not in codes(found)
    note = next(d for d in found if d.code == "P080")
    assert note.severity.name == "NOTE"
    assert "`GL_OES_standard_derivatives` is a GLSL ES extension: read as GLSL ES 1.00" in note.message
    start = SANDBOX_FRAG.index("GL_OES_standard_derivatives")
    assert (note.span.start, note.span.end) == (start, start + len("GL_OES_standard_derivatives"))


def test_every_es_only_extension_is_evidence_and_a_desktop_one_is_not():
    for name in ("GL_OES_standard_derivatives", "GL_EXT_shader_texture_lod", "GL_EXT_frag_depth",
                 "GL_EXT_draw_buffers", "GL_OES_texture_3D", "GL_OES_EGL_image_external"):
        text = f"#extension {name} : enable\nvoid main() {{ gl_FragColor = vec4(1.0); }}\n"
        assert api.parse(text, "e.frag", "fragment").version.is_es, name
    for name in ("GL_ARB_shader_texture_lod", "GL_FOO_bar"):
        text = f"#extension {name} : enable\nvoid main() {{ gl_FragColor = vec4(1.0); }}\n"
        assert not api.parse(text, "d.frag", "fragment").version.is_es, name


def test_disabling_an_es_extension_is_no_evidence_of_es():
    text = "#extension GL_OES_standard_derivatives : disable\nvoid main() { gl_FragColor = vec4(1.0); }\n"
    front = api.parse(text, "d.frag", "fragment")
    assert str(front.version) == "110" and "P080" not in codes(front.diagnostics)


def test_an_es_extension_in_inactive_text_is_no_evidence_of_es():
    text = "#ifdef GL_ES\n#extension GL_OES_standard_derivatives : enable\n#endif\nvoid main() {}\n"
    assert str(api.parse(text, "d.frag", "fragment").version) == "110"


def test_a_precision_statement_is_still_named_first_when_both_are_there():
    text = "precision mediump float;\n#extension GL_OES_standard_derivatives : enable\nvoid main() {}\n"
    note = next(d for d in api.check(text, "w.frag", "fragment") if d.code == "P080")
    assert "`precision` is a GLSL ES precision qualifier" in note.message


def test_default_version_wins_over_the_extension_evidence():
    options = SourceOptions.build(default_version="110")
    found = api.check(SANDBOX_FRAG, "sandbox.frag", "fragment", options)
    assert "P080" not in codes(found)
    assert str(api.parse(SANDBOX_FRAG, "sandbox.frag", "fragment", options).version) == "110"


def test_the_partner_stage_follows_a_fragment_shader_detected_by_its_extension(tmp_path, capsys):
    vert, frag = write(tmp_path, "s.vert", PLAIN_VERT), write(tmp_path, "s.frag", SANDBOX_FRAG)
    code, out, _ = run(["check", "--no-cache", "--output-format", "concise", vert, frag], capsys)
    assert "P045" not in out and "L042" not in out, out
    assert f"{vert}:1:1: note: P080 no #version: read as GLSL ES 1.00, as {frag} of the same program is" in out
    assert "`GL_OES_standard_derivatives` is a GLSL ES extension: read as GLSL ES 1.00" in out


def test_translate_reads_the_guarded_header_as_es(tmp_path, capsys):
    frag = write(tmp_path, "s.frag", SANDBOX_FRAG)
    code, out, err = run(["translate", "--no-synthesize", frag, "-o", str(tmp_path / "out")], capsys)
    assert code == 0, out + err
    assert "P045" not in out + err
    translated = open(tmp_path / "out" / "s.frag").read()
    # read as ES 1.00, where GL_ES is defined: the guard is the source's active branch
    assert "#ifdef GL_ES" not in translated and "precision mediump float;" in translated
    assert "GL_OES_standard_derivatives" not in translated and "fwidth(" in translated


# -- P045 / P042 say which dialect the extension belongs to ---------------------


def test_p045_on_a_desktop_reading_says_the_extension_is_es_and_how_to_read_the_file_as_es():
    options = SourceOptions.build(default_version="110")
    warning = next(d for d in api.check(SANDBOX_FRAG, "sandbox.frag", "fragment", options) if d.code == "P045")
    assert warning.message == ("`GL_OES_standard_derivatives` is a GLSL ES extension; this file is read as "
                               "desktop GLSL 1.10 (no #version), where dFdx, dFdy and fwidth are core")
    assert "#version 100" in warning.help and "--default-version 100" in warning.help
    assert "spelling" not in warning.help


def test_p042_under_an_explicit_desktop_version_names_the_version():
    text = "#version 120\n#extension GL_EXT_frag_depth : require\nvoid main() { gl_FragDepth = 0.5; }\n"
    error = next(d for d in api.check(text, "d.frag", "fragment") if d.code == "P042")
    assert error.message == ("`GL_EXT_frag_depth` is a GLSL ES extension; this file is desktop GLSL 1.20 "
                             "(#version 120), where gl_FragDepth is core")
    assert "remove the directive" in error.help


def test_p045_on_an_es_file_says_a_desktop_extension_is_desktop_and_names_its_es_counterpart():
    text = "#version 100\n#extension GL_ARB_shader_texture_lod : enable\nvoid main() {}\n"
    warning = next(d for d in api.check(text, "e.frag", "fragment") if d.code == "P045")
    assert warning.message == ("`GL_ARB_shader_texture_lod` is a desktop GLSL extension; this file is "
                               "GLSL ES 1.00 (#version 100)")
    assert "GL_EXT_shader_texture_lod" in warning.help


def test_p045_on_an_unknown_name_still_asks_for_the_spelling():
    text = "#extension GL_FOO_bar : enable\nvoid main() {}\n"
    warning = next(d for d in api.check(text, "u.frag", "fragment") if d.code == "P045")
    assert warning.message == "extension `GL_FOO_bar` is not supported" and "spelling" in warning.help


def _page(code):
    text = open(PAGES, encoding="utf-8").read()
    return text.split(f"## {code} ", 1)[1].split("\n## ", 1)[0]


def test_the_p045_page_recommends_no_name_that_glslx_rejects_where_it_recommends_it():
    page = _page("P045")
    example = re.search(r"```glsl fragment\n(.*?)```", page, re.S).group(1)
    assert "P045" in codes(api.check(example, "p.frag", "fragment"))
    fix = page.split("**Fix.**", 1)[1]
    recommended = re.findall(r"`(GL_\w+)` in (GLSL ES|desktop GLSL)", fix)
    assert recommended
    for name, dialect in recommended:
        version = "100" if dialect == "GLSL ES" else "120"
        text = f"#version {version}\n#extension {name} : enable\nvoid main() {{}}\n"
        assert not {"P042", "P045"} & set(codes(api.check(text, "r.frag", "fragment"))), (name, dialect)
        assert name != re.search(r"#extension (\w+)", example).group(1)


# -- P083 with include directories ------------------------------------------------


def test_p083_with_include_directories_says_the_directive_is_required_and_shows_the_line(tmp_path, capsys):
    write(tmp_path, "inc/common.glsl", "float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }\n")
    frag = write(tmp_path, "main.frag",
                 '#version 120\n#include "common.glsl"\nvoid main() { gl_FragColor = vec4(luma(vec3(0.5))); }\n')
    code, out, _ = run(["check", "--no-cache", "-I", str(tmp_path / "inc"), frag], capsys)
    assert code == 1  # still an error, as glslangValidator's
    assert "error[P083]" in out and "also with include directories given" in out
    assert "add the line `#extension GL_GOOGLE_include_directive : require` after `#version`" in out
    assert "as glslangValidator requires it" in out


def test_p083_without_include_directories_keeps_its_message(tmp_path):
    text = '#include "common.glsl"\nvoid main() {}\n'
    error = next(d for d in api.check(text, str(tmp_path / "m.frag"), "fragment") if d.code == "P083")
    assert error.message == "#include needs `#extension GL_GOOGLE_include_directive : require`"
    assert "include directories" not in error.help


def test_the_program_every_consumer_takes_reads_both_stages_as_es():
    # verify, shader-test, translate and the API build their shaders through Program
    from glslx.program import Program

    program = Program.from_sources([("s.vert", PLAIN_VERT, "vertex"), ("s.frag", SANDBOX_FRAG, "fragment")])
    assert [str(front.version) for front in program.shaders] == ["100 es", "100 es"]
    assert not [d for front in program.shaders for d in front.diagnostics if d.code == "P045"]
