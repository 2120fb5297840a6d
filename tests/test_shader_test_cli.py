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


NOT_SHADER_TESTS = {
    "notes.txt": b"hello world\n",
    "empty.shader_test": b"",
    "blob.bin": bytes(range(256)) * 4,
    "lone.frag": b"void main() { gl_FragColor = vec4(1.0); }\n",
    "latin1.shader_test": b"[require]\nGLSL >= 1.10\n# caf\xe9\n[test]\n",
    "only-require.shader_test": b"[require]\nGLSL >= 1.10\n",
}


@pytest.mark.parametrize("backend", ["interp", "gl"])
@pytest.mark.parametrize("name", sorted(NOT_SHADER_TESTS))
def test_a_file_that_is_not_a_shader_test_is_a_usage_error(tmp_path, capsys, name, backend):
    path = tmp_path / name
    path.write_bytes(NOT_SHADER_TESTS[name])
    assert main(["shader-test", "--backend", backend, str(path)]) == 2
    captured = capsys.readouterr()
    assert "PASS" not in captured.out
    assert f"{path}: " in captured.err and "shader_test" in captured.err + "nothing to run"


def test_a_broken_file_in_a_directory_is_named_and_nothing_passes(tmp_path, capsys):
    (tmp_path / "pass.shader_test").write_text(PASSING)
    (tmp_path / "junk.shader_test").write_text("hello world\n")
    assert main(["shader-test", str(tmp_path)]) == 2
    assert "junk.shader_test: no [require] section" in capsys.readouterr().err


COMPILE_ONLY = """[require]
GLSL >= 1.10

[vertex shader]
varying vec3 v;
void main() { gl_Position = gl_Vertex; v = vec3(1.0); }

[fragment shader]
varying vec4 v;
void main() { gl_FragColor = v; }
"""


@pytest.mark.parametrize("backend", ["interp", "gl"])
def test_no_test_section_passes_when_the_shaders_compile_as_shader_runner_does(tmp_path, capsys, backend):
    # shader_runner returns pass without a [test] section once every shader
    # compiled; it does not link (the varyings here do not match).
    path = tmp_path / "compile-only.shader_test"
    path.write_text(COMPILE_ONLY)
    assert main(["shader-test", "--backend", backend, str(path)]) == 0
    assert "no [test] section: every shader compiles" in capsys.readouterr().out


@pytest.mark.parametrize("backend", ["interp", "gl"])
def test_no_test_section_fails_when_a_shader_does_not_compile(tmp_path, capsys, backend):
    path = tmp_path / "broken.shader_test"
    path.write_text(COMPILE_ONLY.replace("gl_FragColor = v;", "gl_FragColor = v"))
    assert main(["shader-test", "--backend", backend, str(path)]) == 1
    assert "compile error" in capsys.readouterr().out


@pytest.mark.parametrize("backend", ["interp", "gl"])
def test_an_empty_test_section_still_needs_the_program_to_link(tmp_path, capsys, backend):
    path = tmp_path / "link.shader_test"
    path.write_text(COMPILE_ONLY + "\n[test]\n")
    assert main(["shader-test", "--backend", backend, str(path)]) == 1


@pytest.mark.parametrize("backend", ["interp", "gl"])
def test_a_pass_that_probed_nothing_says_so(tmp_path, capsys, backend):
    # shader_runner passes it; the reason tells that no pixel was compared
    path = tmp_path / "noprobe.shader_test"
    path.write_text(PASSING.replace("probe all rgba 0.0 1.0 0.0 1.0\n", ""))
    (tmp_path / "probe.shader_test").write_text(PASSING)
    assert main(["shader-test", "--backend", backend, str(path), str(tmp_path / "probe.shader_test")]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert "PASS" in lines[0] and "nothing probed" in lines[0]
    assert "PASS" in lines[1] and "nothing probed" not in lines[1]


def test_a_shader_without_a_glsl_requirement_fails_as_in_shader_runner(tmp_path, capsys):
    path = tmp_path / "noglsl.shader_test"
    path.write_text(PASSING.replace("GLSL >= 1.10", "SIZE 32 32"))
    assert main(["shader-test", str(path)]) == 1
    assert "GLSL version requirement missing" in capsys.readouterr().out


@pytest.mark.parametrize("backend", ["interp", "gl"])
def test_a_shader_given_in_a_file_section_is_not_replaced_by_the_fixed_function_stand_in(tmp_path, capsys, backend):
    (tmp_path / "red.frag").write_text("void main() { gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); }\n")
    path = tmp_path / "file.shader_test"
    path.write_text(PASSING.replace("[fragment shader]\nvoid main() { gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); }",
                                    "[fragment shader file]\nred.frag")
                    .replace("probe all rgba 0.0 1.0 0.0 1.0", "probe all rgba 1.0 1.0 1.0 1.0"))
    assert main(["shader-test", "--backend", backend, str(path)]) == 1
    assert "[fragment shader file] sections are not supported" in capsys.readouterr().out


def test_a_run_where_every_test_is_skipped_is_not_a_pass(suite):
    (suite / "skip2.shader_test").write_text(SKIPPED)
    assert main(["shader-test", str(suite / "skip.shader_test"), str(suite / "skip2.shader_test")]) == 77
