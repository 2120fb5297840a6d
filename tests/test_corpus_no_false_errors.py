"""No false error on a legacy program of the corpus that Mesa compiles:
every vertex/fragment pair of one stem under ``corpus/`` (the real-world
sources have their configurations judged in ``test_sources_corpus.py``)
that Mesa's core context compiles and links gets no error from
``glslx check``, but for the disagreements listed here with their reason
(Mesa is lenient where the spec is not: a listed pair fixed on either side
fails the test too, so the list only shrinks)."""

from __future__ import annotations

import io
import re
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import pytest

from glslx.cli import main

ROOT = Path(__file__).resolve().parent.parent
TREES = ("bench", "lambert", "large", "link", "translate")

#: stem -> why glslx reports an error where Mesa links
DISAGREEMENTS = {
    "corpus/link/centroid-mismatch": "L006: GLSL 1.20 §4.3.6 wants the varying's `centroid` in both stages; "
                                     "Mesa links the pair",
}


def _pairs() -> list[str]:
    stems = []
    for tree in TREES:
        for vert in sorted((ROOT / "corpus" / tree).rglob("*.vert")):
            if vert.with_suffix(".frag").is_file():
                stems.append(str(vert.with_suffix("").relative_to(ROOT)))
    return stems


PAIRS = _pairs()


def test_the_corpus_has_pairs_to_judge():
    assert len(PAIRS) >= 40 and set(DISAGREEMENTS) <= set(PAIRS)


def _has_version(text: str) -> bool:
    return re.search(r"^\s*#\s*version", text, re.M) is not None


@pytest.mark.parametrize("stem", PAIRS)
def test_no_false_error_on_a_corpus_program_mesa_links(stem):
    from glslx.frontend import run_front_end
    from glslx.gl.backend import ProgramError, link_on_context
    from glslx.gl.context import shared_context
    from glslx.source import SourceFile

    context = shared_context()
    if context is None:
        pytest.skip("no GL core context (Mesa EGL; scripts/setup installs it): Mesa cannot judge the corpus")
    texts = {}
    es = False
    for stage, suffix in (("vertex", ".vert"), ("fragment", ".frag")):
        text = (ROOT / (stem + suffix)).read_text()
        front = run_front_end(SourceFile(stem + suffix, text), stage, semantic=False)
        es |= not _has_version(text) and front.version is not None and front.version.is_es
        texts[stage] = text
    if es:  # read as ES 1.00 by detection (P080): the driver is told so
        texts = {k: t if _has_version(t) else "#version 100\n" + t for k, t in texts.items()}
    try:
        link_on_context(context, texts["vertex"], texts["fragment"])
    except ProgramError:
        assert stem not in DISAGREEMENTS, f"{stem}: Mesa refuses it now; drop it from DISAGREEMENTS"
        return  # Mesa refuses it: glslx may report what it likes
    out = io.StringIO()
    with redirect_stdout(out), redirect_stderr(io.StringIO()):
        main(["check", "--output-format", "concise", "--no-summary",
              str(ROOT / (stem + ".vert")), str(ROOT / (stem + ".frag"))])
    errors = [line for line in out.getvalue().splitlines() if " error: " in line]
    if stem in DISAGREEMENTS:
        assert errors, f"{stem}: glslx no longer reports an error; drop it from DISAGREEMENTS"
    else:
        assert not errors, f"{stem}: Mesa links it, glslx says\n" + "\n".join(errors)
