"""The large real-world-style programs of ``corpus/large`` (two fixed-function
emulations with eight lights, a forward renderer with an array of light
structs, a skinned character, an ES 1.00 ocean, a procedural-materials
noise library, terrain, a post-processing chain): ``glslx check`` reports exactly
what ``corpus/large/expected.txt`` lists, and glslangValidator compiles and
links every program as it is.  (The translator's corpus properties run on
them too: see ``tests/translate/helpers.py``.)"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
LARGE = ROOT / "corpus" / "large"
PROGRAMS = sorted({p.stem for p in LARGE.glob("*.vert")})


def test_large_programs_are_large():
    lines = {p.name: p.read_text().count("\n") for p in LARGE.glob("*.*") if p.suffix in (".vert", ".frag")}
    assert sum(lines.values()) >= 1000
    assert max(lines.values()) >= 200


def test_every_program_has_the_size_of_shipped_code():
    """Issue 14: programs of 100 to 1,000 lines (both stages), four of them
    at least 400, so the benchmark's figure does not hinge on tiny files."""
    sizes = {stem: sum((LARGE / f"{stem}{suffix}").read_text().count("\n") for suffix in (".vert", ".frag"))
             for stem in PROGRAMS}
    assert all(100 <= size <= 1000 for size in sizes.values()), sizes
    assert sum(size >= 400 for size in sizes.values()) >= 4, sizes
    assert sum(sizes.values()) >= 3000


def test_check_reports_exactly_the_expected_findings():
    files = [f"corpus/large/{stem}{suffix}" for suffix in (".vert", ".frag") for stem in PROGRAMS]
    result = subprocess.run([sys.executable, "-m", "glslx", "check", "--output-format", "concise", "--no-summary",
                             *files], cwd=ROOT, capture_output=True, text=True)
    expected = (LARGE / "expected.txt").read_text()
    assert result.stderr == ""
    assert sorted(result.stdout.splitlines()) == sorted(expected.splitlines())
    # notes do not fail the run (--fail-on warning); the opt-in W007 is not selected
    failing = [line for line in expected.splitlines() if ": warning: " in line or ": error: " in line]
    assert result.returncode == (1 if failing else 0)


def test_the_opt_in_bool_uniform_rule_reports_the_large_programs_booleans_when_selected():
    files = [f"corpus/large/{stem}{suffix}" for suffix in (".vert", ".frag") for stem in PROGRAMS]
    result = subprocess.run([sys.executable, "-m", "glslx", "check", "--output-format", "concise", "--no-summary",
                             "--no-cache", "--extend-select", "W007", *files], cwd=ROOT, capture_output=True, text=True)
    found = [line for line in result.stdout.splitlines() if " W007 " in line]
    assert len(found) == 10 and result.returncode == 1
    assert "corpus/large/postprocess.frag:30:14: warning: W007 `gradingEnabled` is a `uniform bool`" in result.stdout


@pytest.mark.parametrize("stem", PROGRAMS)
def test_glslang_compiles_and_links_each_program(stem):
    validator = shutil.which("glslangValidator")
    assert validator, "glslangValidator is required (scripts/setup installs glslang-tools)"
    result = subprocess.run([validator, "-l", f"{stem}.vert", f"{stem}.frag"], cwd=LARGE,
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stdout
