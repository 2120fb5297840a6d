"""Keeping freed memory in the process between frames (glibc only).

A draw allocates and frees tens of megabytes of numpy temporaries (one
array per operation of every invocation's program, per fragment values,
...).  By default glibc hands blocks above a dynamic threshold out as fresh
``mmap`` regions and gives freed memory at the top of the heap back to the
system, so the next frame takes the same memory again page by page:
thousands of page faults a frame on the benchmark scene, a large part of
its time.  :func:`retain_freed_memory` asks glibc once to serve blocks up to
:data:`MMAP_THRESHOLD` from the heap and to keep :data:`TOP_PAD` of freed
memory at its top; the memory stays in the process (its peak), and the
work of a frame does not change.  Elsewhere it does nothing, and
``GLSLX_KEEP_FREED_MEMORY=0`` in the environment turns it off.
"""

from __future__ import annotations

import ctypes
import os
import sys

#: Blocks up to this size come from the heap (glibc ``M_MMAP_THRESHOLD``).
MMAP_THRESHOLD = 32 << 20
#: Freed memory kept at the top of the heap (glibc ``M_TOP_PAD``).
TOP_PAD = 64 << 20

_M_TOP_PAD = -2
_M_MMAP_THRESHOLD = -3
_retained = None


def retain_freed_memory() -> bool:
    """Ask glibc (once per process) to keep freed memory for reuse; whether it does."""
    global _retained
    if _retained is None:
        _retained = _ask_glibc()
    return _retained


def _ask_glibc() -> bool:
    if not sys.platform.startswith("linux") or os.environ.get("GLSLX_KEEP_FREED_MEMORY") == "0":
        return False
    try:
        mallopt = ctypes.CDLL(None).mallopt  # the C library the process runs on
    except (OSError, AttributeError):  # no C library with mallopt
        return False
    mallopt.argtypes = (ctypes.c_int, ctypes.c_int)
    mallopt.restype = ctypes.c_int
    answers = [mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD), mallopt(_M_TOP_PAD, TOP_PAD)]
    return all(answers)
