"""The link fixtures in ``corpus/link``: one ``<case>.vert`` + ``<case>.frag``
pair per check, and clean programs that must link without a finding."""

from __future__ import annotations

from pathlib import Path

import pytest

from glslx.diagnostics import Severity
from glslx.frontend import front_end_bytes
from glslx.link import link
from glslx.program import Program

ROOT = Path(__file__).resolve().parents[2]
CORPUS = ROOT / "corpus" / "link"

EXPECTED = {
    "vuv-type-mismatch": ["L002"],
    "varying-not-declared-in-vertex": ["L001"],
    "varying-not-written": ["L003"],
    "varying-not-read": ["L004"],
    "invariant-mismatch": ["L005"],
    "centroid-mismatch": ["L006"],
    "uniform-type-mismatch": ["L010"],
    "uniform-struct-mismatch": ["L010"],
    "uniform-precision-mismatch": ["L011"],
    "missing-main": ["L030"],
    "position-not-written": ["L040"],
    "version-mismatch": ["L042"],
    "clean-interface": [],
    "clean-es": [],
}


def load(*paths: Path) -> Program:
    shaders = []
    for path in paths:
        stage = "vertex" if path.suffix == ".vert" else "fragment"
        front = front_end_bytes(str(path.relative_to(ROOT)), path.read_bytes(), stage)
        assert not front.has_errors, [(d.code, d.message) for d in front.diagnostics]
        shaders.append(front)
    return Program(shaders)


def test_every_fixture_is_listed():
    stems = {p.stem for p in CORPUS.glob("*.vert")} | {p.stem for p in CORPUS.glob("*.frag")}
    assert stems == set(EXPECTED)


@pytest.mark.parametrize("case", sorted(EXPECTED))
def test_fixture_links_with_exactly_the_expected_codes(case):
    found = link(load(CORPUS / f"{case}.vert", CORPUS / f"{case}.frag"))
    assert sorted(d.code for d in found) == EXPECTED[case], [(d.code, d.message) for d in found]
    for diagnostic in found:
        assert diagnostic.help and diagnostic.source is not None
        assert diagnostic.span.end >= diagnostic.span.start


@pytest.mark.parametrize("case", [c for c, codes in EXPECTED.items() if codes and codes[0] in ("L002", "L005", "L006", "L010", "L011")])
def test_mismatches_label_the_other_stage(case):
    (diagnostic,) = link(load(CORPUS / f"{case}.vert", CORPUS / f"{case}.frag"))
    assert diagnostic.source.path.endswith(".frag")
    (other,) = diagnostic.labels
    assert other.source is not None and other.source.path.endswith(".vert")
    assert "vertex" in other.message


def test_bundled_lambert_program_links_clean():
    lambert = ROOT / "corpus" / "lambert"
    assert link(load(lambert / "lambert.vert", lambert / "lambert.frag")) == []


def test_read_but_not_written_is_only_a_warning_in_es():
    vert = b"#version 100\nattribute vec4 p;\nvarying mediump vec2 uv;\nvoid main() { gl_Position = p; }\n"
    frag = b"#version 100\nprecision mediump float;\nvarying vec2 uv;\nvoid main() { gl_FragColor = vec4(uv, 0.0, 1.0); }\n"
    program = Program([front_end_bytes("a.vert", vert, "vertex"), front_end_bytes("a.frag", frag, "fragment")])
    (diagnostic,) = link(program)
    assert diagnostic.code == "L003" and diagnostic.severity is Severity.WARNING


def test_position_not_written_is_only_a_warning_in_es():
    vert = b"#version 100\nvoid main() { }\n"
    (diagnostic,) = link(Program([front_end_bytes("a.vert", vert, "vertex")]))
    assert diagnostic.code == "L040" and diagnostic.severity is Severity.WARNING
