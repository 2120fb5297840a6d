"""Configuration: ``glslx.toml`` and ``[tool.glslx]``, nearest wins, validation."""

from __future__ import annotations

import sys

import pytest

from glslx import config as config_module
from glslx.cli import main
from glslx.config import ConfigError, ConfigFinder, Program, load, parse

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

BOOL_FRAG = "uniform bool lit;\nvoid main() { gl_FragColor = vec4(float(lit)); }\n"


def write(path, text: str):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def test_all_keys_are_read_from_glslx_toml(tmp_path):
    path = write(tmp_path / "glslx.toml", """
select = ["W"]
extend-select = ["S001"]
ignore = ["W007"]
output-format = "concise"
fail-on = "error"
programs = [{ name = "lambert", files = ["lambert.vert", "lambert.frag"] }]

[per-file-ignores]
"legacy/*.frag" = ["W007", "bool-uniform"]
""")
    config = load(str(path))
    assert config.select == ("W",) and config.extend_select == ("S001",) and config.ignore == ("W007",)
    assert (config.output_format, config.fail_on) == ("concise", "error")
    assert config.per_file_ignores == (("legacy/*.frag", ("W007", "bool-uniform")),)
    assert config.programs == (Program("lambert", ("lambert.vert", "lambert.frag")),)
    assert config.program_paths(config.programs[0])[0].endswith("lambert.vert")


def test_pyproject_tool_table_is_read(tmp_path):
    path = write(tmp_path / "pyproject.toml", '[project]\nname = "x"\n[tool.glslx]\nignore = ["W007"]\n')
    assert load(str(path)).ignore == ("W007",)


def test_the_nearest_configuration_wins_per_file(tmp_path):
    write(tmp_path / "glslx.toml", 'ignore = ["W007"]\n')
    write(tmp_path / "sub" / "pyproject.toml", '[tool.glslx]\nselect = ["S"]\n')
    write(tmp_path / "other" / "pyproject.toml", '[project]\nname = "no-glslx-table"\n')
    finder = ConfigFinder()
    assert finder.for_file(str(tmp_path / "a.frag")).ignore == ("W007",)
    assert finder.for_file(str(tmp_path / "sub" / "deeper" / "a.frag")).select == ("S",)
    assert finder.for_file(str(tmp_path / "other" / "a.frag")).ignore == ("W007",)


def test_glslx_toml_comes_before_pyproject_in_one_directory(tmp_path):
    write(tmp_path / "glslx.toml", 'ignore = ["W007"]\n')
    write(tmp_path / "pyproject.toml", '[tool.glslx]\nignore = ["S001"]\n')
    assert ConfigFinder().for_directory(str(tmp_path)).ignore == ("W007",)


def test_no_configuration_gives_the_defaults(tmp_path):
    assert ConfigFinder().for_directory(str(tmp_path)) is config_module.DEFAULT


@pytest.mark.parametrize(
    "settings,complaint",
    [
        ({"selct": ["W"]}, "unknown key 'selct'; did you mean 'select'"),
        ({"select": "W007"}, "select must be a list of strings"),
        ({"ignore": [7]}, "ignore must be a list of strings"),
        ({"output-format": "xml"}, "output-format must be one of"),
        ({"fail-on": "warnings"}, "fail-on must be one of"),
        ({"per-file-ignores": ["a"]}, "per-file-ignores must be a table"),
        ({"per-file-ignores": {"*.frag": "W007"}}, "must be a list of codes"),
        ({"programs": {"name": "x"}}, "programs must be a list"),
        ({"programs": [{"name": "x"}]}, "`files` must be a non-empty list"),
        ({"programs": [{"name": "", "files": ["a.vert"]}]}, "`name` must be a non-empty string"),
        ({"programs": [{"name": "x", "files": ["a.vert"], "stage": "v"}]}, "unknown key 'stage'"),
        ({"programs": [{"name": "x", "files": ["a.vert", "a.vert"]}]}, "listed twice"),
        ({"programs": [{"name": "x", "files": ["a.vert"]}, {"name": "x", "files": ["b.vert"]}]}, "used twice"),
    ],
)
def test_invalid_settings_are_clear_errors(settings, complaint):
    with pytest.raises(ConfigError, match=complaint.replace("(", r"\(").replace("[", r"\[")):
        parse(settings, "glslx.toml")


def test_invalid_toml_names_the_file(tmp_path):
    path = write(tmp_path / "glslx.toml", "select = [\n")
    with pytest.raises(ConfigError, match="not valid TOML"):
        load(str(path))


def test_tomli_is_the_fallback_without_tomllib(monkeypatch):
    monkeypatch.setitem(sys.modules, "tomllib", None)
    monkeypatch.setitem(sys.modules, "tomli", tomllib)
    assert config_module._toml() is tomllib


# -- through the command line ------------------------------------------------


def test_check_uses_the_configuration_of_each_file(tmp_path, capsys):
    write(tmp_path / "quiet" / "glslx.toml", 'extend-select = ["W007"]\nignore = ["bool-uniform"]\n')
    write(tmp_path / "loud" / "glslx.toml", 'extend-select = ["W007"]\n')
    quiet = write(tmp_path / "quiet" / "a.frag", BOOL_FRAG)
    loud = write(tmp_path / "loud" / "a.frag", BOOL_FRAG)
    assert main(["check", "--output-format", "concise", "--no-summary", str(quiet), str(loud)]) == 1
    assert [line.split(":")[0] for line in capsys.readouterr().out.splitlines()] == [str(loud)]


def test_per_file_ignores_are_relative_to_the_configuration(tmp_path, capsys):
    write(tmp_path / "glslx.toml", 'extend-select = ["W007"]\n[per-file-ignores]\n"legacy/*.frag" = ["W007"]\n')
    old = write(tmp_path / "legacy" / "a.frag", BOOL_FRAG)
    new = write(tmp_path / "current" / "a.frag", BOOL_FRAG)
    assert main(["check", "--no-summary", str(old)]) == 0
    assert main(["check", "--no-summary", str(new)]) == 1


def test_output_format_and_fail_on_come_from_the_current_directory(tmp_path, capsys, monkeypatch):
    write(tmp_path / "glslx.toml", 'output-format = "json"\nfail-on = "error"\nextend-select = ["W007"]\n')
    shader = write(tmp_path / "a.frag", BOOL_FRAG)
    monkeypatch.chdir(tmp_path)
    assert main(["check", "--no-summary", "a.frag"]) == 0
    assert capsys.readouterr().out.lstrip().startswith("[")
    assert main(["check", "--no-summary", "--fail-on", "warning", "--output-format", "concise", str(shader)]) == 1
    assert capsys.readouterr().out.startswith(f"{shader}:1:14: warning: W007")


def test_command_line_select_replaces_the_configured_selection(tmp_path, capsys):
    write(tmp_path / "glslx.toml", 'extend-select = ["W007"]\nignore = ["W007"]\n')
    shader = write(tmp_path / "a.frag", BOOL_FRAG)
    assert main(["check", "--no-summary", str(shader)]) == 0
    assert main(["check", "--no-summary", "--select", "W007", str(shader)]) == 1


@pytest.mark.parametrize("configured,status", [
    ("", 0), ('extend-select = ["W007"]\n', 1), ('extend-select = ["bool-uniform"]\n', 1),
    ('select = ["ALL"]\n', 1), ('select = ["W"]\n', 1), ('select = ["E", "L"]\n', 0),
    ('[tool.glslx]\nextend-select = ["W007"]\n', 1),
])
def test_the_opt_in_bool_uniform_is_reported_only_where_the_configuration_selects_it(tmp_path, capsys, configured,
                                                                                      status):
    name = "pyproject.toml" if configured.startswith("[tool.glslx]") else "glslx.toml"
    write(tmp_path / name, configured)
    shader = write(tmp_path / "a.frag", BOOL_FRAG)
    assert main(["check", "--no-summary", "--no-cache", "--output-format", "concise", str(shader)]) == status
    assert (" W007 " in capsys.readouterr().out) is bool(status)


def test_an_invalid_configuration_exits_two_with_its_message(tmp_path, capsys):
    write(tmp_path / "glslx.toml", 'select = ["W7"]\n')
    shader = write(tmp_path / "a.frag", BOOL_FRAG)
    assert main(["check", str(shader)]) == 2
    err = capsys.readouterr().err
    assert "unknown selector 'W7'" in err and "glslx.toml" in err
    write(tmp_path / "glslx.toml", 'fail-on = 3\n')
    assert main(["check", str(shader)]) == 2


def test_explicit_config_and_isolated(tmp_path, capsys):
    write(tmp_path / "glslx.toml", 'extend-select = ["W007"]\n')
    other = write(tmp_path / "elsewhere.toml", 'select = ["S"]\n')
    shader = write(tmp_path / "a.frag", BOOL_FRAG)
    assert main(["check", "--no-summary", str(shader)]) == 1
    # isolated: the default selection, without the opt-in W007
    assert main(["check", "--no-summary", "--isolated", str(shader)]) == 0
    assert main(["check", "--no-summary", "--config", str(tmp_path / "missing.toml"), str(shader)]) == 2
    # --config takes any file name for a glslx.toml-style table
    assert main(["check", "--no-summary", "--config", str(other), str(shader)]) == 0
