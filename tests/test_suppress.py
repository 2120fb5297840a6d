"""Inline suppressions: ``glslx:`` directives and ``noqa`` in comments."""

from __future__ import annotations

import pytest

from glslx.cli import main
from glslx.diagnostics import Diagnostic, Severity
from glslx.source import LineDirective, SourceFile, Span
from glslx.suppress import CODES, apply_suppressions, comments

TABLE = {"W007": ("bool-uniform", ""), "E102": ("operand-not-numeric", ""), **CODES}


def at_line(source: SourceFile, line: int, code: str = "W007") -> Diagnostic:
    start = source.line_starts[line - 1]
    return Diagnostic(code, Severity.WARNING, "m", Span(start, start + 1), source)


def run(text: str, found: list[tuple[int, str]], **kw) -> tuple[list[tuple[int, str]], int, list[Diagnostic]]:
    source = SourceFile("s.frag", text)
    kept, silenced = apply_suppressions(source, [at_line(source, n, c) for n, c in found], table=TABLE, **kw)
    lines = [(source.physical_line_col(d.span.start)[0], d.code) for d in kept]
    return lines, silenced, kept


def test_comments_are_found_and_slashes_inside_block_comments_are_not_line_comments():
    text = "a; /* x // y */ b; // z\n/* multi\nline */ // w\n"
    assert [(c.text, c.block) for c in comments(text)] == [(" x // y ", True), (" z", False), (" multi\nline ", True), (" w", False)]


def test_a_backslash_newline_continues_a_line_comment():
    assert [c.text for c in comments("// a \\\n b\nc // d")] == [" a \\\n b", " d"]


def test_ignore_silences_the_named_codes_on_its_line_only():
    lines, silenced, _ = run("x; // glslx: ignore[W007]\ny;\n", [(1, "W007"), (1, "E102"), (2, "W007")])
    assert (lines, silenced) == ([(1, "E102"), (2, "W007")], 1)


def test_codes_may_be_rule_names_and_several():
    lines, silenced, _ = run("x; // glslx: ignore[bool-uniform, E102]\n", [(1, "W007"), (1, "E102")])
    assert (lines, silenced) == ([], 2)


def test_ignore_next_line_silences_the_following_line():
    lines, _, _ = run("// glslx: ignore-next-line[W007]\nx;\ny;\n", [(2, "W007"), (3, "W007")])
    assert lines == [(3, "W007")]


def test_disable_and_enable_bound_a_region():
    text = "a;\n// glslx: disable[W007]\nb;\nc;\n// glslx: enable[W007]\nd;\n"
    lines, silenced, _ = run(text, [(1, "W007"), (3, "W007"), (4, "W007"), (6, "W007")])
    assert (lines, silenced) == ([(1, "W007"), (6, "W007")], 2)


def test_disable_without_enable_runs_to_the_end_of_the_file():
    lines, _, _ = run("a;\n// glslx: disable[W007]\nb;\nc;", [(4, "W007")])
    assert lines == []


def test_a_region_of_several_codes_ends_each_where_it_is_enabled():
    text = "// glslx: disable[W007, E102]\na;\n// glslx: enable[W007]\nb;\n"
    lines, _, _ = run(text, [(2, "W007"), (2, "E102"), (4, "W007"), (4, "E102")])
    assert lines == [(4, "W007")]


def test_file_ignore_silences_a_code_everywhere():
    lines, _, _ = run("a;\nb;\n// glslx: file-ignore[W007]\n", [(1, "W007"), (2, "W007"), (2, "E102")])
    assert lines == [(2, "E102")]


def test_noqa_with_codes_and_bare_noqa():
    lines, _, _ = run("a; // noqa: W007\nb; // NOQA\nc; // noqa:W007\n", [(1, "W007"), (1, "E102"), (2, "E102"), (3, "W007")])
    assert lines == [(1, "E102")]


def test_a_directive_may_follow_prose_after_a_second_slash_pair_and_take_trailing_text():
    text = "a; // set with glUniform1i // glslx: ignore[W007] -- by the app\nb; /* glslx: ignore[W007] */\n"
    lines, _, _ = run(text, [(1, "W007"), (2, "W007")])
    assert lines == []


def test_noqa_inside_prose_is_not_a_directive():
    lines, _, _ = run("a; // this is not noqa\nb; // noqaxyz\n", [(1, "W007")])
    assert lines == [(1, "W007")]


def test_matching_uses_the_physical_line_not_the_line_directive():
    source = SourceFile("s.frag", "#line 100\nx; // glslx: ignore[W007]\n", [LineDirective(0, 100, None)])
    assert source.location(source.line_starts[1]).line != 2
    kept, silenced = apply_suppressions(source, [at_line(source, 2)], table=TABLE)
    assert (kept, silenced) == ([], 1)


def test_an_unused_suppression_is_reported_at_the_comment():
    lines, _, kept = run("a; // glslx: ignore[W007]\nb; // noqa\n", [])
    assert lines == [(1, "W090"), (2, "W090")]
    assert "W007 (bool-uniform)" in kept[0].message and "noqa" in kept[1].message
    assert kept[0].source.slice(kept[0].span) == "glslx: ignore[W007]"


def test_only_the_unused_codes_of_a_suppression_are_reported():
    _, _, kept = run("a; // glslx: ignore[W007, E102]\n", [(1, "W007")])
    assert [d.code for d in kept] == ["W090"] and "E102" in kept[0].message and "W007" not in kept[0].message


def test_suppressions_of_unselected_or_impossible_codes_are_not_reported_as_unused():
    text = "a; // glslx: ignore[W007]\n"
    assert run(text, [], is_enabled=lambda code: code != "W007")[0] == []
    assert run(text, [], report_unused=lambda code: code != "W007")[0] == []


def test_unknown_codes_are_reported_with_a_close_match():
    lines, _, kept = run("a; // glslx: ignore[W07, bool-uniformz]\n", [])
    assert lines == [(1, "W091"), (1, "W091")]
    assert "`W07`" in kept[0].message and "W007" in kept[0].message
    assert "bool-uniform" in kept[1].message


@pytest.mark.parametrize("comment", ["// glslx: ignor[W007]", "// glslx: ignore W007", "// glslx: ignore[]",
                                     "// glslx: ignore[W007", "// noqa:"])
def test_malformed_directives_are_reported(comment):
    lines, _, _ = run(f"a; {comment}\n", [(1, "W007")])
    assert lines == [(1, "W007"), (1, "W092")]


def test_enable_without_disable_is_reported():
    lines, _, _ = run("// glslx: enable[W007]\n", [])
    assert lines == [(1, "W093")]


def test_the_suppressions_own_findings_obey_file_ignore_and_selection():
    assert run("a; // noqa\n// glslx: file-ignore[W090]\n", [])[0] == []
    assert run("a; // noqa\n", [], is_enabled=lambda code: code != "W090")[0] == []


def test_diagnostics_of_other_files_are_not_suppressed():
    source = SourceFile("s.frag", "a; // noqa\n")
    other = SourceFile("t.frag", "a;\n")
    kept, silenced = apply_suppressions(source, [at_line(other, 1)], table=TABLE)
    assert silenced == 0 and [d.code for d in kept] == ["W007", "W090"]


def test_the_check_command_applies_suppressions(tmp_path, capsys):
    path = tmp_path / "s.frag"
    path.write_text("uniform bool a; // glslx: ignore[W007]\nuniform bool b;\nvoid main() { gl_FragColor = vec4(float(a || b)); }\n")
    assert main(["check", "--output-format", "concise", "--no-summary", "--extend-select", "W007", str(path)]) == 1
    assert capsys.readouterr().out.splitlines() == [
        f"{path}:2:14: warning: W007 `b` is a `uniform bool`: set it with glUniform1i"]


@pytest.mark.parametrize("comment", ["// glslx: ignore[bool-uniform]", "// glslx: ignore[W007]", "// noqa: W007",
                                     "// glslx: ignore-next-line[W007]", "// glslx: file-ignore[bool-uniform]"])
def test_a_suppression_of_the_opt_in_rule_is_not_unused_while_the_rule_is_not_selected(tmp_path, capsys, comment):
    # W007 is opt-in: a comment that silences it stays right for whoever selects it, so it is not nagged
    # about as unused (W090) under the default selection -- nor where the rule is selected and silenced
    path = tmp_path / "s.frag"
    line = f"{comment}\nuniform bool a;" if "next-line" in comment or "file-" in comment else f"uniform bool a; {comment}"
    path.write_text(f"{line}\nvoid main() {{ gl_FragColor = vec4(float(a)); }}\n")
    assert main(["check", "--output-format", "concise", "--no-summary", "--no-cache", str(path)]) == 0
    assert capsys.readouterr().out == ""
    assert main(["check", "--output-format", "concise", "--no-summary", "--no-cache", "--extend-select", "W007",
                 str(path)]) == 0
    assert capsys.readouterr().out == ""


def test_an_unused_suppression_of_the_opt_in_rule_is_reported_once_the_rule_is_selected(tmp_path, capsys):
    path = tmp_path / "s.frag"
    path.write_text("uniform float a; // glslx: ignore[W007]\nvoid main() { gl_FragColor = vec4(a); }\n")
    assert main(["check", "--output-format", "concise", "--no-summary", "--no-cache", str(path)]) == 0
    assert main(["check", "--output-format", "concise", "--no-summary", "--no-cache", "--extend-select", "W007",
                 str(path)]) == 1
    assert " W090 unused suppression: no W007 (bool-uniform)" in capsys.readouterr().out


def test_unused_rule_suppressions_are_not_reported_in_files_with_errors(tmp_path, capsys):
    path = tmp_path / "s.frag"
    path.write_text("uniform bool a; // glslx: ignore[W007]\nvoid main() { gl_FragColor = vec4(1.0) }\n")
    main(["check", "--output-format", "concise", "--no-summary", "--extend-select", "W007", str(path)])
    assert [line.split(": ")[2].split()[0] for line in capsys.readouterr().out.splitlines()] == ["S001"]


_INCLUDING = ('#version 120\n#extension GL_GOOGLE_include_directive : require\n#include "k.glsl"\n'
              'void main() { gl_FragColor = vec4(f()); }\n')


@pytest.mark.parametrize("comment", ["// glslx: ignore[W007]", "// noqa: W007", "// noqa"])
def test_a_suppression_inside_an_included_file_silences_its_line(tmp_path, capsys, comment):
    (tmp_path / "a.frag").write_text(_INCLUDING)
    (tmp_path / "k.glsl").write_text(f"uniform bool flag; {comment}\nuniform bool other;\n"
                                     "float f() { return flag || other ? 1.0 : 0.0; }\n")
    assert main(["check", "--output-format", "concise", "--no-summary", "--no-link", "--extend-select", "W007",
                 str(tmp_path / "a.frag")]) == 1
    assert capsys.readouterr().out.splitlines() == [
        f"{tmp_path / 'k.glsl'}:2:14: warning: W007 `other` is a `uniform bool`: set it with glUniform1i"]


def test_an_included_files_suppressions_are_its_own_not_the_including_files(tmp_path, capsys):
    (tmp_path / "a.frag").write_text(_INCLUDING.replace('#include "k.glsl"', '#include "k.glsl" // noqa: W007'))
    (tmp_path / "k.glsl").write_text("// glslx: file-ignore[W001]\nuniform bool flag;\n"
                                     "float f() { return flag ? 1.0 : 0.0; }\n")
    main(["check", "--output-format", "concise", "--no-summary", "--no-link", "--extend-select", "W007",
          str(tmp_path / "a.frag")])
    out = capsys.readouterr().out
    # the including line's noqa does not reach into k.glsl (it is reported as unused there), and
    # k.glsl's own unused file-ignore is not reported: other shaders include it too
    assert "k.glsl:2:14: warning: W007" in out and "a.frag:3:" in out and "W090" in out
    assert "k.glsl:1:" not in out
