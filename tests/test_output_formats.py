"""Output formats (full, concise, json, json-lines, sarif, github), colour,
statistics and writing the report to a file."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest

from glslx.cli import main
from glslx.diagnostics import Applicability, Diagnostic, Edit, Fix, Label, Severity
from glslx.output import FORMATS, OutputContext, render, statistics, use_color, write_atomically
from glslx.output.sarif import document
from glslx.rules.selection import code_table
from glslx.source import SourceFile, Span

SCHEMA = json.loads((Path(__file__).parent / "data" / "sarif-schema-2.1.0.json").read_text())
SOURCE = SourceFile("shaders/lit.frag", "uniform bool lit;\nvoid main() {\n    gl_FragColor = vec4(1.0)\n}\n")
OTHER = SourceFile("shaders/lit.vert", "varying vec3 n;\n")


def diagnostics() -> list[Diagnostic]:
    return [
        Diagnostic("W007", Severity.WARNING, "`lit` is a `uniform bool`: set it with glUniform1i", Span(13, 16), SOURCE,
                   help="use glUniform1i", fix=Fix((Edit(Span(8, 12), "int"),), Applicability.DISPLAY_ONLY, "make it an int")),
        Diagnostic("S001", Severity.ERROR, "syntax error: unexpected `}`", Span(61, 62), SOURCE,
                   labels=[Label(Span(13, 14), "here, in the other stage", OTHER), Label(Span(0, 7), "declared")]),
        Diagnostic("W090", Severity.NOTE, 'a "note", with: commas\nand lines 100%', Span(0, 7), SOURCE),
    ]


CONTEXT = OutputContext(table=code_table())


def test_every_format_renders_nothing_or_an_empty_document_when_clean():
    assert {name: render(name, [], CONTEXT) for name in ("full", "concise", "json-lines", "github")} == dict.fromkeys(
        ("full", "concise", "json-lines", "github"), "")
    assert json.loads(render("json", [], CONTEXT)) == []
    assert json.loads(render("sarif", [], CONTEXT))["runs"][0]["results"] == []


def test_full_and_concise_reuse_the_diagnostic_renderers():
    full = render("full", diagnostics()[:1], CONTEXT)
    assert full.startswith("warning[W007]: `lit` is") and " --> shaders/lit.frag:1:14" in full and full.endswith("\n\n")
    concise = render("concise", diagnostics(), CONTEXT).splitlines()
    assert concise[1] == "shaders/lit.frag:4:1: error: S001 syntax error: unexpected `}`"


def test_colour_touches_only_the_severity_word_and_the_code():
    coloured = OutputContext(table=code_table(), color=True)
    line = render("concise", diagnostics()[1:2], coloured)
    assert line == "shaders/lit.frag:4:1: \x1b[1;31merror\x1b[0m: \x1b[1mS001\x1b[0m syntax error: unexpected `}`\n"
    head = render("full", diagnostics()[:1], coloured).splitlines()[0]
    assert head == "\x1b[1;33mwarning\x1b[0m[\x1b[1mW007\x1b[0m]: `lit` is a `uniform bool`: set it with glUniform1i"
    assert "\x1b" not in render("json", diagnostics(), coloured)


class Tty:
    def __init__(self, tty: bool):
        self.tty = tty

    def isatty(self):
        return self.tty


@pytest.mark.parametrize(
    "choice,tty,environ,expected",
    [
        ("auto", True, {}, True), ("auto", False, {}, False), ("auto", True, {"NO_COLOR": "1"}, False),
        ("auto", False, {"FORCE_COLOR": "1"}, True), ("auto", True, {"NO_COLOR": "1", "FORCE_COLOR": "1"}, False),
        ("auto", False, {"FORCE_COLOR": "0"}, False), ("auto", True, {"TERM": "dumb"}, False),
        ("auto", True, {"NO_COLOR": ""}, True), ("always", False, {"NO_COLOR": "1"}, True),
        ("never", True, {"FORCE_COLOR": "1"}, False),
    ],
)
def test_colour_choice_honours_no_color_and_force_color(choice, tty, environ, expected):
    assert use_color(choice, Tty(tty), environ) is expected


def test_json_has_stable_keys_physical_positions_labels_and_fix():
    records = json.loads(render("json", diagnostics(), CONTEXT))
    first, second = records[0], records[1]
    assert list(first) == ["code", "name", "severity", "message", "path", "start", "end", "labels", "help", "fix"]
    assert (first["code"], first["name"], first["severity"], first["path"]) == ("W007", "bool-uniform", "warning", "shaders/lit.frag")
    assert first["start"] == {"line": 1, "column": 14, "offset": 13} and first["end"] == {"line": 1, "column": 17, "offset": 16}
    assert first["fix"] == {"applicability": "display-only", "message": "make it an int", "edits": [
        {"start": {"line": 1, "column": 9, "offset": 8}, "end": {"line": 1, "column": 13, "offset": 12}, "content": "int"}]}
    assert second["labels"][0]["path"] == "shaders/lit.vert" and second["labels"][1]["message"] == "declared"
    assert second["help"] is None and second["fix"] is None


def test_json_lines_is_one_json_record_per_line():
    lines = render("json-lines", diagnostics(), CONTEXT).splitlines()
    assert [json.loads(line) for line in lines] == json.loads(render("json", diagnostics(), CONTEXT))


def test_sarif_validates_against_the_sarif_2_1_0_schema():
    log = json.loads(render("sarif", diagnostics(), CONTEXT))
    jsonschema.Draft4Validator(SCHEMA).validate(log)
    assert log["version"] == "2.1.0" and log["$schema"].endswith("sarif-2.1.0.json")


def test_sarif_results_point_at_rules_with_relative_forward_slash_uris():
    log = document(diagnostics(), CONTEXT)
    run = log["runs"][0]
    driver = run["tool"]["driver"]
    assert (driver["name"], driver["version"]) == ("glslx", __import__("glslx").__version__) and driver["informationUri"]
    rules = driver["rules"]
    for result in run["results"]:
        rule = rules[result["ruleIndex"]]
        assert rule["id"] == result["ruleId"]
        assert {"id", "name", "shortDescription", "fullDescription", "helpUri", "defaultConfiguration"} <= set(rule)
    warning, error, note = run["results"]
    assert (warning["level"], error["level"], note["level"]) == ("warning", "error", "note")
    location = error["locations"][0]["physicalLocation"]
    assert location["artifactLocation"]["uri"] == "shaders/lit.frag"
    assert location["region"] == {"startLine": 4, "startColumn": 1, "endLine": 4, "endColumn": 2}
    related = error["relatedLocations"]
    assert related[0]["physicalLocation"]["artifactLocation"]["uri"] == "shaders/lit.vert"
    assert related[1]["message"]["text"] == "declared"
    w007 = next(rule for rule in rules if rule["id"] == "W007")
    assert w007["defaultConfiguration"]["level"] == "warning" and w007["help"]["markdown"].startswith("# W007")
    assert next(rule for rule in rules if rule["id"] == "S001")["defaultConfiguration"] == {"level": "error"}
    assert w007["defaultConfiguration"]["enabled"] is False  # opt-in: outside the default selection


def test_sarif_uris_are_relative_to_the_root(tmp_path):
    source = SourceFile(str(tmp_path / "sub dir" / "a.frag"), "x\n")
    log = document([Diagnostic("W007", Severity.WARNING, "m", Span(0, 1), source)], OutputContext(root=str(tmp_path)))
    assert log["runs"][0]["results"][0]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] == "sub%20dir/a.frag"


def test_github_format_is_workflow_commands_with_escaped_properties_and_data():
    lines = render("github", diagnostics(), CONTEXT).splitlines()
    assert lines[0] == ("::warning file=shaders/lit.frag,line=1,col=14,endLine=1,endColumn=17,title=W007::"
                        "`lit` is a `uniform bool`: set it with glUniform1i")
    assert lines[1].startswith("::error file=shaders/lit.frag,line=4,col=1,endLine=4,endColumn=2,title=S001::")
    assert lines[2].endswith('::a "note", with: commas%0Aand lines 100%25') and lines[2].startswith("::notice ")


def test_statistics_count_codes_most_frequent_first():
    found = diagnostics() + diagnostics()[:1]
    assert statistics("full", found, CONTEXT).splitlines() == ["2  W007  bool-uniform", "1  S001  syntax-error",
                                                               "1  W090  unused-suppression"]
    assert json.loads(statistics("json", found, CONTEXT))[0] == {"code": "W007", "name": "bool-uniform", "count": 2}


def test_write_atomically_replaces_the_file_and_leaves_no_temporary(tmp_path):
    target = tmp_path / "report.json"
    target.write_text("old")
    write_atomically(str(target), "new\n")
    assert target.read_text() == "new\n" and [p.name for p in tmp_path.iterdir()] == ["report.json"]


def test_every_configurable_format_has_a_module():
    from glslx.config import OUTPUT_FORMATS

    assert tuple(FORMATS) == OUTPUT_FORMATS


BOOL_FRAG = "uniform bool lit;\nvoid main() { gl_FragColor = vec4(float(lit)); }\n"


def test_check_writes_the_report_to_a_file_and_the_summary_to_stderr(tmp_path, capsys):
    shader = tmp_path / "a.frag"
    shader.write_text(BOOL_FRAG)
    report = tmp_path / "out.sarif"
    assert main(["check", "--output-format", "sarif", "--extend-select", "W007", "-o", str(report), str(shader)]) == 1
    captured = capsys.readouterr()
    assert captured.out == "" and "1 file checked: 1 warning" in captured.err
    log = json.loads(report.read_text())
    jsonschema.Draft4Validator(SCHEMA).validate(log)
    w007 = next(rule for rule in log["runs"][0]["tool"]["driver"]["rules"] if rule["id"] == "W007")
    assert w007["defaultConfiguration"] == {"level": "warning", "enabled": False}  # W007 is opt-in


def test_check_to_an_unwritable_file_is_an_io_error(tmp_path, capsys):
    shader = tmp_path / "a.frag"
    shader.write_text(BOOL_FRAG)
    assert main(["check", "-o", str(tmp_path / "missing" / "out.txt"), str(shader)]) == 2
    assert "cannot write" in capsys.readouterr().err


def test_check_statistics_replace_the_diagnostics(tmp_path, capsys):
    shader = tmp_path / "a.frag"
    shader.write_text(BOOL_FRAG)
    main(["check", "--statistics", "--no-summary", "--extend-select", "W007", str(shader)])
    assert capsys.readouterr().out == "1  W007  bool-uniform\n"


def test_check_colour_always_colours_and_never_does_not(tmp_path, capsys, monkeypatch):
    shader = tmp_path / "a.frag"
    shader.write_text(BOOL_FRAG)
    monkeypatch.setenv("FORCE_COLOR", "1")
    main(["check", "--output-format", "concise", "--no-summary", "--extend-select", "W007", "--color", "never",
          str(shader)])
    out = capsys.readouterr().out
    assert "\x1b" not in out and " W007 " in out
    main(["check", "--output-format", "concise", "--no-summary", "--extend-select", "W007", str(shader)])
    assert "\x1b[1;33mwarning" in capsys.readouterr().out
