"""Properties over the whole corpus: comments survive, glslangValidator
accepts and links every translation, modern output translates to itself,
and each rewrite applies alone without overlapping edits."""

from __future__ import annotations

import re

import pytest

from glslx.stages import stage_from_filename
from glslx.translate import translate
from glslx.translate.pipeline import PIPELINE
from glslx.translate.rewrite.version import set_version
from glslx.translate.validate import validate

from .helpers import corpus_programs, translate_files

PROGRAMS = corpus_programs()
COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)
TARGETS = ("330 core", "410 core", "450 core", "300 es")
NOT_ES = {"rect"}


@pytest.mark.parametrize("stem", sorted(PROGRAMS))
def test_comments_preserved(stem):
    result = translate_files(PROGRAMS[stem])
    assert result.ok
    for path in PROGRAMS[stem]:
        for comment in COMMENT.findall(path.read_text()):
            assert comment in result.sources[path.name], f"lost comment {comment!r} of {path.name}"


@pytest.mark.parametrize("target", TARGETS)
@pytest.mark.parametrize("stem", sorted(PROGRAMS))
def test_glslang_accepts(stem, target):
    result = translate_files(PROGRAMS[stem], target)
    if target == "300 es" and stem in NOT_ES:
        assert not result.ok
        return
    assert result.ok, [f"{d.code} {d.message}" for d in result.diagnostics]
    verdict = validate([(stage_from_filename(n), t) for n, t in result.sources.items()])
    assert verdict.ok, verdict.detail


@pytest.mark.parametrize("target", TARGETS)
@pytest.mark.parametrize("stem", sorted(PROGRAMS))
def test_idempotent(stem, target):
    if target == "300 es" and stem in NOT_ES:
        return
    first = translate_files(PROGRAMS[stem], target)
    assert first.ok
    second = translate([(n, t) for n, t in first.sources.items()], target)
    assert second.ok, [f"{d.code} {d.message}" for d in second.diagnostics]
    assert second.sources == first.sources


@pytest.mark.parametrize("rewrite", PIPELINE, ids=lambda r: r.__name__)
@pytest.mark.parametrize("stem", sorted(PROGRAMS))
def test_each_rewrite_alone(stem, rewrite):
    """A rewrite alone (after the version line) gives non-overlapping edits."""
    pipeline = (set_version,) if rewrite is set_version else (set_version, rewrite)
    result = translate([(p.name, p.read_text()) for p in PROGRAMS[stem]], "330 core", pipeline=pipeline)
    assert not any(d.code == "M006" for d in result.diagnostics)
