"""The front end runs with Python's cyclic collector paused and leaves it as
it found it (the collector's rescans of the growing trees cost about a third
of parse and analysis on long files)."""

from __future__ import annotations

import gc
from pathlib import Path

from glslx.frontend import collection_paused, run_front_end
from glslx.source import SourceFile

LARGE = Path(__file__).resolve().parent.parent / "corpus" / "large" / "forward-lights.frag"


def _collections_during_front_end() -> int:
    started = []

    def count(phase, info):
        if phase == "start":
            started.append(info["generation"])

    source = SourceFile(str(LARGE), LARGE.read_text())
    gc.callbacks.append(count)
    try:
        front = run_front_end(source, "fragment")
    finally:
        gc.callbacks.remove(count)
    assert front.analysis is not None and not front.has_errors
    return len(started)


def test_no_collection_runs_during_the_front_end_of_a_long_file():
    assert gc.isenabled()
    # One collection may start as the collector is enabled again (it scans
    # the new objects once); the unpaused front end ran dozens on this file.
    assert _collections_during_front_end() <= 1
    assert gc.isenabled()


def test_a_disabled_collector_stays_disabled():
    gc.disable()
    try:
        _collections_during_front_end()
        assert not gc.isenabled()
    finally:
        gc.enable()


def test_the_collector_is_restored_when_the_block_raises():
    try:
        with collection_paused():
            assert not gc.isenabled()
            raise ValueError("stop")
    except ValueError:
        pass
    assert gc.isenabled()
