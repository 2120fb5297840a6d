"""Pausing Python's cyclic garbage collector over work that builds many
objects and makes no garbage cycles.

The front end allocates the nodes, spans and analysis records of a whole
file and keeps nearly all of them; the data flow and the lighting trace
allocate many small containers.  Every few hundred allocations the
collector scans the young objects, and each pass that reaches the older
generations walks every tree and analysis kept so far: over a long file, or
the many files of one ``glslx check``, that was about a third of the parse
and analysis time.  Nothing in glslx depends on when cycles are collected;
the collector catches up once the block is over.
"""

from __future__ import annotations

import gc


class paused_collector:  # noqa: N801 - used as a context manager, like contextlib's
    """The collector paused while the block runs, and left as it was found
    after it (disabled if the caller had disabled it)."""

    def __enter__(self) -> None:
        self.collecting = gc.isenabled()
        if self.collecting:
            gc.disable()

    def __exit__(self, *exc) -> None:
        if self.collecting:
            gc.enable()
