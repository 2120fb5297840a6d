"""The optional mypyc build (``scripts/build-mypyc``) changes speed, never results.

The comparison runs when the compiled modules are present (after the build);
without them it is skipped, and the pure-Python modules, the default, are
what the rest of the suite tests.  The pure-Python side of the comparison
runs in a process that loads the sources of :data:`glslx.native.MODULES`
although their extension modules exist (:func:`glslx.native.use_sources`).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from glslx.native import MODULES, compiled_modules, is_compiled

ROOT = Path(__file__).resolve().parent.parent

_CHECK = """
import contextlib, io, json, sys
import glslx.native
if sys.argv[1] == "pure":
    glslx.native.use_sources()
from glslx.cli import main
from glslx.native import compiled_modules
out = io.StringIO()
with contextlib.redirect_stdout(out):
    code = main(["check", "--no-cache", "-j", "1", "--output-format", "json", *sys.argv[2:]])
print(json.dumps({"code": code, "compiled": compiled_modules(), "output": out.getvalue()}))
"""


def _sample() -> list[str]:
    """Every program of the large corpus and the lint/link corpora: errors,
    warnings, macros and both stages."""
    files = sorted(str(p) for p in (ROOT / "corpus").rglob("*") if p.suffix in (".vert", ".frag"))
    assert len(files) > 50
    return files


def _check(pure: bool, files: list[str]) -> dict:
    run = subprocess.run([sys.executable, "-c", _CHECK, "pure" if pure else "compiled", *files], cwd=ROOT,
                         capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stderr[-2000:]
    return json.loads(run.stdout)


def test_the_build_lists_modules_that_exist_as_python_sources():
    for name in MODULES:
        assert ROOT.joinpath(*name.split(".")).with_suffix(".py").is_file(), name


def test_a_module_loaded_from_its_source_is_not_reported_compiled():
    assert not is_compiled("glslx.cli")  # never compiled: the build lists it nowhere


def test_use_sources_refuses_to_come_after_a_compiled_module_was_imported():
    code = ("import glslx.syntax.lalr_runtime, glslx.native\n"
            "try:\n    glslx.native.use_sources()\nexcept RuntimeError as error:\n    print(error)\n")
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert "after glslx.syntax.lalr_runtime was imported" in run.stdout


@pytest.mark.skipif(not compiled_modules(), reason="the mypyc build is not present (scripts/build-mypyc)")
def test_the_compiled_modules_give_the_pure_python_results():
    files = _sample()
    compiled, pure = _check(False, files), _check(True, files)
    assert compiled["compiled"] == list(MODULES), "every module of the build must be the compiled one"
    assert pure["compiled"] == [], "the reference run must be pure Python"
    assert json.loads(compiled["output"]), "the sample must produce findings to compare"
    assert compiled["code"] == pure["code"]
    assert compiled["output"] == pure["output"]


def test_a_build_record_matching_the_sources_names_no_stale_module(tmp_path):
    from glslx.native import source_digests, stale_modules

    record = tmp_path / "_native_build.json"
    record.write_text(json.dumps(source_digests()))
    assert stale_modules(record) == []


def test_a_source_changed_since_the_build_is_stale(tmp_path):
    from glslx.native import source_digests, stale_modules

    digests = source_digests()
    digests["glslx.syntax.to_ast"] = "0" * 64
    record = tmp_path / "_native_build.json"
    record.write_text(json.dumps(digests))
    assert stale_modules(record) == ["glslx.syntax.to_ast"]
    record.write_text("{not json")
    assert stale_modules(record) == list(MODULES)


def test_a_stale_build_runs_the_sources_and_says_so(tmp_path):
    """An extension module does not see later edits of its source: with a
    stale record, every compiled module is loaded from its source instead."""
    record = tmp_path / "_native_build.json"
    record.write_text(json.dumps({name: "0" * 64 for name in MODULES}))
    code = ("import sys, pathlib, glslx.native as n\n"
            f"n.guard_stale_build(pathlib.Path({str(record)!r}))\n"
            "import glslx.syntax.lalr_runtime as m\n"
            "print(n._Sources in sys.meta_path, m.__file__.endswith('.py'))\n")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    assert run.stdout.split() == ["True", "True"]
    assert "the mypyc build is older than" in run.stderr
