"""Every docstring example in the package runs as a doctest."""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

import glslx

MODULES = sorted(
    info.name for info in pkgutil.walk_packages(glslx.__path__, "glslx.")
    if not info.name.endswith("__main__")
)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_run(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0, f"{result.failed} of {result.attempted} examples failed in {name}"


def test_the_package_has_examples():
    attempted = sum(doctest.testmod(importlib.import_module(n)).attempted for n in ("glslx", "glslx.api"))
    assert attempted >= 3
