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
(nor are predefined or given with ``-D``; ``GL_``-prefixed names an engine
defines count, see :func:`tested_macros`), and makes every combination of
their states: undefined, defined as 1, and for a macro an ``#if`` compares
with an integer constant (``#if UNITS > 1``, ``#if MAX_BONES == 4``) the
values that change the comparisons' outcome (:func:`macro_values`; the
configuration is named ``UNITS=2``).  At most :data:`MAX_CONFIGURATIONS`
(64) are made: macros are taken in order of first use while the count
stays within it (six macros of two states); a macro read only under
``#ifdef P`` is defined only where ``P`` is (:func:`requirements`: elsewhere
its state changes nothing); a macro whose values do not fit is tried as
undefined and 1 only, and the macros after one that does not fit at all
stay undefined, with warning P087 naming what was left out.  Lines that no derived configuration
makes active are reported (note P088).

>>> parse_variant("mapped=USE_MAP,NUM_LIGHTS=2")
Variant(name='mapped', defines=(('USE_MAP', '1'), ('NUM_LIGHTS', '2')))
>>> [v.name for v in derive(["#ifdef USE_MAP\\n#endif\\n#if defined(FOG) && !defined(LOCAL)\\n#define LOCAL\\n#endif\\n"])[0]]
['default', 'USE_MAP', 'FOG', 'USE_MAP+FOG']
>>> [v.name for v in derive(["#if UNITS > 1\\n#endif\\n"])[0]]
['default', 'UNITS', 'UNITS=2']
"""

from __future__ import annotations

import itertools
import re

from .codes import declare
from .records import record
from .source_options import OptionError, parse_define
from .syntax.pp_extensions import KNOWN_EXTENSIONS

CODES: dict[str, tuple[str, str]] = declare(__name__, {
    "P087": ("configurations-cut", "more macros select code than configurations are built for; the rest stay undefined"),
    "P088": ("never-active-lines", "lines that no derived configuration makes active"),
})

MAX_CONFIGURATIONS = 64

_CONDITIONAL = re.compile(r"^[ \t]*#[ \t]*(ifdef|ifndef|if|elif)\b([^\n]*)$", re.M)
_DEFINE = re.compile(r"^[ \t]*#[ \t]*define[ \t]+([A-Za-z_]\w*)", re.M)
_IDENT = re.compile(r"\b[A-Za-z_]\w*\b")
_PREDEFINED = frozenset(("defined", "__VERSION__", "__LINE__", "__FILE__", "GL_ES", "GL_FRAGMENT_PRECISION_HIGH"))
_IMPORT_DEFINES = re.compile(r"^[ \t]*#[ \t]*pragma[ \t]+import_defines[ \t]*\(([^)\n]*)\)", re.M)


@record(frozen=True)
class Variant:
    name: str
    defines: tuple[tuple[str, str], ...]


def parse_variant(text: str) -> Variant:
    """``NAME=DEF,DEF...`` (``NAME=`` alone: a variant with no macros)."""
    name, sep, body = text.partition("=")
    if not sep or not name.strip():
        raise OptionError(f"--variant wants NAME=MACRO[=VALUE],..., not {text!r}")
    return Variant(name.strip(), tuple(parse_define(item.strip(), "--variant") for item in body.split(",") if item.strip()))


def from_table(table: dict, where: str) -> list[Variant]:
    """The configuration's ``variants = { name = ["MACRO", "MACRO=VALUE"] }``."""
    if not isinstance(table, dict):
        raise OptionError(f"{where}: variants must be a table name = [\"MACRO[=VALUE]\", ...]")
    out = []
    for name, items in table.items():
        if not isinstance(items, list) or not all(isinstance(item, str) for item in items):
            raise OptionError(f"{where}: variants.{name} must be a list of \"MACRO[=VALUE]\"")
        out.append(Variant(name, tuple(parse_define(item, f"{where}: variants.{name}") for item in items)))
    return out


def _integer(text: str) -> int:
    """A preprocessor integer constant (GLSL 1.10 §3.3: "integer constants
    ... decimal, octal, or hexadecimal")."""
    lowered = text.lower()
    if lowered.startswith(("0x", "+0x", "-0x")):
        return int(lowered, 16)
    digits = lowered.lstrip("+-")
    if len(digits) > 1 and digits.startswith("0"):
        return int(lowered, 8)
    return int(lowered)


def _is_extension_name(name: str) -> bool:
    """Whether ``name`` reads as an extension's macro (``GL_ARB_texture_rectangle``:
    a driver defines it when it supports the extension), not an engine's
    (``GL_LIGHTING``, all capitals)."""
    return name.startswith("GL_") and any(c.islower() for c in name)


def _skipped(name: str) -> bool:
    return name in _PREDEFINED or name in KNOWN_EXTENSIONS or name[0].isdigit()


def _imported(texts: list[str]) -> set[str]:
    """The names of every ``#pragma import_defines(A, B)`` (OpenSceneGraph's
    list of the macros the engine may define before compiling)."""
    return {name for text in texts for match in _IMPORT_DEFINES.finditer(text)
            for name in _IDENT.findall(match.group(1))}


def tested_macros(texts: list[str], given: set[str] = frozenset()) -> list[str]:
    """Macros the conditionals of ``texts`` test that nothing defines, in order of first use.

    GLSL 1.10 §3.3 reserves ``GL_`` names for ``#define`` in a shader ("All
    macro names prefixed with "GL_" ... are also reserved"), but testing one
    is legal, and engines define some before compiling (OpenSceneGraph's
    ``GL_LIGHTING``): those count as other macros.  The predefined macros
    (``GL_ES``, ``__VERSION__`` ...), the extension macros glslx knows, and
    other extension-like names (``GL_EXT_foo``, which the driver defines)
    do not, unless ``#pragma import_defines`` names them."""
    defined = {m.group(1) for text in texts for m in _DEFINE.finditer(text)}
    imported = _imported(texts)
    seen: list[str] = []
    for text in texts:
        for match in _CONDITIONAL.finditer(text):
            directive, rest = match.groups()
            rest = rest.split("//", 1)[0]
            names = _IDENT.findall(rest)[:1] if directive in ("ifdef", "ifndef") else _IDENT.findall(rest)
            for name in names:
                if (_skipped(name) or name in defined or name in given or name in seen
                        or (_is_extension_name(name) and name not in imported)):
                    continue
                seen.append(name)
    return seen


def _compared(texts: list[str], name: str) -> list[tuple[str, int]]:
    """``(op, N)`` of each comparison ``name op N`` in an ``#if``/``#elif``
    (``N op name`` is turned round), in order, without repeats."""
    found: list[tuple[str, int]] = []
    pattern = _comparisons(name)
    for text in texts:
        for match in _CONDITIONAL.finditer(text):
            directive, rest = match.groups()
            if directive not in ("if", "elif"):
                continue
            for hit in pattern.finditer(rest.split("//", 1)[0]):
                if hit.group("op1"):
                    item = (hit.group("op1"), _integer(hit.group("n1")))
                else:
                    item = (_MIRROR[hit.group("op2")], _integer(hit.group("n2")))
                if item not in found:
                    found.append(item)
    return found


def _classes(comparisons: list[tuple[str, int]]) -> list[tuple[int, tuple[bool, ...]]]:
    """One value per different outcome of ``comparisons``, with the outcome:
    1 where it is one, else the least non-negative one."""
    candidates = sorted({1} | {n + d for _, n in comparisons for d in (-1, 0, 1)})
    classes: dict[tuple[bool, ...], list[int]] = {}
    for value in candidates:
        classes.setdefault(tuple(_OPS[op](value, n) for op, n in comparisons), []).append(value)
    chosen = []
    for outcome, members in classes.items():
        value = 1 if 1 in members else min((v for v in members if v >= 0), default=max(members))
        chosen.append((value, outcome))
    return sorted(chosen, key=lambda pair: (pair[0] != 1, pair[0]))


def macro_values(texts: list[str], name: str) -> list[str]:
    """The values configurations give macro ``name``, undefined aside: ``1``,
    and for each comparison of it with an integer constant in an ``#if`` or
    ``#elif`` (``NAME > 1``, ``4 == NAME``), the values on either side of
    the constant, one per different outcome of all its comparisons.

    >>> macro_values(["#if UNITS > 1\\n#endif\\n"], "UNITS")
    ['1', '2']
    >>> macro_values(["#if N >= 2 && N <= 4\\n#elif N == 0\\n#endif\\n"], "N")
    ['1', '0', '2', '5']
    """
    comparisons = _compared(texts, name)
    if not comparisons:
        return ["1"]
    return [str(value) for value, _ in _classes(comparisons)]


def value_ranges(texts: list[str], macros) -> dict[tuple[str, str], str]:
    """For each value :func:`macro_values` gives a macro of ``macros``, the
    ``#if`` expression true for every value of the same outcome: a guard of
    a derived configuration then also holds for the values it stands for
    (``UNITS=2`` for any ``UNITS > 1``).

    >>> value_ranges(["#if UNITS > 1\\n#endif\\n"], ["UNITS"])
    {('UNITS', '1'): 'UNITS <= 1', ('UNITS', '2'): 'UNITS > 1'}
    """
    out: dict[tuple[str, str], str] = {}
    for name in macros:
        comparisons = _compared(texts, name)
        for value, outcome in _classes(comparisons) if comparisons else ():
            terms = [f"{name} {op if holds else _INVERSE[op]} {n}" for (op, n), holds in zip(comparisons, outcome)]
            out[(name, str(value))] = " && ".join(terms)
    return out


def _comparisons(name: str) -> re.Pattern:
    escaped = re.escape(name)
    return re.compile(
        rf"(?<![\w.]){escaped}\s*(?P<op1>==|!=|>=|<=|>|<)\s*(?P<n1>[+-]?(?:0[xX][0-9a-fA-F]+|\d+))[uU]?\b"
        rf"|(?<![\w.])(?P<n2>(?:0[xX][0-9a-fA-F]+|\d+))[uU]?\s*(?P<op2>==|!=|>=|<=|>|<)\s*{escaped}\b")


_OPS = {"==": lambda a, b: a == b, "!=": lambda a, b: a != b, ">": lambda a, b: a > b,
        ">=": lambda a, b: a >= b, "<": lambda a, b: a < b, "<=": lambda a, b: a <= b}
_MIRROR = {"==": "==", "!=": "!=", ">": "<", ">=": "<=", "<": ">", "<=": ">="}
_INVERSE = {"==": "!=", "!=": "==", ">": "<=", ">=": "<", "<": ">=", "<=": ">"}


def _label(name: str, value: str) -> str:
    return name if value == "1" else f"{name}={value}"


_LINE_DIRECTIVE = re.compile(r"[ \t]*#[ \t]*(\w+)(.*)")
_DEFINED_TERM = re.compile(r"\s*!?\s*defined\s*(?:\(\s*([A-Za-z_]\w*)\s*\)|([A-Za-z_]\w*))\s*\Z")


def _requires(condition: str) -> set[str]:
    """The macros an ``#if`` condition needs defined to be true: the
    ``defined(P)`` terms of a conjunction (none where ``||`` or ``!`` makes
    it less plain)."""
    if "||" in condition or "?" in condition:
        return set()
    out = set()
    for term in condition.split("&&"):
        match = _DEFINED_TERM.match(term)
        if match and not term.strip().startswith("!"):
            out.add(match.group(1) or match.group(2))
    return out


def requirements(texts: list[str], macros: list[str]) -> dict[str, set[str]]:
    """For each macro of ``macros``, the other macros of ``macros`` that
    every line naming it lies under an ``#ifdef P`` (or ``#if defined(P)
    && ...``) group of: where one of them is undefined those lines are
    skipped, so the macro's own state changes nothing (``#if UNITS > 1``
    inside ``#ifdef USE_TEX``).  A macro named in a ``#define`` (it may be
    used anywhere through it) or ``#undef`` has none.

    >>> requirements(["#ifdef USE_TEX\\n#if UNITS > 1\\nx\\n#endif\\n#endif\\n"], ["USE_TEX", "UNITS"])
    {'USE_TEX': set(), 'UNITS': {'USE_TEX'}}
    """
    wanted = set(macros)
    found: dict[str, set[str] | None] = {name: None for name in macros}

    def seen(name: str, needed: set[str]) -> None:
        before = found[name]
        found[name] = set(needed) if before is None else before & needed

    for text in texts:
        stack: list[set[str]] = []
        for line in text.split("\n"):
            names = [n for n in _IDENT.findall(line.split("//", 1)[0]) if n in wanted]
            needed = set().union(*stack) if stack else set()
            match = _LINE_DIRECTIVE.match(line)
            directive = match.group(1) if match else ""
            if directive in ("define", "undef"):
                for name in names:
                    found[name] = set()
                continue
            if directive in ("elif", "else", "endif") and stack:
                stack.pop()
                needed = set().union(*stack) if stack else set()
            for name in names:
                seen(name, needed - {name})
            if directive == "ifdef":
                stack.append(set(_IDENT.findall(match.group(2))[:1]) & wanted)
            elif directive == "if":
                stack.append(_requires(match.group(2).split("//", 1)[0]) & wanted)
            elif directive in ("ifndef", "elif", "else"):
                stack.append(set())
    return {name: needed or set() for name, needed in found.items()}


def _assignments(kept: list[str], values: dict[str, list[str]], needs: dict[str, set[str]]):
    """Every configuration of ``kept`` in order: by how many macros are
    defined, then in order of first use; a macro is only defined where the
    macros it needs are (see :func:`requirements`)."""
    for size in range(len(kept) + 1):
        for subset in itertools.combinations(kept, size):
            on = set(subset)
            if any(not needs[name] <= on for name in subset):
                continue
            for chosen in itertools.product(*(values[name] for name in subset)):
                yield tuple(zip(subset, chosen))


def _count(kept, values, needs) -> int:
    return sum(1 for _ in _assignments(kept, values, needs))


def derive(texts: list[str], given: set[str] = frozenset()) -> tuple[list[Variant], list[str]]:
    """Every configuration of the macros ``texts`` test (see the module),
    and what the bound left out: macros (undefined in every
    configuration) and ``NAME=VALUE`` values not tried."""
    kept, values, needs, cut = _plan(texts, given)
    variants = [Variant("+".join(_label(n, v) for n, v in defines) or "default", defines)
                for defines in _assignments(kept, values, needs)]
    return variants, cut


#: beyond this many macro sets, :func:`equivalents` gives none
MAX_EQUIVALENTS = 4096


def equivalents(texts: list[str], given: set[str] = frozenset()) -> list[tuple[dict, dict]]:
    """``(macros, configuration)`` (each macro kept to its value, None:
    undefined) for each combination of the derived macros' states that :func:`derive` leaves out because a macro is defined
    where a macro it needs is not (see :func:`requirements`): its text is
    that of the configuration with such macros undefined.  A guard made for
    the derived configurations (:func:`glslx.translate.guards.condition`)
    must hold in it exactly when it holds in that configuration.  Empty
    beyond :data:`MAX_EQUIVALENTS` combinations."""
    kept, values, needs, _ = _plan(texts, given)
    total = 1
    for name in kept:
        total *= len(values[name]) + 1
    if total > MAX_EQUIVALENTS or total == _count(kept, values, needs):
        return []
    out = []
    for states in itertools.product(*([None, *values[name]] for name in kept)):
        macros = dict(zip(kept, states))
        canonical = dict(macros)
        changed = True
        while changed:
            changed = False
            on = {name for name, value in canonical.items() if value is not None}
            for name in on:
                if not needs[name] <= on:
                    canonical[name] = None
                    changed = True
        if canonical != macros:
            out.append((macros, canonical))
    return out


def _plan(texts: list[str], given: set[str]):
    """The derived macros kept, their values, what each needs, and the cut."""
    macros = tested_macros(texts, given)
    values = {name: macro_values(texts, name) for name in macros}
    needs = requirements(texts, macros)
    kept: list[str] = []
    cut: list[str] = []
    for index, name in enumerate(macros):
        if _count(kept + [name], values, needs) <= MAX_CONFIGURATIONS:
            kept.append(name)
            continue
        if len(values[name]) > 1:
            full = values[name]
            values[name] = ["1"]
            if _count(kept + [name], values, needs) <= MAX_CONFIGURATIONS:
                kept.append(name)
                cut += [f"{name}={value}" for value in full if value != "1"]
                continue
        cut += macros[index:]
        break
    return kept, values, needs, cut


def describe_cut(cut: list[str]) -> str:
    """What P087 says the bound left out."""
    names = [item for item in cut if "=" not in item]
    tried = [item for item in cut if "=" in item]
    parts = []
    if names:
        parts.append(f"{', '.join(names)} stay undefined in all of them")
    if tried:
        parts.append(f"{', '.join(tried)} {'is' if len(tried) == 1 else 'are'} not tried")
    return "; ".join(parts)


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


__all__ = ["CODES", "MAX_CONFIGURATIONS", "Variant", "derive", "from_table", "intersect", "macro_values",
           "parse_variant", "requirements", "tested_macros", "value_ranges", "describe_cut", "equivalents"]
