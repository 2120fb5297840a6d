"""Configurations (variants): a source checked under several macro sets.

Real shaders are configured by the preprocessor (``#ifdef USE_MAP``,
``#if defined(USE_FOG)``); a finding in one configuration is hidden in the
others.  A :class:`Variant` is a name and the macros it defines; the program
is built once per variant (each file's own source options plus the
variant's macros) and the findings are merged: one finding reported in
several variants is reported once, and one that only some variants have
names them (``[USE_MAP]``).

Variants come from ``--variant NAME=DEF,DEF...`` (``DEF`` is ``MACRO`` or
``MACRO=VALUE``), the configuration's ``variants`` table, or
``--all-configurations``: :func:`derive` collects the macros that the
sources test in ``#if``/``#ifdef``/``#ifndef``/``#elif`` but never define
(nor are predefined or given with ``-D``), and makes every combination of
them defined as 1 or undefined — at most :data:`MAX_CONFIGURATIONS` (64);
beyond six macros the rest stay undefined, with warning P087.  Lines that no
configuration makes active are reported (note P088).

>>> parse_variant("mapped=USE_MAP,NUM_LIGHTS=2")
Variant(name='mapped', defines=(('USE_MAP', '1'), ('NUM_LIGHTS', '2')))
>>> [v.name for v in derive(["#ifdef USE_MAP\\n#endif\\n#if defined(FOG) && !defined(LOCAL)\\n#define LOCAL\\n#endif\\n"])[0]]
['default', 'USE_MAP', 'FOG', 'USE_MAP+FOG']
"""

from __future__ import annotations

import itertools
import re

from .codes import declare
from .records import record
from .source_options import OptionError, parse_define

CODES: dict[str, tuple[str, str]] = declare(__name__, {
    "P087": ("configurations-cut", "more macros select code than configurations are built for; the rest stay undefined"),
    "P088": ("never-active-lines", "lines that no configuration makes active"),
})

MAX_CONFIGURATIONS = 64

_CONDITIONAL = re.compile(r"^[ \t]*#[ \t]*(ifdef|ifndef|if|elif)\b([^\n]*)$", re.M)
_DEFINE = re.compile(r"^[ \t]*#[ \t]*define[ \t]+([A-Za-z_]\w*)", re.M)
_IDENT = re.compile(r"\b[A-Za-z_]\w*\b")
_PREDEFINED = frozenset(("defined", "__VERSION__", "__LINE__", "__FILE__", "GL_ES", "GL_FRAGMENT_PRECISION_HIGH"))


@record(frozen=True)
class Variant:
    name: str
    defines: tuple[tuple[str, str], ...]


def parse_variant(text: str) -> Variant:
    """``NAME=DEF,DEF...`` (``NAME=`` alone: a variant with no macros)."""
    name, sep, body = text.partition("=")
    if not sep or not name.strip():
        raise OptionError(f"--variant wants NAME=MACRO[=VALUE],..., not {text!r}")
    return Variant(name.strip(), tuple(parse_define(item.strip()) for item in body.split(",") if item.strip()))


def from_table(table: dict, where: str) -> list[Variant]:
    """The configuration's ``variants = { name = ["MACRO", "MACRO=VALUE"] }``."""
    if not isinstance(table, dict):
        raise OptionError(f"{where}: variants must be a table name = [\"MACRO[=VALUE]\", ...]")
    out = []
    for name, items in table.items():
        if not isinstance(items, list) or not all(isinstance(item, str) for item in items):
            raise OptionError(f"{where}: variants.{name} must be a list of \"MACRO[=VALUE]\"")
        out.append(Variant(name, tuple(parse_define(item) for item in items)))
    return out


def tested_macros(texts: list[str], given: set[str] = frozenset()) -> list[str]:
    """Macros the conditionals of ``texts`` test that nothing defines, in order of first use."""
    defined = {m.group(1) for text in texts for m in _DEFINE.finditer(text)}
    seen: list[str] = []
    for text in texts:
        for match in _CONDITIONAL.finditer(text):
            directive, rest = match.groups()
            rest = rest.split("//", 1)[0]
            names = _IDENT.findall(rest)[:1] if directive in ("ifdef", "ifndef") else _IDENT.findall(rest)
            for name in names:
                if (name in _PREDEFINED or name.startswith("GL_") or name in defined or name in given
                        or name in seen or name[0].isdigit()):
                    continue
                seen.append(name)
    return seen


def derive(texts: list[str], given: set[str] = frozenset()) -> tuple[list[Variant], list[str]]:
    """Every configuration of the macros ``texts`` test (see the module),
    and the macros left out because of the bound."""
    macros = tested_macros(texts, given)
    limit = MAX_CONFIGURATIONS.bit_length() - 1
    kept, cut = macros[:limit], macros[limit:]
    variants = []
    for size in range(len(kept) + 1):
        for subset in itertools.combinations(kept, size):
            variants.append(Variant("+".join(subset) or "default", tuple((m, "1") for m in subset)))
    return variants, cut


def intersect(ranges_per_variant: list[list[tuple[int, int]]]) -> list[tuple[int, int]]:
    """The offsets skipped in every variant."""
    if not ranges_per_variant:
        return []
    common = sorted(ranges_per_variant[0])
    for ranges in ranges_per_variant[1:]:
        ranges = sorted(ranges)
        out = []
        i = j = 0
        while i < len(common) and j < len(ranges):
            start = max(common[i][0], ranges[j][0])
            end = min(common[i][1], ranges[j][1])
            if start < end:
                out.append((start, end))
            if common[i][1] < ranges[j][1]:
                i += 1
            else:
                j += 1
        common = out
    return common


__all__ = ["CODES", "MAX_CONFIGURATIONS", "Variant", "derive", "from_table", "intersect", "parse_variant",
           "tested_macros"]
