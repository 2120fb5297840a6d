"""Shared pytest options: ``--update-goldens`` rewrites golden files.

The tests run ``glslx check`` without its results cache (``GLSLX_NO_CACHE``,
inherited by the subprocesses they start), so each test computes what it
checks and no test leaves a ``.glslx_cache`` behind; the cache's own tests
(``tests/test_cache.py``) turn it on.
"""

import os

os.environ.setdefault("GLSLX_NO_CACHE", "1")


def pytest_addoption(parser):
    parser.addoption("--update-goldens", action="store_true", help="rewrite the committed golden outputs")
