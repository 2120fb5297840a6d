"""``#if`` guards that select a set of configurations.

A configuration is a macro set (:class:`~glslx.variants.Variant`, plus the
stage macro of a one-file program).  When the translation of a file under
several configurations differs, the differing text goes under a guard that
is true in exactly the configurations that need it and false in the other
configurations translated: :func:`condition` builds it from the
configurations' macros.  GLSL 1.10 §3.3: "#if ... defined ... operate as is
standard for C++ preprocessors", so ``defined(NAME)``, ``!``, ``&&``,
``||`` and ``==`` on integer values are all a guard needs.

Each configuration of the set starts as the conjunction of every macro's
state in it (``defined(A) && !defined(B)``); a term (negations first) is dropped while the
conjunction stays false in every configuration outside the set, and
configurations of the set the conjunction already covers need no term of
their own.  Macro combinations that no configuration has are free, so
``defined(USE_FOG)`` stands for every configuration with fog on.

>>> on, off = {"USE_FOG": "1", "USE_MAP": "1"}, {"USE_MAP": "1"}
>>> condition([on, {"USE_FOG": "1"}], [off, {}])
'defined(USE_FOG)'
>>> condition([off], [on, {}, {"USE_FOG": "1"}])
'defined(USE_MAP) && !defined(USE_FOG)'
"""

from __future__ import annotations

import re

_INTEGER = re.compile(r"[+-]?\d+\Z")


def _universe(configurations: list[dict]) -> list[str]:
    names: list[str] = []
    for defines in configurations:
        for name in defines:
            if name not in names:
                names.append(name)
    return names


def _atom(name: str, value: str | None, configurations: list[dict], ranges: dict) -> str:
    """The test that macro ``name`` is ``value`` (None: undefined), or any
    value of its range when ``ranges`` gives one (a derived configuration's
    ``UNITS=2`` stands for every ``UNITS > 1``)."""
    if value is None:
        return f"!defined({name})"
    values = {d[name] for d in configurations if name in d}
    if len(values) == 1 or not _INTEGER.match(value):
        return f"defined({name})"
    if (name, value) in ranges:
        return f"(defined({name}) && {ranges[name, value]})"
    return f"(defined({name}) && {name} == {value})"


def _holds(term: tuple[str, str | None], defines: dict, values_differ: bool) -> bool:
    name, value = term
    if value is None:
        return name not in defines
    if name not in defines:
        return False
    return defines[name] == value if values_differ else True


def condition(inside: list[dict], outside: list[dict], ranges: dict | None = None,
              equivalents: list | None = None) -> str:
    """A preprocessor expression true for each macro set of ``inside`` and
    false for each of ``outside`` (``1`` when ``outside`` is empty).
    ``ranges``: ``(name, value) -> expression`` of the values that value
    stands for (:func:`glslx.variants.value_ranges`; only where no two
    configurations have values of one range).  ``equivalents``: ``(macros,
    configuration)`` pairs (:func:`glslx.variants.equivalents`): macro sets
    no configuration has whose text is that of ``configuration`` (its
    derived macros), so the guard must be true in them where it is in it.

    >>> condition([{"UNITS": "2"}], [{"UNITS": "1"}, {}], {("UNITS", "2"): "UNITS > 1"})
    '(defined(UNITS) && UNITS > 1)'
    """
    if equivalents:
        inside, outside = _with_equivalents(inside, equivalents), _with_equivalents(outside, equivalents)
    everyone = inside + outside
    names = _universe(everyone)
    differ = {n: len({d[n] for d in everyone if n in d}) > 1 for n in names}

    def true_in(cube, defines) -> bool:
        return all(_holds(term, defines, differ[term[0]]) for term in cube)

    cubes: list[list[tuple[str, str | None]]] = []
    for defines in inside:
        if any(true_in(cube, defines) for cube in cubes):
            continue
        cube = [(n, defines.get(n)) for n in names]
        for term in sorted(cube, key=lambda t: t[1] is not None):  # negations go first: the guard reads positively
            trial = [t for t in cube if t != term]
            if not any(true_in(trial, other) for other in outside):
                cube = trial
        cubes.append(cube)
    if not outside or any(not cube for cube in cubes):
        return "1"
    texts = [" && ".join(_atom(n, v, everyone, ranges or {}) for n, v in cube) for cube in cubes]
    if len(texts) == 1:
        return texts[0]
    return " || ".join(f"({t})" if "&&" in t else t for t in texts)


def _with_equivalents(sets: list[dict], equivalents: list) -> list[dict]:
    out = list(sets)
    for macros, canonical in equivalents:
        for defines in sets:
            if all(defines.get(name) == value for name, value in canonical.items()):
                rest = {name: value for name, value in defines.items() if name not in canonical}
                out.append({**rest, **{name: value for name, value in macros.items() if value is not None}})
    return out


__all__ = ["condition"]
