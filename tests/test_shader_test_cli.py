"""``glslx shader-test``: files and directories, exit statuses, progress."""

from __future__ import annotations

import json

import pytest

from glslx.cli import main

PASSING = """[require]
GLSL >= 1.10

[fragment shader]
void main() { gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); }

[test]
draw rect -1 -1 2 2
probe all rgba 0.0 1.0 0.0 1.0
"""
FAILING = PASSING.replace("probe all rgba 0.0 1.0 0.0 1.0", "probe all rgba 1.0 0.0 0.0 1.0")
SKIPPED = PASSING.replace("GLSL >= 1.10", "GLSL >= 1.50")


@pytest.fixture
def suite(tmp_path):
    (tmp_path / "nested").mkdir()
    (tmp_path / "pass.shader_test").write_text(PASSING)
    (tmp_path / "nested" / "fail.shader_test").write_text(FAILING)
    (tmp_path / "skip.shader_test").write_text(SKIPPED)
    (tmp_path / "notes.txt").write_text("not a test")
    return tmp_path


def test_a_directory_runs_every_test_below_it_with_progress_and_a_summary(suite, capsys):
    assert main(["shader-test", str(suite)]) == 1
    captured = capsys.readouterr()
    lines = captured.out.splitlines()
    assert [line.split()[0] for line in lines] == ["[1/3]", "[2/3]", "[3/3]"]
    assert [line.split()[1] for line in lines] == ["FAIL", "PASS", "SKIP"]
    assert "3 tests: 1 pass, 1 fail, 1 skip" in captured.err


def test_json_lines_one_per_test(suite, capsys):
    assert main(["shader-test", "--json", str(suite / "pass.shader_test"), str(suite / "skip.shader_test")]) == 0
    rows = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [r["result"] for r in rows] == ["pass", "skip"]
    assert "GLSL 1.50" in rows[1]["reason"]


@pytest.mark.parametrize("name, status", [("pass", 0), ("skip", 77)])
def test_one_file_exits_with_piglits_status(suite, name, status, capsys):
    assert main(["shader-test", str(suite / f"{name}.shader_test")]) == status
    assert "[1/1]" not in capsys.readouterr().out


def test_one_failing_file_exits_1(suite):
    assert main(["shader-test", str(suite / "nested" / "fail.shader_test")]) == 1


def test_a_missing_path_is_a_usage_error(tmp_path, capsys):
    assert main(["shader-test", str(tmp_path / "missing")]) == 2
    assert "no such file or directory" in capsys.readouterr().err


def test_an_empty_directory_is_a_usage_error(tmp_path, capsys):
    assert main(["shader-test", str(tmp_path)]) == 2
    assert "no .shader_test files" in capsys.readouterr().err


def test_the_gl_back_end_reports_the_same_way(suite, capsys):
    assert main(["shader-test", "--backend", "gl", "-j", "2", str(suite)]) == 1
    captured = capsys.readouterr()
    assert [line.split()[1] for line in captured.out.splitlines()] == ["FAIL", "PASS", "SKIP"]
    assert "3 tests: 1 pass, 1 fail, 1 skip" in captured.err
