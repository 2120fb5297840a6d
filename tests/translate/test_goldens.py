"""Goldens: every corpus program translated to 330 core and 300 es (the
corpus, and the programs of ``tests/golden/inputs/<program>/``: merged
stages, 1D textures, the ES-only rewrites).

``tests/golden/translate/<file>.<target>.glsl`` and
``<program>.<target>.interface.json``; ``pytest --update-goldens`` rewrites them.
Programs a target cannot express have their diagnostics as the golden.
"""

from __future__ import annotations

import pytest

from glslx.diagnostics import render_concise
from glslx.translate.manifest import dumps

from .helpers import GOLDEN, TARGET_TAGS, corpus_programs, translate_files

PROGRAMS = corpus_programs()
TARGETS = ("330 core", "300 es")


def _check(path, text: str, update: bool) -> None:
    if update or not path.exists():
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        if not update:
            pytest.fail(f"golden {path.name} was missing; written, check it in")
        return
    assert text == path.read_text(), f"{path.name} differs (run pytest --update-goldens if intended)"


@pytest.mark.parametrize("target", TARGETS)
@pytest.mark.parametrize("stem", sorted(PROGRAMS))
def test_golden(stem, target, request):
    update = request.config.getoption("--update-goldens")
    tag = TARGET_TAGS[target]
    result = translate_files(PROGRAMS[stem], target)
    if not result.ok:
        text = "".join(render_concise(d) + "\n" for d in result.diagnostics)
        _check(GOLDEN / f"{stem}.{tag}.diagnostics.txt", text, update)
        return
    for name, text in result.sources.items():
        _check(GOLDEN / f"{name}.{tag}.glsl", text, update)
    _check(GOLDEN / f"{stem}.{tag}.interface.json", dumps(result.manifest), update)
