"""The lecture rules on the Lambert corpus: the lecture's program and a Phong
variant check clean, and the deliberately broken copy trips every rule."""

from __future__ import annotations

import sys
from collections import Counter
from pathlib import Path

import pytest

from glslx.checking import check_file
from glslx.rules.selection import Selection

CORPUS = Path(__file__).resolve().parent.parent / "corpus" / "lambert"
STAGES = {".vert": "vertex", ".frag": "fragment"}
LECTURE_CODES = ("W001", "W002", "W003", "W004", "W005", "W006")


def diagnostics(name: str, extend_select=()):
    path = CORPUS / name
    selection = Selection.build(extend_select=extend_select)
    return check_file(str(path), path.read_bytes(), STAGES[path.suffix], selection).diagnostics


@pytest.mark.parametrize("name", ["lambert.vert", "lambert.frag", "phong.vert", "phong.frag"])
def test_correct_lecture_programs_check_clean(name):
    assert [(d.code, d.message) for d in diagnostics(name)] == []


def test_the_broken_copy_trips_every_lecture_rule():
    found = Counter(d.code for name in ("lambert-broken.vert", "lambert-broken.frag")
                    for d in diagnostics(name, ["W007"]))
    assert {code: found[code] for code in LECTURE_CODES} == {
        "W001": 1, "W002": 1, "W003": 1, "W004": 2, "W005": 1, "W006": 3}
    assert found["W007"] == 1  # the opt-in rule, selected
    assert "W007" not in {d.code for d in diagnostics("lambert-broken.vert")}  # not in the default selection
    assert not [code for code in found if code[0] != "W"], "the broken copy must still compile"


def test_each_broken_line_is_the_one_its_comment_names():
    for name in ("lambert-broken.vert", "lambert-broken.frag"):
        lines = (CORPUS / name).read_text().splitlines()
        for d in diagnostics(name, ["W007"]):
            line = d.source.physical_line_col(d.span.start)[0]
            context = "\n".join(lines[max(0, line - 4):line])
            assert d.code in context, f"{name}:{line}: {d.code} is not announced in a comment above it"


def test_the_lint_path_imports_neither_numpy_nor_moderngl():
    import subprocess

    code = ("import sys; from glslx.checking import check_file; from glslx.rules.selection import Selection; "
            f"p = {str(CORPUS / 'lambert-broken.vert')!r}; check_file(p, open(p, 'rb').read(), 'vertex', "
            "Selection.build()); print(sorted(m for m in ('numpy', 'moderngl') if m in sys.modules))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                            cwd=Path(__file__).resolve().parent.parent)
    assert result.stdout.strip() == "[]"
