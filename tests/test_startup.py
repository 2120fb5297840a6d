"""What a cold ``glslx check`` pays for at start-up (issue 14: within 4x of
bare Python; measured by ``benchmarks/startup.py``, never timed here).

* The generated methods of the record classes and the AST nodes are compiled
  once and cached as byte code (:mod:`glslx.codecache`): a second process
  compiles nothing, a stale or corrupt entry is compiled again and
  rewritten, and nothing is written where byte code must not be.
* The command pauses the cycle collector while it starts (modules, classes,
  tables: nothing to free) and freezes what it built before the inputs'
  work begins; a caller of ``main`` with its own ``argv`` keeps its collector.
* ``glslx check`` imports neither the translator nor the modules only other
  commands need (shutil through argparse's help formatter, fractions through
  constant folding's ``fma``), and its help is argparse's, as wide.
"""

from __future__ import annotations

import argparse
import gc
import os
import subprocess
import sys
import types
from pathlib import Path

import pytest

from glslx import codecache
from glslx.cli import _ArgumentParser, _HelpFormatter

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def module(tmp_path, monkeypatch):
    """A module with a file of its own, as a record-defining module is."""
    source = tmp_path / "owner.py"
    source.write_text("")
    owner = types.ModuleType("glslx_test_owner")
    owner.__file__ = str(source)
    monkeypatch.setitem(sys.modules, owner.__name__, owner)
    monkeypatch.setattr(sys, "dont_write_bytecode", False)
    return owner.__name__


def _entries(tmp_path) -> list[Path]:
    return sorted((tmp_path / "__pycache__").glob("owner.*.generated"))


def _counting_compile(monkeypatch) -> list[str]:
    compiled: list[str] = []

    def counting(text, *args, **kwargs):
        compiled.append(text)
        return compile(text, *args, **kwargs)

    monkeypatch.setattr(codecache, "compile", counting, raising=False)
    return compiled


def test_generated_code_is_compiled_once_and_then_read_from_the_cache(tmp_path, module, monkeypatch):
    compiled = _counting_compile(monkeypatch)
    text = "def answer():\n    return 42\n"
    first = codecache.compile_cached(text, module, "test")
    assert compiled == [text] and len(_entries(tmp_path)) == 1
    second = codecache.compile_cached(text, module, "test")
    assert compiled == [text], "the second compile read the cache"
    namespace: dict = {}
    exec(second, namespace)
    assert namespace["answer"]() == 42 and second.co_consts == first.co_consts


def test_a_changed_text_is_compiled_again(tmp_path, module, monkeypatch):
    compiled = _counting_compile(monkeypatch)
    codecache.compile_cached("x = 1\n", module, "test")
    codecache.compile_cached("x = 2\n", module, "test")
    assert compiled == ["x = 1\n", "x = 2\n"]
    namespace: dict = {}
    exec(codecache.compile_cached("x = 2\n", module, "test"), namespace)
    assert namespace["x"] == 2 and len(compiled) == 2


def test_a_corrupt_entry_is_ignored_and_rewritten(tmp_path, module, monkeypatch):
    compiled = _counting_compile(monkeypatch)
    codecache.compile_cached("x = 3\n", module, "test")
    (entry,) = _entries(tmp_path)
    entry.write_bytes(b"\x00not marshal data")
    namespace: dict = {}
    exec(codecache.compile_cached("x = 3\n", module, "test"), namespace)
    assert namespace["x"] == 3 and len(compiled) == 2
    codecache.compile_cached("x = 3\n", module, "test")
    assert len(compiled) == 2, "the rewritten entry is read"


def test_nothing_is_written_when_byte_code_must_not_be(tmp_path, module, monkeypatch):
    monkeypatch.setattr(sys, "dont_write_bytecode", True)
    namespace: dict = {}
    exec(codecache.compile_cached("x = 4\n", module, "test"), namespace)
    assert namespace["x"] == 4 and _entries(tmp_path) == []


def test_a_module_without_a_file_compiles_each_time(monkeypatch):
    monkeypatch.setattr(sys, "dont_write_bytecode", False)
    namespace: dict = {}
    exec(codecache.compile_cached("x = 5\n", "glslx_test_not_loaded", "test"), namespace)
    assert namespace["x"] == 5


def test_check_imports_neither_the_translator_nor_what_only_other_commands_need(tmp_path):
    (tmp_path / "a.frag").write_text("void main() { gl_FragColor = vec4(1.0); }\n")
    code = ("import sys; from glslx.cli import main; main(['check', '--no-cache', '--no-summary', 'a.frag']); "
            "print(sorted(m for m in sys.modules if m in ('shutil', 'fractions', 'decimal') "
            "or m.startswith('glslx.translate.') and m != 'glslx.translate.codes'))")
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    result = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                            check=True)
    assert result.stdout.strip().splitlines()[-1] == "[]"


def test_check_does_not_import_typing(tmp_path):
    """typing (and contextlib with it) costs a cold check about a twentieth of
    its start-up; its names are only needed by type checkers
    (``TYPE_CHECKING = False`` guards them on the check path)."""
    (tmp_path / "a.vert").write_text("varying vec4 n; void main() { n = vec4(gl_Normal, 0.0); gl_Position = ftransform(); }\n")
    (tmp_path / "a.frag").write_text("varying vec3 n; void main() { gl_FragColor = vec4(normalize(n), 1.0); }\n")
    code = ("import sys; before = set(sys.modules); from glslx.cli import main; "
            "main(['check', '--no-cache', '--no-summary', '--output-format', 'concise', 'a.frag']); "
            "print(sorted(m for m in set(sys.modules) - before if m in ('typing', 'contextlib')))")
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    result = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                            check=True)
    assert "L002" in result.stdout, "the program was checked and linked"
    assert result.stdout.strip().splitlines()[-1] == "[]"


@pytest.mark.parametrize("columns", ["60", "100"])
def test_the_help_is_as_wide_as_argparse_makes_it(columns, monkeypatch):
    monkeypatch.setenv("COLUMNS", columns)
    monkeypatch.setattr(_HelpFormatter, "_width_found", None)

    def build(parser_class):
        parser = parser_class(prog="glslx", description="Check, link and translate legacy GLSL.")
        commands = parser.add_subparsers(dest="command", metavar="COMMAND")
        check = commands.add_parser("check", help="report problems in shaders")
        check.add_argument("--output-format", choices=("full", "concise", "json"),
                           help="report format (default: full); " + "words " * 20)
        return parser, check

    ours, our_check = build(_ArgumentParser)
    theirs, their_check = build(argparse.ArgumentParser)
    assert ours.format_help() == theirs.format_help()
    assert our_check.format_help() == their_check.format_help()


def _checked_with_the_collector(monkeypatch, tmp_path, argv) -> list[bool]:
    import glslx.jobs
    from glslx import cli

    (tmp_path / "a.frag").write_text("void main() { gl_FragColor = vec4(1.0); }\n")
    monkeypatch.chdir(tmp_path)
    seen: list[bool] = []
    original = glslx.jobs.check_in_units

    def recording(*args, **kwargs):
        seen.append(gc.isenabled())
        return original(*args, **kwargs)

    monkeypatch.setattr(glslx.jobs, "check_in_units", recording)
    if argv is None:
        monkeypatch.setattr(sys, "argv", ["glslx", "check", "--no-cache", "--no-summary", "a.frag"])
    assert cli.main(argv) == 0
    return seen


def test_the_command_pauses_the_collector_for_its_start_up_only(monkeypatch, tmp_path):
    frozen = gc.get_freeze_count()
    try:
        seen = _checked_with_the_collector(monkeypatch, tmp_path, None)
        assert seen == [True], "the collector runs while the inputs are checked"
        assert gc.isenabled()
        assert gc.get_freeze_count() > frozen, "what the start-up built is frozen"
    finally:
        gc.unfreeze()


def test_a_caller_passing_argv_keeps_its_collector_as_it_is(monkeypatch, tmp_path):
    frozen = gc.get_freeze_count()
    seen = _checked_with_the_collector(monkeypatch, tmp_path, ["check", "--no-cache", "--no-summary", "a.frag"])
    assert seen == [True] and gc.isenabled() and gc.get_freeze_count() == frozen


def test_a_script_run_as_main_is_not_cached(tmp_path, monkeypatch):
    source = tmp_path / "script.py"
    source.write_text("")
    script = types.ModuleType("__main__")
    script.__file__ = str(source)
    monkeypatch.setitem(sys.modules, "__main__", script)
    monkeypatch.setattr(sys, "dont_write_bytecode", False)
    namespace: dict = {}
    exec(codecache.compile_cached("x = 6\n", "__main__", "test"), namespace)
    assert namespace["x"] == 6 and not (tmp_path / "__pycache__").exists()


@pytest.mark.parametrize("argv", [["check", "--bogus", "a.frag"], ["check", "--help"], ["check", "--output-format", "nope"],
                                  ["check", "--stage", "nope", "a.frag"], ["check", "a.frag", "--no-cache"]])
def test_check_alone_parses_and_explains_as_the_full_parser_does(argv, capsys, monkeypatch):
    """``glslx check ...`` builds no entry for the other commands (start-up);
    what it parses, its usage, help and errors are the full parser's."""
    from glslx.cli import _parser

    monkeypatch.setenv("COLUMNS", "100")
    monkeypatch.setattr(_HelpFormatter, "_width_found", None)

    def outcome(alone: bool):
        parser = _parser("check", alone=alone)
        try:
            result = ("parsed", vars(parser.parse_known_args(argv)[0]))
        except SystemExit as exit_:
            result = ("exit", exit_.code)
        captured = capsys.readouterr()
        return result, captured.out, captured.err, sorted(parser.commands)

    lean, full = outcome(True), outcome(False)
    assert lean[:3] == full[:3]
    assert lean[3] == ["check"] and len(full[3]) > 5


@pytest.mark.parametrize("argv", [["--help"], ["-h", "check"]])
def test_the_top_level_help_still_lists_every_command(argv, capsys):
    from glslx.cli import main

    assert main(argv) == 0
    out = capsys.readouterr().out
    for name in ("check", "translate", "verify", "shader-test", "bench", "server", "clean", "rule"):
        assert f"    {name}" in out
