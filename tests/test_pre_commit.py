"""The pre-commit hook, end to end: ``pre-commit try-repo`` on throwaway repositories.

The hook repository is a snapshot of this checkout's working tree (the package
and ``.pre-commit-hooks.yaml``) committed in a temporary git repository, so the
test checks what is on disk, committed or not.  pre-commit builds a virtual
environment for the hook and pip-installs glslx into it, which needs the
package index.  One ``try-repo`` run per fixture repository.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGE_FILES = ("pyproject.toml", "README.md", ".pre-commit-hooks.yaml")

GOOD_VERT = "void main() { gl_FrontColor = gl_Color; gl_Position = ftransform(); }\n"
GOOD_FRAG = "void main() { gl_FragColor = gl_Color; }\n"
BAD_FRAG = "void main() {\n    gl_FragColor = gl_Color\n}\n"

pytestmark = pytest.mark.slow


def _environment(home: Path) -> dict[str, str]:
    env = dict(os.environ)
    env.update({
        "GIT_AUTHOR_NAME": "glslx tests", "GIT_AUTHOR_EMAIL": "tests@example.invalid",
        "GIT_COMMITTER_NAME": "glslx tests", "GIT_COMMITTER_EMAIL": "tests@example.invalid",
        "GIT_CONFIG_NOSYSTEM": "1", "GIT_CONFIG_GLOBAL": os.devnull,
        "PRE_COMMIT_HOME": str(home), "NO_COLOR": "1",
    })
    env.pop("GIT_DIR", None)
    env.pop("GIT_INDEX_FILE", None)
    return env


def _require_tools() -> None:
    if shutil.which("git") is None:
        pytest.fail("git is not installed; the pre-commit hook test needs it")
    probe = subprocess.run([sys.executable, "-m", "pre_commit", "--version"], capture_output=True, text=True)
    if probe.returncode != 0:
        pytest.fail("pre-commit is not installed in this environment; install the test extra "
                    "(pip install -e '.[test]') or `pip install pre-commit`")


def _git_repository(path: Path, files: dict[str, str], env: dict[str, str]) -> Path:
    path.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (path / name).parent.mkdir(parents=True, exist_ok=True)
        (path / name).write_text(text)
    for command in (["init", "-q", "-b", "main"], ["add", "-A"], ["commit", "-q", "--no-gpg-sign", "-m", "fixture"]):
        subprocess.run(["git", *command], cwd=path, env=env, check=True, capture_output=True)
    return path


@pytest.fixture(scope="module")
def hook_repository(tmp_path_factory) -> tuple[Path, dict[str, str]]:
    _require_tools()
    base = tmp_path_factory.mktemp("pre-commit")
    env = _environment(base / "home")
    snapshot = base / "hook-repo"
    snapshot.mkdir()
    for name in PACKAGE_FILES:
        shutil.copy2(ROOT / name, snapshot / name)
    shutil.copytree(ROOT / "glslx", snapshot / "glslx", ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    _git_repository(snapshot, {}, env)
    return snapshot, env


def _try_repo(repository: Path, hook_repo: Path, env: dict[str, str]) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "pre_commit", "try-repo", str(hook_repo), "glslx", "--all-files"],
        cwd=repository, env=env, capture_output=True, text=True, timeout=900,
    )


def test_hook_passes_on_a_good_program(hook_repository, tmp_path):
    hook_repo, env = hook_repository
    repository = _git_repository(tmp_path / "good", {
        "shaders/lambert.vert": GOOD_VERT, "shaders/lambert.frag": GOOD_FRAG, "notes.txt": "not a shader {\n",
    }, env)
    result = _try_repo(repository, hook_repo, env)
    assert result.returncode == 0, result.stdout + result.stderr
    assert any(line.startswith("glslx") and line.endswith("Passed") for line in result.stdout.splitlines()), result.stdout


def test_hook_fails_on_a_bad_program_with_the_diagnostic_line(hook_repository, tmp_path):
    hook_repo, env = hook_repository
    repository = _git_repository(tmp_path / "bad", {
        "glslx.toml": 'output-format = "concise"\n',
        "shaders/lambert.vert": GOOD_VERT, "shaders/broken.frag": BAD_FRAG,
    }, env)
    result = _try_repo(repository, hook_repo, env)
    lines = result.stdout.splitlines()
    assert result.returncode == 1, result.stdout + result.stderr
    assert any(line.startswith("glslx") and line.endswith("Failed") for line in lines), result.stdout
    assert any(line.startswith("shaders/broken.frag:3:1: error: S001 ") for line in lines), result.stdout
    assert not any(line.startswith("shaders/lambert.vert:") for line in lines), result.stdout
