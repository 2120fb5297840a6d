"""The rewrites ask the target's flags, never its profile or version number."""

from __future__ import annotations

import ast
from pathlib import Path

import glslx.translate as translate
from glslx.translate.target import TARGETS, SourceLanguage, Target
from glslx.version import Version

PACKAGE = Path(translate.__file__).parent

#: merge.py compares the source versions of the shaders it merges into one
#: (choosing the highest #version); it asks nothing of the target.
SOURCE_VERSION_ARITHMETIC = {"merge.py"}


def _attribute_reads(path: Path, name: str) -> list[int]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return [node.lineno for node in ast.walk(tree) if isinstance(node, ast.Attribute) and node.attr == name]


def test_no_translate_module_but_the_targets_asks_is_es():
    offenders = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        if path.name in {"target.py"} | SOURCE_VERSION_ARITHMETIC:
            continue
        lines = _attribute_reads(path, "is_es") + _attribute_reads(path, "is_desktop")
        if lines:
            offenders[str(path.relative_to(PACKAGE))] = lines
    assert offenders == {}


def test_no_rewrite_compares_version_numbers():
    offenders = {}
    for path in sorted((PACKAGE / "rewrite").glob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.Compare):
                names = {n.attr for n in ast.walk(node) if isinstance(n, ast.Attribute)}
                if "number" in names:
                    offenders.setdefault(path.name, []).append(node.lineno)
    assert offenders == {}


def test_every_target_declares_every_flag_of_the_base_class():
    flags = [name for name in vars(Target) if name.isupper()]
    assert "UNIFORM_INITIALIZERS" in flags and "VERSION_ON_FIRST_LINE" in flags
    for cls in TARGETS:
        for flag in flags:
            assert hasattr(cls, flag), (cls.__name__, flag)


def test_es_target_flags_differ_from_desktop_where_the_languages_do():
    es, core = Target.named("300 es"), Target.named("330 core")
    for flag in ("UNIFORM_INITIALIZERS", "NONCONSTANT_GLOBAL_INITIALIZERS", "IMPLICIT_ARRAY_SIZES"):
        assert getattr(core, flag) is True and getattr(es, flag) is False, flag
    for flag in ("WRITES_PRECISION", "DEFINES_GL_ES", "VERSION_ON_FIRST_LINE", "ONE_SHADER_PER_STAGE"):
        assert getattr(core, flag) is False and getattr(es, flag) is True, flag


def test_core_since_reads_the_column_of_the_target_language():
    es, core = Target.named("300 es"), Target.named("330 core")
    assert core.core_since(140, None) and not core.core_since(400, None)
    assert es.core_since(110, 300) and not es.core_since(140, None)


def test_source_language_flags():
    assert SourceLanguage.of(None).IMPLICIT_CONVERSIONS is False  # no #version: 1.10
    assert SourceLanguage.of(Version(120)).IMPLICIT_CONVERSIONS is True
    assert SourceLanguage.of(Version(100, "es")).IMPLICIT_CONVERSIONS is False
    assert SourceLanguage.of(Version(100, "es")).IMPLICIT_ARRAY_SIZES is False
    assert SourceLanguage.of(Version(300, "es")).MODERN_ES is True
    assert SourceLanguage.of(Version(130)).MODERN and not SourceLanguage.of(Version(130)).MODERN_ES
