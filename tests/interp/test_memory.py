"""Asking the C library to keep freed memory is done once and is harmless elsewhere."""

from __future__ import annotations

from glslx.interp.memory import retain_freed_memory


def test_keeping_freed_memory_is_asked_once_and_answers_the_same_after():
    first = retain_freed_memory()
    assert isinstance(first, bool)
    assert retain_freed_memory() is first
