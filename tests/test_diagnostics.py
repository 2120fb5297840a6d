"""Spans, locations and the two renderings of a diagnostic."""

from __future__ import annotations

from glslx.diagnostics import Diagnostic, DiagnosticSink, Label, Severity, render_concise, render_full
from glslx.source import Expansion, LineDirective, SourceFile, Span

TEXT = "varying vec2 vUv;\nvoid main() {\n\tgl_FragColor = vec4(vUv, 0.0, 1.0);\n}\n"


def test_location_is_one_based_line_and_column():
    source = SourceFile("a.frag", TEXT)
    offset = TEXT.index("vUv")
    location = source.location(offset)
    assert (location.line, location.column) == (1, 14)


def test_line_directive_renumbers_following_lines():
    source = SourceFile("a.frag", "a\nb\nc\nd\n")
    source.line_directives.append(LineDirective(offset=4, line=50, source=3))
    assert source.location(0).line == 1
    location = source.location(6)  # "d", two lines after the directive's line
    assert (location.line, location.physical_line, location.source) == (51, 4, 3)


def test_concise_rendering_is_path_line_col_severity_code_message():
    source = SourceFile("blur.frag", TEXT)
    start = TEXT.index("vUv")
    diagnostic = Diagnostic("L002", Severity.ERROR, "varying `vUv` is vec2 here", Span(start, start + 3), source)
    assert render_concise(diagnostic) == "blur.frag:1:14: error: L002 varying `vUv` is vec2 here"


def test_full_rendering_has_snippet_carets_labels_and_help():
    vertex = SourceFile("blur.vert", "varying vec3 vUv;\n")
    fragment = SourceFile("blur.frag", TEXT)
    start = TEXT.index("vUv")
    diagnostic = Diagnostic(
        "L002", Severity.ERROR, "varying `vUv` is vec2 in fragment, vec3 in vertex",
        Span(start, start + 3), fragment,
        labels=[Label(Span(13, 16), "vertex declaration", vertex)],
        help="declare it with one type in both stages",
    )
    assert render_full(diagnostic).splitlines() == [
        "error[L002]: varying `vUv` is vec2 in fragment, vec3 in vertex",
        " --> blur.frag:1:14",
        "  |",
        "1 | varying vec2 vUv;",
        "  |              ^^^",
        " ::: blur.vert:1:14",
        "  |",
        "1 | varying vec3 vUv;",
        "  |              --- vertex declaration",
        "  = help: declare it with one type in both stages",
    ]


def test_carets_keep_tabs_aligned():
    source = SourceFile("a.frag", TEXT)
    start = TEXT.index("gl_FragColor")
    text = render_full(Diagnostic("E001", Severity.ERROR, "m", Span(start, start + 12), source))
    assert "  | \t^^^^^^^^^^^^" in text.splitlines()


def test_macro_expansion_is_noted_with_its_definition():
    text = "#define BAD 1 +\nfloat f = BAD;\n"
    source = SourceFile("m.frag", text)
    use = text.index("BAD;")
    expansion = Expansion("BAD", Span(8, 11), Span(use, use + 3))
    diagnostic = Diagnostic("S001", Severity.ERROR, "syntax error", Span(use, use + 3, expansion), source)
    assert "  = note: in expansion of macro `BAD` (defined at m.frag:1:9)" in render_full(diagnostic)


def test_hostile_lines_render_bounded_and_printable():
    source = SourceFile("x.frag", "\x01" * 10_000 + "\n")
    rendered = render_full(Diagnostic("S002", Severity.ERROR, "bad", Span(0, 10_000), source))
    assert max(len(line) for line in rendered.splitlines()) < 300
    assert "\x01" not in rendered


def test_sink_collects_everything_up_to_its_limit():
    sink = DiagnosticSink(SourceFile("a", ""), limit=3)
    for _ in range(5):
        sink.error("E001", Span(0, 0), "m")
    assert len(sink.items) == 3 and sink.truncated and sink.has_errors


def test_snippets_of_one_diagnostic_share_the_widest_gutter_and_the_arrow_lines_up():
    text = "".join(f"float v{n};\n" for n in range(1, 13))
    source = SourceFile("many.frag", text)
    start_of = {n: text.index(f"v{n};") for n in (8, 12)}
    diagnostic = Diagnostic("L053", Severity.NOTE, "too many", Span(start_of[12], start_of[12] + 3), source,
                            [Label(Span(start_of[8], start_of[8] + 2), "here")], help="fewer")
    assert render_full(diagnostic).splitlines() == [
        "note[L053]: too many",
        "  --> many.frag:12:7",
        "   |",
        "12 | float v12;",
        "   |       ^^^",
        "   |",
        " 8 | float v8;",
        "   |       -- here",
        "   = help: fewer",
    ]


def test_a_diagnostic_on_a_file_with_no_text_shows_no_empty_snippet():
    # X020: a file whose stage is unknown is not read, so there is no line to show.
    diagnostic = Diagnostic("X020", Severity.ERROR, "cannot tell the stage of notes.txt", Span(0, 0),
                            SourceFile("notes.txt", ""), help="pass --stage")
    assert render_full(diagnostic).splitlines() == [
        "error[X020]: cannot tell the stage of notes.txt",
        " --> notes.txt:1:1",
        "  = help: pass --stage",
    ]
