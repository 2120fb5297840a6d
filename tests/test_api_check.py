"""``glslx.check`` gives exactly what ``glslx check`` gives (issue 12,
item 10): the stage from the extension, lint and link findings, a dict or
a list of sources."""

from __future__ import annotations

import json
from collections import defaultdict
from pathlib import Path

import pytest

import glslx
from glslx.cli import main
from glslx.stages import stage_from_filename, stem_of

CORPUS = Path(__file__).resolve().parent.parent / "corpus"


def _programs() -> list[list[str]]:
    groups: dict[tuple, list[str]] = defaultdict(list)
    for path in sorted(CORPUS.rglob("*")):
        if path.is_file() and stage_from_filename(path.name):
            groups[(path.parent, stem_of(path.name))].append(str(path.relative_to(CORPUS.parent)))
    return list(groups.values())


PROGRAMS = _programs()


def _cli(capsys, files: list[str]) -> list[dict]:
    main(["check", "--isolated", "--no-summary", "--output-format", "json", *files])
    return json.loads(capsys.readouterr().out)


def _api(diagnostics) -> list[dict]:
    """The API's findings as the json format writes them (every field: code,
    severity, message, path, spans, labels, help, fix)."""
    from glslx.checking import full_code_table
    from glslx.output.base import OutputContext, record

    context = OutputContext(table=full_code_table())
    return json.loads(json.dumps([record(d, context) for d in diagnostics]))


def test_the_corpus_has_programs_to_compare():
    assert len(PROGRAMS) > 30 and any(len(files) > 1 for files in PROGRAMS)


@pytest.mark.parametrize("files", PROGRAMS, ids=["+".join(Path(f).name for f in files) for files in PROGRAMS])
def test_the_api_reports_what_the_command_line_reports(files, capsys, monkeypatch):
    monkeypatch.chdir(CORPUS.parent)
    expected = _cli(capsys, files)
    sources = {f: Path(f).read_text() for f in files}
    assert _api(glslx.check(sources, isolated=True)) == expected
    if len(files) == 1:
        (name,) = files
        assert _api(glslx.check(sources[name], name, isolated=True)) == expected


@pytest.mark.parametrize("options,cli", [
    ({}, []), ({"extend_select": ["W007"]}, ["--extend-select", "W007"]), ({"select": ["ALL"]}, ["--select", "ALL"]),
    ({"select": ["W"]}, ["--select", "W"]), ({"extend_select": ["bool-uniform"], "ignore": ["W006"]},
                                             ["--extend-select", "bool-uniform", "--ignore", "W006"]),
])
def test_the_api_selects_the_opt_in_rule_as_the_command_line_does(options, cli, capsys, monkeypatch):
    monkeypatch.chdir(CORPUS.parent)
    files = ["corpus/lambert/lambert-broken.vert", "corpus/lambert/lambert-broken.frag"]
    main(["check", "--isolated", "--no-summary", "--output-format", "json", *cli, *files])
    expected = json.loads(capsys.readouterr().out)
    found = glslx.check({f: Path(f).read_text() for f in files}, isolated=True, **options)
    assert _api(found) == expected
    assert ("W007" in {d.code for d in found}) is bool(options)  # opt-in: only where a selector is given


def test_the_stage_comes_from_the_extension(monkeypatch):
    monkeypatch.chdir(CORPUS.parent)
    name = "corpus/lambert/lambert-broken.vert"
    codes = [d.code for d in glslx.check(Path(name).read_text(), name, isolated=True)]
    assert "W003" in codes and "W001" in codes  # vertex-shader rules ran: it was not taken for a fragment shader


def test_a_list_of_sources_with_stages_is_taken_like_translate_takes_it():
    vert = "varying vec2 uv;\nvoid main() { uv = vec2(0.0); gl_Position = ftransform(); }\n"
    frag = "varying vec3 uv;\nvoid main() { gl_FragColor = vec4(uv, 1.0); }\n"
    found = glslx.check([("one.glsl", vert, "vertex"), ("two.glsl", frag, "fragment")], program=True, isolated=True)
    assert [d.code for d in found] == ["L002"]


def test_a_source_whose_stage_cannot_be_told_is_a_value_error():
    with pytest.raises(ValueError, match="cannot tell the stage of x.glsl"):
        glslx.check({"x.glsl": "void main() {}"})


def test_an_unknown_selector_is_a_value_error():
    with pytest.raises(ValueError, match="W999"):
        glslx.check("void main() { gl_FragColor = vec4(1.0); }", "a.frag", select=["W999"])


def test_a_linked_program_is_taken_like_translate_takes_it():
    from glslx.frontend import run_front_end
    from glslx.program import Program
    from glslx.source import SourceFile

    vert = "varying vec2 uv;\nvoid main() { uv = vec2(0.0); gl_Position = ftransform(); }\n"
    frag = "varying vec3 uv;\nvoid main() { gl_FragColor = vec4(uv, 1.0); }\n"
    program = Program([run_front_end(SourceFile("p.vert", vert), "vertex"),
                       run_front_end(SourceFile("p.frag", frag), "fragment")])
    assert [d.code for d in glslx.check(program, isolated=True)] == ["L002"]
