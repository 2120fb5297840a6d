"""glslx's own sources pass its ruff configuration (``[tool.ruff]`` in
pyproject.toml: pycodestyle, pyflakes, import sorting, bugbear), as CI
checks before the tests and the pre-commit hook checks on every commit."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def _ruff() -> list[str]:
    found = shutil.which("ruff", path=str(Path(sys.executable).parent)) or shutil.which("ruff")
    if found is None:
        pytest.fail("ruff is not installed: `pip install -e '.[test]'` installs the pinned version")
    return [found]


def test_the_sources_pass_ruff():
    result = subprocess.run(_ruff() + ["check", "--no-cache", "glslx", "tests", "benchmarks", "scripts"],
                            cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def test_the_pre_commit_configuration_pins_the_ruff_of_the_test_extra():
    import re

    pinned = re.search(r'"ruff==([0-9.]+)"', (ROOT / "pyproject.toml").read_text()).group(1)
    assert f"rev: v{pinned}\n" in (ROOT / ".pre-commit-config.yaml").read_text()
