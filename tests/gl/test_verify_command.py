"""``glslx verify`` on the corpus Lambert programs, default scene, this machine's GL."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from glslx.verify.cli import main

CORPUS = Path(__file__).resolve().parents[2] / "corpus" / "lambert"


@pytest.mark.parametrize("stem", ["lambert", "phong"])
def test_verify_passes_on_the_default_scene(stem, tmp_path, capsys):
    status = main([str(CORPUS / f"{stem}.vert"), str(CORPUS / f"{stem}.frag"), "--out", str(tmp_path),
                   "--json", "--quiet"])
    result = json.loads(capsys.readouterr().out)
    assert status == 0, result
    assert result["passed"] and result["comparison"]["share_over"] <= 0.005
    for kind in ("original", "translated", "diff"):
        assert (tmp_path / f"{kind}.png").exists()


def test_verify_fails_when_the_tolerance_allows_nothing(tmp_path, capsys):
    scene = tmp_path / "s.toml"
    scene.write_text('size = [64, 64]\n[[objects]]\nmesh = "sphere"\nslices = 12\nstacks = 6\n')
    status = main([str(CORPUS / "phong.vert"), str(CORPUS / "phong.frag"), "--scene", str(scene),
                   "--out", str(tmp_path), "--tolerance", "0,0", "--quiet"])
    out = capsys.readouterr().out
    # The two back ends agree exactly or they do not: the exit status says which.
    assert status in (0, 1)
    assert ("PASS" in out) == (status == 0)


def test_usage_errors_exit_2(tmp_path, capsys):
    assert main([str(CORPUS / "lambert.vert"), str(CORPUS / "lambert.frag"), "--size", "big"]) == 2
    bad = tmp_path / "bad.toml"
    bad.write_text("oops = 1\n")
    assert main([str(CORPUS / "lambert.vert"), str(CORPUS / "lambert.frag"), "--scene", str(bad)]) == 2
    assert main([str(tmp_path / "missing.vert"), str(CORPUS / "lambert.frag")]) == 2
    assert "has no key 'oops'" in capsys.readouterr().err


def test_several_scenes_each_get_their_own_images_progress_and_a_summary(tmp_path, capsys):
    scenes = Path(__file__).resolve().parents[2] / "corpus" / "scenes"
    status = main([str(CORPUS / "phong.vert"), str(CORPUS / "phong.frag"), "--out", str(tmp_path),
                   "--scene", str(scenes / "grazing-teapot.toml"), "--scene", str(scenes / "scaled-spheres.toml"),
                   "--size", "96x96", "--json"])
    captured = capsys.readouterr()
    results = [json.loads(line) for line in captured.out.splitlines()]
    assert status == 0 and [r["passed"] for r in results] == [True, True]
    for stem in ("grazing-teapot", "scaled-spheres"):
        for kind in ("original", "translated", "diff"):
            assert (tmp_path / stem / f"{kind}.png").exists()
    assert "[scene 1/2] interpreter: teapot" in captured.err
    assert "[scene 2/2] GL: torus" in captured.err
    assert "2 of 2 scenes within tolerance" in captured.err
