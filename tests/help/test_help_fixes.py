"""Every help line that carries a replacement is a fix.

The rule (issue 15): following a help line literally makes the diagnostic go
away without creating another one, in the file's own version and stage.
Mechanically: for every diagnostic with a :class:`~glslx.diagnostics.Fix`,
apply its edits, check the file again, and require that

* the diagnostic (its code and message) is reported fewer times,
* no diagnostic appears that was not reported before, and
* the generated code is well formed (it checks again; no doubled parentheses).

The inputs are the corpus, the student mistakes of :mod:`mistakes` (one
mistake per program, each of which must get a fix that leaves the file
clean of errors), and mistakes generated from the corpus's correct files
by the mutations in :data:`MUTATIONS`.
"""

from __future__ import annotations

import re
import sys
from collections import Counter
from pathlib import Path

import pytest

from glslx.checking import check_file
from glslx.diagnostics import Applicability, Fix
from glslx.rules.selection import Selection

sys.path.insert(0, str(Path(__file__).parent))
from mistakes import MISTAKES  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
CORPUS = sorted(p for p in (ROOT / "corpus").rglob("*") if p.suffix in (".vert", ".frag"))
STAGES = {".vert": "vertex", ".frag": "fragment"}


def apply(text: str, fix: Fix) -> str:
    for edit in sorted(fix.edits, key=lambda e: e.span.start, reverse=True):
        text = text[: edit.span.start] + edit.replacement + text[edit.span.end :]
    return text


def check(path: str, text: str, stage: str):
    return check_file(path, text.encode(), stage, Selection.build()).diagnostics


def failing_fixes(path: str, text: str, stage: str, known=()) -> tuple[list[str], int]:
    """The fixes of ``text`` that do not fix (as messages), and how many fixes there were.

    ``known`` are findings that do not count as new: for a generated
    mistake, those of the correct file it was made from (lint rules do not
    run on a file with errors, so they reappear once the error is fixed)."""
    before = check(path, text, stage)
    counts = Counter((d.code, d.message) for d in before) + Counter(known)
    failures, fixes = [], 0
    codes_before = Counter(code for code, _ in counts.elements())
    for diagnostic in before:
        if diagnostic.fix is None or diagnostic.fix.applicability is Applicability.DISPLAY_ONLY:
            continue  # a display-only fix (W007's note) is shown, never applied
        fixes += 1
        doubled = [e.replacement for e in diagnostic.fix.edits
                   if ("((" in e.replacement or "))" in e.replacement) and e.replacement not in text]
        if doubled:
            failures.append(f"{path}: {diagnostic.code}: generated code with doubled parentheses: {doubled}")
        fixed = apply(text, diagnostic.fix)
        after = check(path, fixed, stage)
        after_counts = Counter((d.code, d.message) for d in after)
        key = (diagnostic.code, diagnostic.message)
        # New: a code reported more often than before.  (Another finding's
        # message may quote the edited text: W005 quotes the `dot` that a W004
        # fix wrapped in normalize(); that is the same finding.)
        codes_after = Counter(d.code for d in after)
        new = [f"{d.code} {d.message}" for d in after if codes_after[d.code] > codes_before[d.code]]
        if after_counts[key] >= counts[key] or new:
            failures.append(f"{path}: {diagnostic.code} {diagnostic.message}: fix {diagnostic.fix.message!r} "
                            f"-> still there: {after_counts[key] >= counts[key]}, new: {new}\n{fixed}")
    return failures, fixes


@pytest.mark.parametrize("mistake", MISTAKES, ids=[m[0] for m in MISTAKES])
def test_each_student_mistake_gets_a_fix_that_leaves_the_file_clean(mistake):
    name, stage, source, code = mistake
    path = f"{name}.{'vert' if stage == 'vertex' else 'frag'}"
    found = [d for d in check(path, source, stage) if d.code == code]
    assert found, f"{code} not reported"
    assert found[0].fix is not None, f"{code} carries no fix: {found[0].help}"
    assert found[0].help, "a fix needs a help line that says it"
    fixed = apply(source, found[0].fix)
    assert [f"{d.code} {d.message}" for d in check(path, fixed, stage)] == [], fixed


@pytest.mark.parametrize("mistake", MISTAKES, ids=[m[0] for m in MISTAKES])
def test_every_fix_on_a_student_mistake_fixes_without_a_new_finding(mistake):
    name, stage, source, _ = mistake
    failures, fixes = failing_fixes(f"{name}.{'vert' if stage == 'vertex' else 'frag'}", source, stage)
    assert fixes and failures == []


@pytest.mark.parametrize("path", CORPUS, ids=lambda p: str(p.relative_to(ROOT / "corpus")))
def test_every_fix_on_the_corpus_fixes_without_a_new_finding(path):
    failures, _ = failing_fixes(path.name, path.read_text(), STAGES[path.suffix])
    assert failures == []


#: Mistakes made from correct code: (name, pattern, replacement), applied
#: to the first match in a file.
MUTATIONS = (
    ("texture-1.30-name", re.compile(r"\btexture(2D|Cube)\s*\("), "texture("),
    ("frag-color-case", re.compile(r"\bgl_FragColor\b"), "gl_Fragcolor"),
    ("normal-matrix-typo", re.compile(r"\bgl_NormalMatrix\b"), "gl_NormalMatirx"),
    ("normalize-british", re.compile(r"\bnormalize\s*\("), "normalise("),
    ("int-literal", re.compile(r"(?<![\w.])([0-9]+)\.0(?![\w.])"), r"\1"),
    ("vertex-input-in-fragment", re.compile(r"\bgl_Color\b"), "gl_Vertex"),
    ("precision-dropped", re.compile(r"^[ \t]*precision\s+\w+\s+float\s*;", re.MULTILINE), ""),
    ("light-vector-reversed", re.compile(r"normalize\((\w+) - (\w+)\)"), r"normalize(\2 - \1)"),
)


def _mutants():
    for path in CORPUS:
        text = path.read_text()
        stage = STAGES[path.suffix]
        if any(d.is_error for d in check(path.name, text, stage)):
            continue
        for name, pattern, replacement in MUTATIONS:
            if pattern.search(text):
                yield pytest.param(path, name, pattern.sub(replacement, text, count=1), text,
                                   id=f"{path.relative_to(ROOT / 'corpus')}-{name}")


MUTANTS = list(_mutants())


@pytest.mark.parametrize("path,name,text,original", MUTANTS)
def test_every_fix_on_a_generated_mistake_fixes_without_a_new_finding(path, name, text, original):
    stage = STAGES[path.suffix]
    known = [(d.code, d.message) for d in check(path.name, original, stage)]
    failures, _ = failing_fixes(path.name, text, stage, known)
    assert failures == []


def test_generated_mistakes_do_get_fixes():
    """The property above is not vacuous: every mutation kind produces
    mistakes, and most of them come with a fix."""
    kinds = Counter(name for _, name, _, _ in (m.values for m in MUTANTS))
    assert set(kinds) == {name for name, _, _ in MUTATIONS}
    with_fix = sum(1 for path, _, text, _ in (m.values for m in MUTANTS)
                   if failing_fixes(path.name, text, STAGES[path.suffix])[1])
    assert with_fix >= len(MUTANTS) // 2, (with_fix, len(MUTANTS))
