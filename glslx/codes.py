"""The registry of diagnostic codes.

A code is a group letter and three digits; a code is never reused.

=====  ==========================================================
group  meaning
=====  ==========================================================
X      input and resource limits (encoding, size, nesting)
P      preprocessor (directives, macros, ``#version``, ``#extension``)
S      syntax (lexer and parser)
E      semantic errors (types, scopes, built-ins)
L      program link checks
W      lint warnings (lecture rules)
M      modernisation (translator)
=====  ==========================================================

Every phase declares its codes into this registry, next to the code that
reports them: ``CODES = declare(__name__, {code: (name, summary), ...})``
(the lint rules declare theirs when they are discovered,
:mod:`glslx.rules.registry`).  :func:`declare` refuses a code that another
module declared, a malformed code and a malformed name, at import time.
:data:`PHASES` names the declaring modules; :func:`all_codes` loads them (by
name: this module imports no phase, so every phase can import it) and
returns the registry.
"""

from __future__ import annotations

import re

_CODE = re.compile(r"[A-Z][0-9]{3}")
_NAME = re.compile(r"[a-z][a-z0-9]*(?:-[a-z0-9]+)*")

#: code -> (name, summary), every code declared so far
_REGISTRY: dict[str, tuple[str, str]] = {}
#: code -> the module that declared it
_OWNERS: dict[str, str] = {}

#: The modules that declare codes (imported by :func:`all_codes`); a module
#: with a ``declare_codes()`` function declares when that is called.
PHASES = (
    "glslx.codes",
    "glslx.syntax.preprocess",
    "glslx.syntax.pp_include",
    "glslx.syntax.parser",
    "glslx.semantic.codes",
    "glslx.link.codes",
    "glslx.rules.registry",
    "glslx.suppress",
    "glslx.translate.codes",
    "glslx.source_options",
    "glslx.variants",
)


class CodeError(RuntimeError):
    """A code declared twice or malformed: a bug in glslx, not in a shader."""


def declare(owner: str, table: dict[str, tuple[str, str]]) -> dict[str, tuple[str, str]]:
    """Declare ``owner``'s codes (``code -> (name, summary)``) into the
    registry and return ``table``.  A code is never reused: one declared by
    another module is refused (the same module may declare again, as a
    reloaded module does)."""
    for code, entry in table.items():
        if not _CODE.fullmatch(code):
            raise CodeError(f"{owner}: {code!r} is not a group letter and three digits")
        if not (isinstance(entry, tuple) and len(entry) == 2 and _NAME.fullmatch(entry[0])):
            raise CodeError(f"{owner}: {code} must map to (kebab-case-name, summary), not {entry!r}")
        other = _OWNERS.get(code)
        if other is not None and other != owner:
            raise CodeError(f"diagnostic code {code} is declared by both {other} and {owner}")
    for code, entry in table.items():
        _REGISTRY[code] = entry
        _OWNERS[code] = owner
    return table


def owner_of(code: str) -> str | None:
    """The module that declared ``code`` (None: not declared yet)."""
    return _OWNERS.get(code)


INPUT_CODES: dict[str, tuple[str, str]] = declare(__name__, {
    "X001": ("invalid-utf8", "the file is not valid UTF-8"),
    "X002": ("file-too-large", "the file exceeds the size limit"),
    "X003": ("nul-byte", "the file contains a NUL byte"),
    "X004": ("nesting-too-deep", "brackets nest deeper than the limit"),
    "X005": ("io-error", "the file could not be read"),
    "X006": ("too-many-tokens", "the source has more tokens than the limit"),
    "X007": ("byte-order-mark", "a UTF-8 byte-order mark opens the file; it is skipped"),
    "X020": ("unknown-stage", "a file given is not a shader of a known stage (extension) and no --stage names one"),
})


#: The table as gathered before by this same glslx (the results cache keeps
#: it, :func:`glslx.jobs.use_cached_code_table`): a run that reads its reports
#: from the cache does not import every phase to learn the codes' names.
PRESET: dict[str, tuple[str, str]] | None = None


def all_codes() -> dict[str, tuple[str, str]]:
    """Every registered code with its name and summary, from every phase:
    input, preprocessor, parser, semantic checker, linker, lint rules,
    suppressions and the translator."""
    if PRESET is not None:
        return dict(PRESET)
    import importlib

    for name in PHASES:
        module = importlib.import_module(name)
        declare_codes = getattr(module, "declare_codes", None)
        if declare_codes is not None:
            declare_codes()
    return dict(sorted(_REGISTRY.items()))
