"""Reading piglit's GLSL tests: compiler tests and ``.shader_test`` files.

Compiler tests (``.vert``, ``.frag``, ``.geom``) carry their expectation in a
comment block::

    // [config]
    // expect_result: fail
    // glsl_version: 1.10
    // check_link: true
    // [end config]

``.shader_test`` files are sections (``[require]``, ``[vertex shader]``,
``[fragment shader]``, ``[test]`` ...).  This module only reads them; the
runner lives with the interpreter and GL back ends.
"""

from __future__ import annotations

import glob
import os
import re
from pathlib import Path

from .records import field, record

STAGE_BY_SUFFIX = {".vert": "vertex", ".frag": "fragment", ".geom": "geometry"}

SHADER_SECTIONS = {
    "vertex shader": "vertex",
    "fragment shader": "fragment",
    "geometry shader": "geometry",
}


def piglit_root() -> Path | None:
    """The installed piglit tree: ``$GLSLX_PIGLIT``, else Debian's package."""
    env = os.environ.get("GLSLX_PIGLIT")
    candidates = [env] if env else []
    candidates += sorted(glob.glob("/usr/lib/*/piglit")) + ["/usr/lib/piglit"]
    for candidate in candidates:
        if candidate and (Path(candidate) / "tests" / "spec").is_dir():
            return Path(candidate)
    return None


_CONFIG = re.compile(r"\[config\](.*?)\[end config\]", re.S)
_COMMENT_LEAD = re.compile(r"^\s*(?://+|/\*+|\*+)?\s?")


def read_config(text: str) -> dict[str, str]:
    """The key/value pairs of a compiler test's ``[config]`` block (empty if none)."""
    match = _CONFIG.search(text)
    if not match:
        return {}
    config: dict[str, str] = {}
    for raw in match.group(1).splitlines():
        line = _COMMENT_LEAD.sub("", raw).strip().rstrip("*/").strip()
        if ":" in line:
            key, value = line.split(":", 1)
            config[key.strip()] = value.strip()
    return config


@record
class CompilerTest:
    path: Path
    stage: str
    text: str
    config: dict[str, str]

    @property
    def expect_pass(self) -> bool:
        return self.config.get("expect_result", "").lower() == "pass"

    @property
    def check_link(self) -> bool:
        return self.config.get("check_link", "false").lower() == "true"

    @property
    def glsl_version(self) -> str:
        return self.config.get("glsl_version", "1.10")

    @property
    def required_extensions(self) -> list[str]:
        return self.config.get("require_extensions", "").split()


def read_compiler_test(path: Path) -> CompilerTest | None:
    stage = STAGE_BY_SUFFIX.get(path.suffix)
    if stage is None:
        return None
    text = path.read_bytes().decode("utf-8", errors="surrogateescape")
    config = read_config(text)
    if "expect_result" not in config:
        return None
    return CompilerTest(path, stage, text, config)


@record
class ShaderSection:
    """One shader of a ``.shader_test``; ``line`` is the 1-based line of its
    first source line in the test file."""

    stage: str
    text: str
    line: int


@record
class ShaderTest:
    path: Path
    sections: dict[str, list[str]] = field(default_factory=dict)
    shaders: list[ShaderSection] = field(default_factory=list)
    passthrough_vertex: bool = False

    @property
    def requirements(self) -> list[str]:
        return [line.strip() for line in self.sections.get("require", []) if line.strip()]

    @property
    def has_test_section(self) -> bool:
        """Whether the file has a ``[test]`` section (even an empty one)."""
        return "test" in self.sections

    @property
    def has_program(self) -> bool:
        """Whether the file gives any shader (a passthrough vertex stage counts)."""
        return bool(self.shaders) or self.passthrough_vertex


_SECTION = re.compile(r"^\[([^\]]+)\]\s*$")


def read_shader_test(path: Path) -> ShaderTest:
    """Split a ``.shader_test`` file into its sections."""
    text = path.read_bytes().decode("utf-8", errors="surrogateescape")
    test = ShaderTest(path)
    current: str | None = None
    start_line = 0
    body: list[str] = []

    def flush() -> None:
        if current is None:
            return
        test.sections.setdefault(current, []).extend(body)
        if current in SHADER_SECTIONS:
            test.shaders.append(ShaderSection(SHADER_SECTIONS[current], "".join(body), start_line))
        elif current == "vertex shader passthrough":
            test.passthrough_vertex = True

    for number, line in enumerate(text.splitlines(keepends=True), start=1):
        match = _SECTION.match(line)
        if match:
            flush()
            current = match.group(1).strip().lower()
            start_line = number + 1
            body = []
        elif current is not None:
            body.append(line)
    flush()
    return test


def not_a_shader_test(path: Path) -> str | None:
    """Why the file at ``path`` is not a ``.shader_test`` (None when it is one).

    shader_runner reads a ``[require]`` section before it creates a context
    and fails a file without one ("[require] section missing"), so a file
    is a shader_test when it is text (no NUL byte, valid UTF-8) with a
    ``[require]`` line and something to run: a shader section or ``[test]``.
    Text, an empty file, binary data or a lone ``.frag`` is none of these.
    """
    data = Path(path).read_bytes()
    if not data.strip():
        return "empty file, not a shader_test"
    if b"\0" in data:
        return "binary data (a NUL byte), not a shader_test"
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        return f"not UTF-8 text (byte {error.start}), not a shader_test"
    headers = {m.group(1).strip().lower() for m in map(_SECTION.match, text.splitlines()) if m}
    if "require" not in headers:
        return "no [require] section: not a shader_test (shader_runner needs one)"
    if not headers & (set(SHADER_SECTIONS) | {"vertex shader passthrough", "test"}):
        return "no shader section and no [test] section: nothing to run"
    return None


def compiler_tests(root: Path, *relative: str) -> list[CompilerTest]:
    """Every compiler test (with a ``[config]`` block) under the given trees."""
    tests = []
    for rel in relative:
        for path in sorted((root / rel).rglob("*")):
            if path.is_file():
                test = read_compiler_test(path)
                if test is not None:
                    tests.append(test)
    return tests


def shader_tests(root: Path, *relative: str) -> list[ShaderTest]:
    """Every ``.shader_test`` under the given trees."""
    return [read_shader_test(p) for rel in relative for p in sorted((root / rel).rglob("*.shader_test"))]
