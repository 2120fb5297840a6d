"""The ``glslx check`` command line: stages, stdin, formats, exit codes."""

from __future__ import annotations

import io
import os
import subprocess
import sys
from pathlib import Path

import pytest

from glslx.cli import main
from glslx.stages import stage_from_filename, stem_of

ROOT = Path(__file__).resolve().parent.parent
GOOD_FRAG = "void main() { gl_FragColor = vec4(1.0); }\n"
BAD_FRAG = "void main() {\n    gl_FragColor = vec4(1.0)\n}\n"


@pytest.mark.parametrize(
    "name,stage",
    [
        ("a.vert", "vertex"), ("a.vs", "vertex"), ("a.vs.glsl", "vertex"), ("a.vert.glsl", "vertex"),
        ("a.vsh", "vertex"), ("a.frag", "fragment"), ("a.fs.glsl", "fragment"), ("A.FRAG", "fragment"),
        ("a.geom", "geometry"), ("a.gs.glsl", "geometry"), ("a.comp", "compute"), ("a.glsl", None), ("a.txt", None),
    ],
)
def test_stage_comes_from_the_extension(name, stage):
    assert stage_from_filename(name) == stage


def test_stem_strips_the_double_extension():
    assert stem_of("phong.vs.glsl") == "phong"
    assert stem_of("dir/phong.frag") == "dir/phong"


def write(tmp_path: Path, name: str, text: str) -> str:
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_clean_file_exits_zero(tmp_path, capsys):
    assert main(["check", write(tmp_path, "ok.frag", GOOD_FRAG)]) == 0
    captured = capsys.readouterr()
    assert captured.out == ""
    assert "1 file checked: no problems found" in captured.err


def test_syntax_error_exits_one_with_concise_location(tmp_path, capsys):
    path = write(tmp_path, "bad.frag", BAD_FRAG)
    assert main(["check", "--output-format", "concise", path]) == 1
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1
    assert out[0].startswith(f"{path}:3:1: error: S")


def test_full_format_shows_the_source_line_and_carets(tmp_path, capsys):
    path = write(tmp_path, "bad.frag", BAD_FRAG)
    main(["check", path])
    out = capsys.readouterr().out
    assert f" --> {path}:3:1" in out
    assert "3 | }" in out
    assert "  | ^" in out


def test_all_errors_of_a_file_are_reported(tmp_path, capsys):
    text = "void f() { int a = ; }\nvoid g() { float b = 1.0 }\nvoid main() { gl_FragColor = vec4(1.0); }\n"
    path = write(tmp_path, "two.frag", text)
    assert main(["check", "--output-format", "concise", path]) == 1
    lines = capsys.readouterr().out.strip().splitlines()
    assert [line.split(":")[1] for line in lines] == ["1", "2"]


def test_glsl_extension_needs_an_explicit_stage(tmp_path, capsys):
    path = write(tmp_path, "shader.glsl", GOOD_FRAG)
    # An error for that file (X020, which says to pass --stage), not an abort.
    assert main(["check", path]) == 1
    assert "pass --stage" in capsys.readouterr().out
    assert main(["check", "--output-format", "concise", path]) == 1
    out = capsys.readouterr().out
    assert f"{path}:1:1: error: X020 cannot tell the stage" in out
    assert main(["check", "--stage", "frag", path]) == 0


def test_unknown_stage_is_a_usage_error(tmp_path, capsys):
    assert main(["check", "--stage", "pixel", write(tmp_path, "a.frag", GOOD_FRAG)]) == 2


def test_missing_file_is_an_io_error(tmp_path, capsys):
    assert main(["check", str(tmp_path / "nope.frag")]) == 2
    assert "cannot read" in capsys.readouterr().err


def test_no_files_is_a_usage_error(capsys):
    assert main(["check"]) == 2


def test_stdin_uses_the_given_file_name(monkeypatch, capsys):
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(BAD_FRAG.encode())))
    assert main(["check", "--output-format", "concise", "--stdin-filename", "piped.frag", "-"]) == 1
    assert capsys.readouterr().out.startswith("piped.frag:3:1: error:")


def test_line_directive_moves_reported_lines(tmp_path, capsys):
    text = "#line 100\nvoid main() {\n    gl_FragColor = vec4(1.0)\n}\n"
    path = write(tmp_path, "moved.frag", text)
    main(["check", "--output-format", "concise", path])
    # Below GLSL 3.30 the line after `#line 100` is line 101, so `}` is on 103.
    assert capsys.readouterr().out.startswith(f"{path}:103:1:")


def test_module_entry_point_runs(tmp_path):
    path = write(tmp_path, "ok.frag", GOOD_FRAG)
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    result = subprocess.run([sys.executable, "-m", "glslx", "check", path], capture_output=True, env=env)
    assert result.returncode == 0, result.stderr


def test_bundled_lambert_program_checks_clean(capsys):
    files = [str(ROOT / "corpus/lambert/lambert.vert"), str(ROOT / "corpus/lambert/lambert.frag")]
    assert main(["check", *files]) == 0, capsys.readouterr().out


def test_lint_path_does_not_import_numpy_or_moderngl(tmp_path):
    path = write(tmp_path, "ok.frag", GOOD_FRAG)
    code = (
        "import sys; from glslx.cli import main; main(['check', '--no-summary', %r]); "
        "print(sorted(m for m in sys.modules if m.split('.')[0] in ('numpy', 'moderngl')))" % path
    )
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert result.stdout.strip().splitlines()[-1] == "[]", result.stdout + result.stderr


BOOL_FRAG = "uniform bool lit;\nvoid main() { gl_FragColor = vec4(float(lit)); }\n"


def test_lint_rules_run_on_clean_files(tmp_path, capsys):
    path = write(tmp_path, "lit.frag", BOOL_FRAG)
    assert main(["check", "--output-format", "concise", "--no-summary", "--extend-select", "W007", path]) == 1
    assert capsys.readouterr().out.startswith(f"{path}:1:14: warning: W007 `lit` is a `uniform bool`")


def test_lint_rules_do_not_run_on_files_with_errors(tmp_path, capsys):
    path = write(tmp_path, "lit.frag", "uniform bool lit;\nvoid main() { gl_FragColor = vec4(1.0) }\n")
    main(["check", "--output-format", "concise", "--no-summary", "--extend-select", "W007", path])
    assert " W007 " not in capsys.readouterr().out


@pytest.mark.parametrize(
    "options,status",
    [
        ([], 0), (["--extend-select", "W007"], 1), (["--extend-select", "bool-uniform"], 1),
        (["--extend-select", "W0"], 1), (["--select", "W"], 1),
        (["--extend-select", "W007", "--ignore", "W007"], 0), (["--select", "ALL", "--ignore", "bool-uniform"], 0),
        (["--extend-select", "W007", "--ignore", "W"], 1),  # the most specific selector wins
        (["--select", "S,E"], 0), (["--select", "ALL"], 1), (["--select", "S", "--extend-select", "W007"], 1),
        (["--extend-select", "W007", "--per-file-ignores", "*.frag:W007"], 0),
        (["--extend-select", "W007", "--per-file-ignores", "*.vert:W007"], 1),
        (["--extend-select", "W007", "--fail-on", "error"], 0),
    ],
)
def test_selection_options_decide_what_is_reported(tmp_path, capsys, options, status):
    path = write(tmp_path, "lit.frag", BOOL_FRAG)
    assert main(["check", "--no-summary", "--isolated", *options, path]) == status


@pytest.mark.parametrize("options", [["--select", "W7"], ["--ignore", "bool-uniforms"], ["--per-file-ignores", "x"]])
def test_an_unknown_selector_is_a_usage_error_naming_close_matches(tmp_path, capsys, options):
    path = write(tmp_path, "lit.frag", BOOL_FRAG)
    assert main(["check", *options, path]) == 2
    err = capsys.readouterr().err
    assert err.startswith("glslx: error:")


def test_unknown_selector_suggests_the_code(tmp_path, capsys):
    assert main(["check", "--select", "W07", write(tmp_path, "lit.frag", BOOL_FRAG)]) == 2
    assert "did you mean W007 (bool-uniform)?" in capsys.readouterr().err


def test_stdin_finds_the_configuration_of_the_given_file_name(tmp_path, monkeypatch, capsys):
    (tmp_path / "glslx.toml").write_text('extend-select = ["W007"]\n')
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(BOOL_FRAG.encode())))
    assert main(["check", "--no-summary", "--stdin-filename", str(tmp_path / "piped.frag"), "-"]) == 1


def test_rule_command_prints_the_page_by_code_or_name(capsys):
    assert main(["rule", "W007"]) == 0
    page = capsys.readouterr().out
    assert page.startswith("# W007 bool-uniform\n") and "## Why is this bad?" in page
    assert main(["rule", "bool-uniform"]) == 0
    assert capsys.readouterr().out == page


def test_rule_all_prints_every_page(capsys):
    from glslx.rules.registry import all_rules

    assert main(["rule", "--all"]) == 0
    out = capsys.readouterr().out
    assert all(f"# {rule.code} {rule.name}\n" in out for rule in all_rules())
    # each page says whether its rule is in the default selection; W007 is the opt-in one
    for rule in all_rules():
        head = out.split(f"# {rule.code} {rule.name}\n", 1)[1].split("\n## ", 1)[0]
        assert ("Selected by default." in head) is not rule.opt_in and ("Opt-in:" in head) is rule.opt_in
    assert "Opt-in: not in the default selection; `--extend-select W007`" in out


@pytest.mark.parametrize("argv", [["rule", "W999"], ["rule"], ["rule", "W007", "--all"]])
def test_rule_command_usage_errors_exit_two(capsys, argv):
    assert main(argv) == 2


def test_unknown_rule_suggests_close_names(capsys):
    assert main(["rule", "bool-unifrom"]) == 2
    assert "bool-uniform" in capsys.readouterr().err


def test_pre_commit_hook_file_matches_exactly_the_extensions_with_a_stage():
    import re

    from glslx.stages import _SUFFIXES

    text = (ROOT / ".pre-commit-hooks.yaml").read_text()
    assert "- id: glslx" in text and "entry: glslx check" in text and "language: python" in text
    assert "types: [text]" in text and "require_serial: false" in text
    pattern = re.compile(re.search(r"files: '(.*)'", text).group(1))
    for suffix, _ in _SUFFIXES:
        assert pattern.search(f"a{suffix}") and pattern.search(f"A{suffix.upper()}"), suffix
    for name in ("a.glsl", "a.vsh.glsl", "a.txt", "a.frag.bak"):
        assert not pattern.search(name) and stage_from_filename(name) is None, name
