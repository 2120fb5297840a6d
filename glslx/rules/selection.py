"""Which codes are reported: ``select``, ``extend-select``, ``ignore`` and
``per-file-ignores``.

A selector is ``ALL``, a code (``W007``), a code prefix (``W``, ``W0``,
``W00``) or a name (``bool-uniform``, ``syntax-error``).  As in ruff, every
code is decided by the most specific selector that matches it; ``ignore``
wins a tie.  So ``select = ["W"]`` with ``ignore = ["W0"]`` and
``extend-select = ["W007"]`` reports W007 and no other ``W0..`` code.

Errors of compilation and linking (an error-severity X, P, S, E or L
diagnostic) are reported whatever ``select`` says, as ruff reports syntax
errors: a ``select = ["W"]`` must not let a shader that does not compile
through a pre-commit hook.  Only an ``ignore`` (or a per-file ignore) that
names the code, its group (``--ignore S`` hides syntax errors) or its name
silences one -- ``ALL`` does not -- and so does a suppression comment.  Lint
rules still only run on files without errors, whatever is selected: they
need a sound syntax tree.

Without a ``select`` (on the command line or in a configuration) the
*default selection* applies: every code except the opt-in rules
(:data:`OPT_IN`, W007 ``bool-uniform``), as ruff's
default set leaves out the rules one must ask for.  A selector that is given
turns an opt-in rule on wherever it matches it: its code or name, a prefix
(``W``, ``W0``) or ``ALL`` -- so ``--select ALL`` and ``--select W`` report
W007, and ``--extend-select W007`` adds it to the default selection.  The
default selection has specificity 0, as ``ALL`` has.

>>> selection = Selection.build(select=["W"], ignore=["W0"], extend_select=["W007"],
...                             table={"W007": ("bool-uniform", ""), "W090": ("unused-suppression", ""),
...                                    "S001": ("syntax-error", "")})
>>> [code for code in ("W007", "W090", "S001") if selection.is_enabled(code)]
['W007']
>>> selection.is_ignored("S001")
False
>>> default = Selection.build(table={"W007": ("bool-uniform", ""), "W090": ("unused-suppression", "")})
>>> [code for code in ("W007", "W090") if default.is_enabled(code)]
['W090']
"""

from __future__ import annotations

import fnmatch
import os
import re
from collections.abc import Iterable, Sequence
from functools import cache

from ..records import field, record

_CODE_PREFIX = re.compile(r"[A-Za-z][0-9]{0,3}")

#: The opt-in rules: outside the default selection (a selector that is given
#: must match them).  Kept here, not only as ``OPT_IN = True`` in the rule
#: modules, so that choosing what to report imports no rule (a run served
#: from the results cache imports none); discovery
#: (:func:`glslx.rules.registry.rule_from_module`) checks that they agree.
OPT_IN: frozenset[str] = frozenset({"W007"})


class SelectionError(Exception):
    """A selector that names no known code (a usage error, exit 2)."""


@cache
def code_table() -> dict[str, tuple[str, str]]:
    """Every code glslx can report: code -> (name, summary)."""
    from ..codes import all_codes

    return all_codes()


@record(frozen=True)
class Selector:
    """One resolved selector: its text, how specific it is, the codes it matches."""

    text: str
    specificity: int
    codes: frozenset[str]


def resolve(text: str, table: dict[str, tuple[str, str]] | None = None) -> Selector:
    """Resolve one selector against ``table`` (default: :func:`code_table`)."""
    table = code_table() if table is None else table
    selector = text.strip()
    if selector.upper() == "ALL":
        return Selector(selector, 0, frozenset(table))
    if _CODE_PREFIX.fullmatch(selector):
        prefix = selector.upper()
        matched = frozenset(code for code in table if code.startswith(prefix))
        if matched:
            return Selector(selector, len(prefix), matched)
    by_name = frozenset(code for code, (name, _) in table.items() if name == selector.lower())
    if by_name:
        return Selector(selector, 4, by_name)
    raise SelectionError(unknown_message("selector", selector, table))


def default_selector(table: dict[str, tuple[str, str]] | None = None) -> Selector:
    """The default selection: every code of ``table`` but the opt-in rules."""
    table = code_table() if table is None else table
    return Selector("(default)", 0, frozenset(table) - OPT_IN)


def unknown_message(what: str, text: str, table: dict[str, tuple[str, str]]) -> str:
    """``unknown selector 'W07'; did you mean W007 (bool-uniform)?``"""
    words = list(table) + [name for name, _ in table.values()]
    import difflib  # only for a selector that names no code

    close = difflib.get_close_matches(text.upper() if _CODE_PREFIX.fullmatch(text) else text.lower(), words, n=3, cutoff=0.6)
    names = {name: code for code, (name, _) in table.items()}
    shown = [f"{word} ({table[word][0]})" if word in table else f"{word} ({names[word]})" for word in close]
    hint = f"; did you mean {' or '.join(shown)}?" if shown else "; `glslx rule --all` lists the rules"
    return f"unknown {what} {text!r}{hint}"


@record(frozen=True)
class PerFileIgnore:
    """Codes ignored in the files whose path matches ``pattern``.

    ``pattern`` is an :mod:`fnmatch` glob (``*`` also matches ``/``) tried on
    the path relative to ``base`` (the directory of the configuration that
    declared it, else the current directory) with forward slashes; a pattern
    without ``/`` is also tried on the file name alone, and a leading
    ``**/`` may match nothing.
    """

    pattern: str
    selectors: tuple[Selector, ...]
    base: str = ""

    def matches(self, path: str) -> bool:
        relative = _relative(path, self.base)
        candidates = [relative]
        if "/" not in self.pattern:
            candidates.append(relative.rsplit("/", 1)[-1])
        patterns = [self.pattern]
        if self.pattern.startswith("**/"):
            patterns.append(self.pattern[3:])
        return any(fnmatch.fnmatchcase(c, p) for c in candidates for p in patterns)

    def ignores(self, code: str) -> bool:
        return any(code in selector.codes for selector in self.selectors)


def _relative(path: str, base: str) -> str:
    absolute = os.path.abspath(path)
    root = os.path.abspath(base or os.curdir)
    try:
        relative = os.path.relpath(absolute, root)
    except ValueError:  # another drive on Windows
        relative = absolute
    return relative.replace(os.sep, "/")


def parse_per_file_ignore(text: str, table: dict | None = None, base: str = "") -> PerFileIgnore:
    """``'tests/*.frag:W007,W001'`` (the command-line form)."""
    pattern, colon, codes = text.rpartition(":")
    if not colon or not pattern or not codes.strip():
        raise SelectionError(f"--per-file-ignores wants 'GLOB:CODE,CODE', not {text!r}")
    return per_file_ignore(pattern, [c for c in codes.split(",") if c.strip()], table, base)


def per_file_ignore(pattern: str, selectors: Iterable[str], table: dict | None = None, base: str = "") -> PerFileIgnore:
    return PerFileIgnore(pattern, tuple(resolve(s, table) for s in selectors), base)


@record(frozen=True)
class Selection:
    """The enabled codes, and the per-file exceptions."""

    enable: tuple[Selector, ...]
    disable: tuple[Selector, ...]
    per_file_ignores: tuple[PerFileIgnore, ...] = ()
    _decided: dict = field(default_factory=dict, compare=False, repr=False)

    @classmethod
    def build(
        cls,
        *,
        select: Sequence[str] | None = None,
        extend_select: Sequence[str] = (),
        ignore: Sequence[str] = (),
        per_file_ignores: Sequence[PerFileIgnore] = (),
        table: dict[str, tuple[str, str]] | None = None,
    ) -> "Selection":
        """``select`` None means the default selection (:func:`default_selector`)."""
        if select is None:
            enable: tuple[Selector, ...] = (default_selector(table),)
        else:
            enable = tuple(resolve(s, table) for s in select)
        enable += tuple(resolve(s, table) for s in extend_select)
        disable = tuple(resolve(s, table) for s in ignore)
        return cls(enable, disable, tuple(per_file_ignores))

    def is_enabled(self, code: str, path: str | None = None) -> bool:
        """Whether ``code`` is reported (in the file ``path``, if given)."""
        decided = self._decided.get(code)
        if decided is None:
            decided = self._decide(code)
            self._decided[code] = decided
        if not decided:
            return False
        if path is not None:
            return not any(rule.ignores(code) for rule in self.per_file_ignores if rule.matches(path))
        return True

    def is_ignored(self, code: str) -> bool:
        """Whether an ``ignore`` selector other than ``ALL`` names ``code``
        (what silences an error of compilation or linking)."""
        return any(code in s.codes for s in self.disable if s.specificity > 0)

    def _decide(self, code: str) -> bool:
        best_on = max((s.specificity for s in self.enable if code in s.codes), default=-1)
        best_off = max((s.specificity for s in self.disable if code in s.codes), default=-1)
        return best_on > best_off

    def for_path(self, path: str) -> "FileSelection":
        """The selection in one file, with its per-file ignores resolved once."""
        matching = tuple(rule for rule in self.per_file_ignores if rule.matches(path))
        return FileSelection(self, matching)


@record(frozen=True)
class FileSelection:
    """A :class:`Selection` narrowed to one file."""

    selection: Selection
    per_file: tuple[PerFileIgnore, ...]

    def is_enabled(self, code: str) -> bool:
        return self.selection.is_enabled(code) and not any(rule.ignores(code) for rule in self.per_file)

    def keeps(self, diagnostic) -> bool:
        """Whether ``diagnostic`` is reported: selected, or an error of
        compilation or linking that no ignore names."""
        if self.is_enabled(diagnostic.code):
            return True
        if not always_reported(diagnostic):
            return False
        code = diagnostic.code
        return not self.selection.is_ignored(code) and not any(
            code in s.codes for rule in self.per_file for s in rule.selectors if s.specificity > 0)

    def filter(self, diagnostics: Iterable) -> list:
        return [d for d in diagnostics if self.keeps(d)]


#: Groups whose errors are errors of compilation or linking: input limits,
#: preprocessor, syntax, semantics, link.
COMPILE_AND_LINK_GROUPS = frozenset("XPSEL")


#: The note that an error of compilation or linking is silenced
#: (:mod:`glslx.suppress`, given by :mod:`glslx.checking`): ``select`` cannot
#: hide it either, or ``--select W --ignore E001`` would pass a shader that
#: does not compile in silence.
SILENCED_ERROR = "W094"


def always_reported(diagnostic) -> bool:
    """Whether ``diagnostic`` is an error of compilation or linking (or the
    note that one is silenced), which ``select`` cannot hide (only an ignore
    naming it, or a suppression)."""
    return (diagnostic.is_error and diagnostic.code[:1] in COMPILE_AND_LINK_GROUPS) or diagnostic.code == SILENCED_ERROR
