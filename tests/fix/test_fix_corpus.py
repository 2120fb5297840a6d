"""``--fix --unsafe-fixes`` over every corpus directory: no file gains an error,
the result is a fixed point (nothing applicable is left), and every fixed
code is gone from the files it was fixed in."""

from __future__ import annotations

import shutil
from collections import Counter
from pathlib import Path

import pytest

from glslx.checking import check_file
from glslx.cli import main
from glslx.fix.apply import applicable
from glslx.rules.selection import Selection
from glslx.stages import stage_from_filename

CORPUS = Path(__file__).resolve().parents[2] / "corpus"
SHADERS = ("*.vert", "*.frag", "*.geom", "*.glsl")


def _reports(paths):
    out = {}
    for path in paths:
        stage = stage_from_filename(str(path))
        if stage is None:
            continue
        out[path.name] = check_file(str(path), path.read_bytes(), stage, Selection.build()).diagnostics
    return out


@pytest.mark.parametrize("directory", ["bench", "lambert", "large", "link", "translate"])
def test_fixing_a_corpus_directory_adds_no_error_and_reaches_a_fixed_point(directory, tmp_path, capsys):
    source = CORPUS / directory
    files = sorted(p for pattern in SHADERS for p in source.glob(pattern))
    for path in files:
        shutil.copyfile(path, tmp_path / path.name)
    copies = [tmp_path / p.name for p in files]
    before = _reports(copies)
    main(["check", "--fix", "--unsafe-fixes", "--output-format", "concise", *map(str, copies)])
    captured = capsys.readouterr()
    assert "would give it errors" not in captured.err
    after = _reports(copies)
    for name, diagnostics in after.items():
        errors_before = Counter(d.code for d in before[name] if d.is_error)
        errors_after = Counter(d.code for d in diagnostics if d.is_error)
        assert errors_after <= errors_before, name
        left = [d.code for d in diagnostics if applicable(d.fix, unsafe=True)]
        assert not left, (name, left)
    # A second run has nothing to do.
    assert main(["check", "--diff", "--unsafe-fixes", *map(str, copies)]) in (0, 1)
    assert capsys.readouterr().out == ""
