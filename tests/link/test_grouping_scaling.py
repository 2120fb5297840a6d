"""Grouping the files given into programs stays linear in a directory's
programs: piglit's directories hold hundreds of single-stage shaders, each
a program of its own that borrows no stage (several others have it)."""

from __future__ import annotations

import time

from glslx.link.grouping import group_files


def _single_stage(count: int) -> list[tuple[str, str]]:
    """``count`` vertex and ``count`` fragment shaders, no two with one stem:
    each lacks the other stage, which many programs beside it have."""
    files = [(f"dir/v{i:05d}.vert", "vertex") for i in range(count)]
    return files + [(f"dir/f{i:05d}.frag", "fragment") for i in range(count)]


def test_many_single_stage_shaders_in_one_directory_are_grouped_in_linear_time():
    files = _single_stage(30_000)
    started = time.process_time()
    groups = group_files(files, on_disk=False)
    seconds = time.process_time() - started
    assert [g.given for g in groups] == [[path] for path, _ in files]  # no program borrowed a stage
    # Linear: well under a second here; the quadratic scan took minutes.
    assert seconds < 10, seconds


def test_a_program_still_borrows_the_stage_that_one_other_program_has():
    files = [("dir/a.frag", "fragment"), ("dir/b.frag", "fragment"), ("dir/c.vert", "vertex")]
    groups = group_files(files, on_disk=False)
    assert sorted(sorted(g.given) for g in groups) == [["dir/a.frag", "dir/c.vert"], ["dir/b.frag", "dir/c.vert"]]
