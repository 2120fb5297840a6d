"""Preprocessor conformance against the piglit test suite.

Piglit is found through ``GLSLX_PIGLIT`` (default: the Debian install path);
the tests skip when it is absent.  A compiler test file carries a
``[config]`` block with ``expect_result: pass|fail``; for a
preprocessor-only check a file "fails" when any error is reported.  Files
expected to pass must preprocess without error; files expected to fail are
judged only when the failure is the preprocessor's to find (listed below;
the rest fail for type or grammar reasons).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from glslx.piglit import piglit_root
from glslx.source import SourceFile
from glslx.syntax.preprocess import preprocess
from glslx.version import Version

PIGLIT = piglit_root() or Path("piglit-not-installed")
SPEC = PIGLIT / "tests" / "spec"

pytestmark = [pytest.mark.piglit]


def test_piglit_is_installed():
    assert SPEC.is_dir(), "piglit is not installed (run scripts/setup, or set GLSLX_PIGLIT)"

#: Files expected to fail because of a preprocessor error.
PREPROCESSOR_FAILURES = [
    "glsl-1.10/compiler/extension-semicolon.frag",
    "glsl-1.10/compiler/invalid-version-es.vert",
    "glsl-1.10/compiler/invalid-version.vert",
    "glsl-1.10/compiler/literals/invalid-string.vert",
    "glsl-1.10/compiler/preprocessor/stringification.frag",
    "glsl-1.10/compiler/version-0.frag",
    "glsl-1.10/compiler/version-0.vert",
    "glsl-1.10/compiler/version-18446744073709551615.frag",
    "glsl-1.10/compiler/version-18446744073709551615.vert",
    "glsl-1.10/compiler/version-4294967295.frag",
    "glsl-1.10/compiler/version-4294967295.vert",
    "glsl-1.10/preprocessor/bogus-extension-test.frag",
    "glsl-1.10/preprocessor/divide-by-zero.vert",
    "glsl-1.10/preprocessor/extension-macro-expansion.vert",
    "glsl-1.10/preprocessor/modulus-by-zero.vert",
    "glsl-1.10/preprocessor/redefine-01.vert",
    "glsl-1.10/preprocessor/redefine-02.vert",
    "glsl-es-1.00/compiler/precision-qualifiers/precision-fs-highp-02.frag",
]

#: For render tests: lines that must survive preprocessing, and lines that must not.
SHADER_TEST_BRANCHES = {
    "elif-1.shader_test": (["r.y = 1.0;"], ["r.x = 1.0;", "r.z = 1.0;"]),
    "elif-2.shader_test": (["r.x = 1.0;"], ["r.y = 1.0;", "r.z = 1.0;"]),
    "extension-defined-test.shader_test": (["gl_FragData[0]"], ["gl_FragColor"]),
    "extension-if-1.shader_test": (["gl_FragData[0]"], ["gl_FragColor"]),
    "if-0-define-macro.shader_test": (["vec4( ( 0.25 + 0.25 ) )"], []),
    "if-0.shader_test": (["+= vec4(0.3)"], ["+= vec4(0.5)"]),
    "if-1-define-macro.shader_test": (["vec4( 0.25 )"], ["0.5 *"]),
    "if-1-define-nested-macro.shader_test": (["vec4( 0.25 )"], ["+"]),
    "if-1.shader_test": (["+= vec4(0.5)"], ["+= vec4(0.3)"]),
    "if-defined.shader_test": (["gl_FragColor.y = 1.0;"], ["gl_FragColor.x = 1.0;"]),
    "if-eq.shader_test": (["+= vec4(0.5)"], ["+= vec4(0.3)"]),
    "ifdef.shader_test": (["gl_FragColor.y = 1.0;"], ["gl_FragColor.x = 1.0;"]),
    "ifndef.shader_test": (["gl_FragColor.x = 1.0;"], ["gl_FragColor.y = 1.0;"]),
    "multi-line-define.shader_test": (["( ( 0.25 ) + ( 0.25 ) )"], []),
    "nested-if-1.shader_test": (["r.y = 1.0;"], ["r.x = 1.0;", "r.z = 1.0;"]),
    "nested-if-2.shader_test": (["r.y = 1.0;"], ["r.x = 1.0;", "r.z = 1.0;"]),
    "nested-if-elif.shader_test": (["r.x = 1.0;"], ["r.y = 1.0;", "r.z = 1.0;"]),
    "not-defined.shader_test": (["gl_FragColor.x = 1.0;"], ["gl_FragColor.y = 1.0;"]),
}


def _compiler_files() -> list[Path]:
    if not SPEC.is_dir():
        return []
    found: list[Path] = []
    for version in ("glsl-1.10", "glsl-1.20", "glsl-es-1.00"):
        for sub in ("compiler", "preprocessor"):
            root = SPEC / version / sub
            if root.is_dir():
                found += sorted(p for p in root.rglob("*") if p.suffix in (".vert", ".frag"))
    return [p for p in found if "expect_result" in p.read_bytes().decode("utf-8", errors="replace")]


def _config(text: str) -> tuple[str | None, Version]:
    expect = re.search(r"expect_result:\s*(\w+)", text)
    version = re.search(r"glsl_version:\s*([\d.]+)", text)
    default = Version(110)
    if version:
        number = int(round(float(version.group(1)) * 100))
        default = Version(100, "es") if number == 100 else Version(number)
    return (expect.group(1) if expect else None), default


def _preprocess_file(path: Path, **kw):
    source = SourceFile.from_bytes(str(path), path.read_bytes())
    return preprocess(source, **kw)


def _rel(path: Path) -> str:
    return path.relative_to(SPEC).as_posix()


def _errors(pp) -> list[str]:
    return [f"{d.code} {d.message}" for d in pp.diagnostics if d.is_error]


FILES = _compiler_files()


@pytest.mark.parametrize("path", FILES, ids=_rel)
def test_piglit_compiler_file(path: Path):
    text = path.read_bytes().decode("utf-8", errors="surrogateescape")
    expect, default = _config(text)
    assert expect is not None, "collected files all have an expect_result"
    pp = _preprocess_file(path, default_version=default)
    if expect == "pass":
        assert not _errors(pp)
    elif _rel(path) in PREPROCESSOR_FAILURES:
        assert _errors(pp)
    else:
        # Fails for non-preprocessor reasons; nothing for the preprocessor
        # to find.  Say so instead of passing silently.
        assert not _errors(pp)


def test_preprocessor_failure_list_exists():
    for rel in PREPROCESSOR_FAILURES:
        assert (SPEC / rel).is_file(), rel


def _shader_sections(path: Path) -> list[tuple[str, str]]:
    sections: list[tuple[str, str]] = []
    current: str | None = None
    lines: list[str] = []
    for line in path.read_text().splitlines(keepends=True):
        header = re.match(r"\[(.*)\]\s*$", line)
        if header:
            if current is not None:
                sections.append((current, "".join(lines)))
            name = header.group(1)
            current = name if name in ("vertex shader", "fragment shader") else None
            lines = []
        elif current is not None:
            lines.append(line)
    if current is not None:
        sections.append((current, "".join(lines)))
    return sections


SHADER_TESTS = sorted((SPEC / "glsl-1.10" / "preprocessor").glob("*.shader_test")) if SPEC.is_dir() else []


@pytest.mark.parametrize("path", SHADER_TESTS, ids=lambda p: p.name)
def test_piglit_render_test_selects_the_expected_branch(path: Path):
    sections = _shader_sections(path)
    assert sections
    for kind, text in sections:
        suffix = ".frag" if kind.startswith("fragment") else ".vert"
        pp = preprocess(SourceFile(path.name + suffix, text))
        assert not _errors(pp), kind
        if kind == "fragment shader" and path.name in SHADER_TEST_BRANCHES:
            present, absent = SHADER_TEST_BRANCHES[path.name]
            normalised = " ".join(pp.text.split())
            for snippet in present:
                assert snippet in normalised, snippet
            for snippet in absent:
                assert snippet not in normalised, snippet
