"""The translation API's entry points: ``glslx.translate(...)`` (the
package is callable), ``glslx.translate.translate`` and a linked
:class:`glslx.link.program.Program` as input."""

from __future__ import annotations

from pathlib import Path

import glslx
from glslx.frontend import run_front_end
from glslx.program import Program
from glslx.source import SourceFile

LAMBERT = Path(__file__).resolve().parents[2] / "corpus" / "lambert"


def _lambert_sources() -> dict[str, str]:
    return {name: (LAMBERT / name).read_text() for name in ("lambert.vert", "lambert.frag")}


def test_the_package_is_callable_and_equals_the_function():
    from glslx.translate import translate

    sources = _lambert_sources()
    called = glslx.translate(sources, target="410 core")
    direct = translate(sources, target="410 core")
    assert called.ok and called.sources == direct.sources and called.manifest == direct.manifest


def test_a_linked_program_translates_like_its_sources():
    sources = _lambert_sources()
    program = Program([run_front_end(SourceFile(name, text), name.rsplit(".", 1)[1].replace("vert", "vertex")
                                     .replace("frag", "fragment")) for name, text in sources.items()])
    from_program = glslx.translate(program)
    assert from_program.ok
    assert from_program.sources == glslx.translate(sources).sources
