"""The ``glslx`` command serves glslx's modules from one bundle of byte code
(:mod:`glslx.startup`), as Python's own byte-code cache would: only while a
module's source is the one its byte code was compiled from, written where
byte code may be written, a broken bundle ignored and rewritten.

Each test runs the command in new processes on a copy of the package (the
copy's ``__pycache__`` directories are its own)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from glslx import startup

ROOT = Path(__file__).resolve().parent.parent

#: Runs ``glslx check`` as the console script does and reports, as JSON, what
#: the bundle served.
_PROBE = """
import json, sys
from importlib.machinery import SourceFileLoader
from glslx import startup
finder = startup.install()
from glslx.cli import main
code = main(sys.argv[1:])
sys.meta_path.remove(finder)
imported = sorted(m for m in sys.modules if m.startswith("glslx") and m not in finder.preloaded)
checker = sys.modules["glslx.semantic.checker"]
print(json.dumps({"code": code, "imported": imported, "served": sorted(finder.served),
                  "written": startup.save(finder),
                  "loader": isinstance(checker.__loader__, SourceFileLoader),
                  "file": checker.__file__, "cached": checker.__cached__,
                  "marker": getattr(sys.modules.get("glslx.semantic.help"), "MARKER", None)}))
"""


@pytest.fixture
def package(tmp_path):
    """A copy of glslx (without byte code) and a linked program to check."""
    shutil.copytree(ROOT / "glslx", tmp_path / "lib" / "glslx", ignore=shutil.ignore_patterns("__pycache__"))
    (tmp_path / "a.vert").write_text("varying vec4 n; void main() { n = vec4(gl_Normal, 0.0); gl_Position = ftransform(); }\n")
    (tmp_path / "a.frag").write_text("varying vec3 n; void main() { gl_FragColor = vec4(normalize(n), 1.0); }\n")
    return tmp_path


def _env(package: Path, **extra) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONDONTWRITEBYTECODE", "PYTHONPYCACHEPREFIX")}
    return {**env, "PYTHONPATH": str(package / "lib"), **extra}


def _command(package: Path, **extra) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "glslx", "check", "--no-cache", "--output-format", "concise",
                           "a.frag"], cwd=package, env=_env(package, **extra), capture_output=True, text=True)


def _probe(package: Path, **extra) -> dict:
    result = subprocess.run([sys.executable, "-c", _PROBE, "check", "--no-cache", "--output-format", "concise",
                             "a.frag"], cwd=package, env=_env(package, **extra), capture_output=True, text=True,
                            check=True)
    return json.loads(result.stdout.strip().splitlines()[-1])


def _bundles(package: Path) -> list[Path]:
    return sorted((package / "lib" / "glslx" / "__pycache__").glob("startup.*.bundle"))


def test_the_first_command_writes_the_bundle_and_the_next_serves_every_module_from_it(package):
    first = _command(package)
    assert "L002" in first.stdout and first.returncode == 1
    assert len(_bundles(package)) == 1
    probe = _probe(package)
    assert probe["code"] == 1 and len(probe["imported"]) > 50
    assert probe["served"] == probe["imported"] and probe["written"] is False
    again = _command(package)
    assert (again.stdout, again.stderr, again.returncode) == (first.stdout, first.stderr, first.returncode)


def test_served_modules_keep_their_usual_attributes(package):
    _command(package)
    probe = _probe(package)
    source = package / "lib" / "glslx" / "semantic" / "checker.py"
    assert "glslx.semantic.checker" in probe["served"]
    assert probe["loader"] and probe["file"] == str(source)
    assert probe["cached"].endswith(".pyc") and Path(probe["cached"]).parent.name == "__pycache__"


def test_a_changed_module_is_imported_from_its_source_and_the_bundle_rewritten(package):
    _command(package)
    source = package / "lib" / "glslx" / "semantic" / "help.py"
    source.write_text(source.read_text() + "\nMARKER = 1\n")
    changed = _probe(package)
    assert changed["marker"] == 1, "the new source ran, not the bundled byte code"
    assert "glslx.semantic.help" not in changed["served"] and changed["written"] is True
    after = _probe(package)
    assert after["marker"] == 1 and after["served"] == after["imported"]


@pytest.mark.parametrize("content", [b"", b"\x00not marshal data", None])
def test_a_broken_or_foreign_bundle_is_ignored_and_rewritten(package, content):
    first = _command(package)
    (bundle,) = _bundles(package)
    if content is None:  # another Python's: a different magic number
        import marshal

        header = marshal.dumps((b"\x00\x00\r\n", startup._FORMAT, {"glslx.cli": ("x", False, 0, 0, 0, 0)}, {}))
        content = len(header).to_bytes(8, "little") + header
    bundle.write_bytes(content)
    again = _command(package)
    assert (again.stdout, again.returncode) == (first.stdout, first.returncode)
    assert _probe(package)["served"] == _probe(package)["imported"], "rewritten"


def test_nothing_is_written_where_byte_code_must_not_be(package):
    result = _command(package, PYTHONDONTWRITEBYTECODE="1")
    assert "L002" in result.stdout
    assert _bundles(package) == []


def test_no_bundle_is_used_beside_the_compiled_modules(tmp_path, monkeypatch):
    (tmp_path / "_native_build.json").write_text("{}")
    monkeypatch.setattr(startup, "_PACKAGE", str(tmp_path))
    before = list(sys.meta_path)
    assert startup.install() is None
    assert sys.meta_path == before


def test_the_generated_methods_are_read_from_the_bundle(package):
    """The methods :mod:`glslx.codecache` keeps beside each module's byte code
    come from the bundle too: with those files gone, nothing is compiled
    (nothing written again) and the bundle stays as it is."""
    first = _command(package)
    generated = sorted((package / "lib").rglob("*.generated"))
    assert generated, "the first command wrote the generated methods' byte code"
    for entry in generated:
        entry.unlink()
    probe = _probe(package)
    assert probe["served"] == probe["imported"] and probe["written"] is False
    assert sorted((package / "lib").rglob("*.generated")) == []
    again = _command(package)
    assert (again.stdout, again.returncode) == (first.stdout, first.returncode)
