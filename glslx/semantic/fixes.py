"""Help that is a fix: the replacements the checker suggests with its errors.

A help line is a fix when following it literally makes the diagnostic go
away without creating another one, in the file's own version and stage.
Where the replacement is mechanical the diagnostic also carries it as a
:class:`~glslx.diagnostics.Fix` (text edits on the original source), and
``tests/help/test_help_fixes.py`` applies every one and checks the file
again.  This module builds those replacements; the checks that report the
diagnostics call it.

No fix is offered for a span that comes out of a macro expansion: the text
to edit is the macro's, not the use's.
"""

from __future__ import annotations

import re

from ..ast import nodes as ast
from ..diagnostics import Applicability, Edit, Fix
from ..source import SourceFile, Span

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Iterable, Optional

#: GLSL 1.10 §3.3: "Shaders that do not include a #version directive will
#: be treated as targeting version 1.10."
_VERSION_LINE = re.compile(r"^[ \t]*#[ \t]*version\b[^\n]*", re.MULTILINE)

#: GLSL 1.10/1.20 §8.7: the texture lookup of each sampler type (``texture``
#: itself is GLSL 1.30's overloaded name).
TEXTURE_BY_SAMPLER = {
    "sampler1D": "texture1D", "sampler2D": "texture2D", "sampler3D": "texture3D",
    "samplerCube": "textureCube", "sampler1DShadow": "shadow1D", "sampler2DShadow": "shadow2D",
}
_PROJ = {"sampler1D": "texture1DProj", "sampler2D": "texture2DProj", "sampler3D": "texture3DProj",
         "sampler1DShadow": "shadow1DProj", "sampler2DShadow": "shadow2DProj"}
_LOD = {"sampler1D": "texture1DLod", "sampler2D": "texture2DLod", "sampler3D": "texture3DLod",
        "samplerCube": "textureCubeLod", "sampler1DShadow": "shadow1DLod", "sampler2DShadow": "shadow2DLod"}
LEGACY_TEXTURE = {"texture": TEXTURE_BY_SAMPLER, "textureProj": _PROJ, "textureLod": _LOD}
#: ES 1.00 §8.7 has only the 2D and cube lookups.
ES_SAMPLERS = frozenset({"sampler2D", "samplerCube"})


def editable(span: Span) -> bool:
    """Whether ``span`` is text of the file itself (not a macro expansion)."""
    return span.expansion is None and span.end >= span.start


def replace(span: Span, replacement: str, message: str,
            applicability: Applicability = Applicability.UNSAFE) -> Optional[Fix]:
    """One edit replacing ``span``; None when the span cannot be edited."""
    if not editable(span):
        return None
    return Fix((Edit(span, replacement),), applicability, message)


def edits(pairs: Iterable[tuple[Span, str]], message: str) -> Optional[Fix]:
    """Several edits (they must not overlap); None when one cannot be made."""
    items = tuple(Edit(span, text) for span, text in pairs)
    if not items or not all(editable(e.span) for e in items):
        return None
    return Fix(tuple(sorted(items, key=lambda e: e.span.start)), Applicability.UNSAFE, message)


# -- did you mean ------------------------------------------------------------


def edit_distance(a: str, b: str, limit: int) -> int:
    """Levenshtein distance of ``a`` and ``b``, or ``limit + 1`` once it exceeds ``limit``."""
    if abs(len(a) - len(b)) > limit:
        return limit + 1
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, start=1):
        current = [i]
        for j, cb in enumerate(b, start=1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        if min(current) > limit:
            return limit + 1
        previous = current
    return previous[-1]


def closest(name: str, candidates: Iterable[str]) -> Optional[str]:
    """The candidate ``name`` most likely misspells: a different case first,
    then the smallest edit distance (at most 1 for names of up to 4
    letters, 2 up to 10, else 3); ties go to the shorter, then the first in
    sort order.  None when nothing is close."""
    pool = sorted({c for c in candidates if c and c != name})
    folded = [c for c in pool if c.lower() == name.lower()]
    if folded:
        return folded[0]
    limit = 1 if len(name) <= 4 else 2 if len(name) <= 10 else 3
    best: Optional[tuple[int, int, str]] = None
    for candidate in pool:
        if name.startswith("gl_") != candidate.startswith("gl_"):
            continue
        distance = edit_distance(name.lower(), candidate.lower(), limit)
        if distance <= limit:
            key = (distance, len(candidate), candidate)
            if best is None or key < best:
                best = key
    return best[2] if best else None


# -- versions ----------------------------------------------------------------


def version_fix(source: SourceFile, needed: int) -> Optional[Fix]:
    """Set the file's ``#version`` to ``needed`` (insert the line when there is none)."""
    text = source.text
    match = _VERSION_LINE.search(text)
    if match is not None:
        return Fix((Edit(Span(match.start(), match.end()), f"#version {needed}"),),
                   Applicability.UNSAFE, f"use GLSL {needed}")
    return Fix((Edit(Span(0, 0), f"#version {needed}\n"),), Applicability.UNSAFE, f"use GLSL {needed}")


def version_help(version, needed: int, what: str) -> str:
    """"add `#version 120`" with the reminder that no directive means 1.10."""
    has = f"this file is GLSL {version.number}"
    return f"{what} needs GLSL {needed // 100}.{needed % 100:02d}: add `#version {needed}` as the first line " \
           f"({has}; a file without `#version` is GLSL 1.10)"


def has_version_directive(source: SourceFile) -> bool:
    return _VERSION_LINE.search(source.text) is not None


# -- numbers -----------------------------------------------------------------


def float_literal(literal: ast.IntLiteral) -> Optional[str]:
    """The float literal with the value of a decimal int literal (``2`` -> ``2.0``)."""
    text = literal.text
    if literal.unsigned or not text.isdigit() or (len(text) > 1 and text.startswith("0")):
        return None
    return f"{text}.0"


# -- declarations ------------------------------------------------------------


def first_declaration_offset(unit: ast.TranslationUnit) -> Optional[int]:
    """Where a new global declaration can go: before the first one."""
    for declaration in unit.declarations:
        if editable(declaration.span):
            return declaration.span.start
        return None
    return None


def fresh_name(base: str, taken) -> str:
    """``base``, or ``base2``, ``base3`` ... when the name is taken."""
    name, number = base, 2
    while name in taken:
        name, number = f"{base}{number}", number + 1
    return name


def line_indent(source: SourceFile, offset: int) -> str:
    """The whitespace that starts the line holding ``offset``."""
    start = source.text.rfind("\n", 0, offset) + 1
    end = start
    while end < len(source.text) and source.text[end] in " \t":
        end += 1
    return source.text[start:end]


def is_simple(node: ast.Expr) -> bool:
    """An operand that reads the same when written twice and needs no parentheses."""
    while isinstance(node, (ast.FieldAccess, ast.Index)):
        if isinstance(node, ast.Index) and not isinstance(node.index, (ast.IntLiteral, ast.Identifier)):
            return False
        node = node.base
    return isinstance(node, ast.Identifier)


def needs_parentheses(node: ast.Expr) -> bool:
    """Whether ``node`` must be parenthesised before a swizzle or as a factor."""
    return not isinstance(node, (ast.Identifier, ast.Call, ast.Constructor, ast.FieldAccess, ast.Index,
                                 ast.IntLiteral, ast.FloatLiteral, ast.BoolLiteral))
