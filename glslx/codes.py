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

Each phase declares its codes next to the code that reports them, as a
``CODES`` dict of ``code -> (name, summary)``; :func:`all_codes` gathers them.
"""

from __future__ import annotations

INPUT_CODES: dict[str, tuple[str, str]] = {
    "X001": ("invalid-utf8", "the file is not valid UTF-8"),
    "X002": ("file-too-large", "the file exceeds the size limit"),
    "X003": ("nul-byte", "the file contains a NUL byte"),
    "X004": ("nesting-too-deep", "brackets nest deeper than the limit"),
    "X005": ("io-error", "the file could not be read"),
    "X006": ("too-many-tokens", "the source has more tokens than the limit"),
    "X007": ("byte-order-mark", "a UTF-8 byte-order mark opens the file; it is skipped"),
    "X020": ("unknown-stage", "a file given is not a shader of a known stage (extension) and no --stage names one"),
}


def all_codes() -> dict[str, tuple[str, str]]:
    """Every registered code with its name and summary, from every phase:
    input, preprocessor, parser, semantic checker, linker, lint rules,
    suppressions and the translator."""
    from . import source_options, suppress, variants
    from .link import codes as link_codes
    from .rules.registry import rule_codes
    from .semantic import codes as semantic_codes
    from .syntax import parser, preprocess
    from .translate import codes as translate_codes
    from .translate import configurations as translate_configurations

    parts = [INPUT_CODES, preprocess.CODES, parser.CODES, semantic_codes.CODES, link_codes.CODES,
             rule_codes(), suppress.CODES, translate_codes.CODES, source_options.CODES,
             variants.CODES, translate_configurations.CODES]
    table: dict[str, tuple[str, str]] = {}
    for part in parts:
        overlap = table.keys() & part.keys()
        if overlap:
            raise RuntimeError(f"diagnostic codes defined twice: {sorted(overlap)}")
        table.update(part)
    return dict(sorted(table.items()))
