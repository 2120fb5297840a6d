"""Discovering lint rules: every module ``glslx/rules/<category>/<name>.py``.

Each rule module is checked when it is discovered: its docstring must be made
of the sections in :data:`SECTIONS` (in that order), ``CODE`` must be a group
letter and three digits, ``NAME`` kebab-case, and neither may be used twice.
A malformed rule module raises :class:`RegistryError`: that is a bug in
glslx, not in the user's shader.

Codes, once given, are never reused.  Reserved for the lecture rules that
are not written yet (a module taking one of these codes must use the name
listed here):

====  ============================  ==================================================
code  name                          pattern
====  ============================  ==================================================
W001  vec4-position-varying         a position passed to the fragment stage as a vec4
W002  position-xyz-without-divide   ``p.xyz`` of a clip-space position without ``/ p.w``
W003  normal-by-modelview           a normal transformed by the model-view matrix
W004  unnormalized-dot              ``dot`` of vectors that are not unit length
W005  unclamped-lambert             a Lambert term ``dot(L, N)`` not clamped at zero
W006  unused-uniform                a uniform that is never read (location -1)
====  ============================  ==================================================

``W007`` is ``bool-uniform``; ``W008`` ``light-vector-reversed``, ``W009``
``mixed-spaces`` and ``W010`` ``normalize-may-vanish`` are the lighting rules
(:mod:`glslx.rules.lighting`); ``W011`` is ``uniform-storage-exceeded``; ``W090``-``W099`` belong to inline
suppressions (:mod:`glslx.suppress`).

A rule may be *opt-in* (``OPT_IN = True`` in its module, and listed in
:data:`glslx.rules.selection.OPT_IN`): outside the default selection, as
ruff's rules outside its default set, it is reported only where a selector
given on the command line or in a configuration matches it.
"""

from __future__ import annotations

import importlib
import os
import re
from collections.abc import Callable
from functools import cache
from types import ModuleType

from ..codes import declare
from ..diagnostics import Severity
from ..records import record
from .selection import OPT_IN

SECTIONS = ("What it does", "Why is this bad?", "Example", "Use instead", "Fix safety")

RESERVED: dict[str, str] = {
    "W001": "vec4-position-varying",
    "W002": "position-xyz-without-divide",
    "W003": "normal-by-modelview",
    "W004": "unnormalized-dot",
    "W005": "unclamped-lambert",
    "W006": "unused-uniform",
}

# Codes that belong to other parts of glslx; a rule must not take them.
_FOREIGN_RANGES = (("W090", "W099"),)

CATEGORIES = {"E": "semantic", "L": "link", "M": "modernise", "W": "warning"}

_CODE = re.compile(r"[A-Z][0-9]{3}")
_NAME = re.compile(r"[a-z][a-z0-9]*(?:-[a-z0-9]+)*")
_HEADING = re.compile(r"^## (.+?)\s*$", re.MULTILINE)


class RegistryError(Exception):
    """A rule module breaks the rule-module contract."""


@record(frozen=True, eq=False)
class Rule:
    """One lint rule, as discovered from its module."""

    code: str
    name: str
    severity: Severity
    category: str
    module: str
    doc: str
    check: Callable
    #: outside the default selection (:data:`glslx.rules.selection.OPT_IN`)
    opt_in: bool = False

    @property
    def sections(self) -> dict[str, str]:
        """The docstring's sections, heading -> body (markdown)."""
        return parse_sections(self.doc)

    @property
    def summary(self) -> str:
        """The first sentence of "What it does", on one line."""
        text = " ".join(self.sections["What it does"].split())
        end = text.find(". ")
        return text if end == -1 else text[: end + 1]

    def page(self) -> str:
        """The rule's documentation page in markdown, titled with code and name."""
        lines = [f"# {self.code} {self.name}", "", f"Default severity: {self.severity}.", "", self.selection_note(), ""]
        for heading, body in self.sections.items():
            lines += [f"## {heading}", body, ""]
        return "\n".join(lines).rstrip() + "\n"

    def selection_note(self) -> str:
        """Whether the rule is in the default selection, and how to turn an opt-in rule on."""
        if not self.opt_in:
            return "Selected by default."
        return (f"Opt-in: not in the default selection; `--extend-select {self.code}` "
                f'(`extend-select = ["{self.code}"]` in the configuration) turns it on.')


def parse_sections(doc: str) -> dict[str, str]:
    """Split a rule docstring into its ``## Heading`` sections."""
    headings = list(_HEADING.finditer(doc))
    sections: dict[str, str] = {}
    for index, match in enumerate(headings):
        end = headings[index + 1].start() if index + 1 < len(headings) else len(doc)
        sections[match.group(1)] = doc[match.end() : end].strip("\n").rstrip()
    return sections


def rule_from_module(module: ModuleType, category: str) -> Rule:
    """Check ``module`` against the contract and describe it as a :class:`Rule`."""
    where = module.__name__
    code = getattr(module, "CODE", None)
    name = getattr(module, "NAME", None)
    if not isinstance(code, str) or not _CODE.fullmatch(code):
        raise RegistryError(f"{where}: CODE must be a letter and three digits, not {code!r}")
    if not isinstance(name, str) or not _NAME.fullmatch(name):
        raise RegistryError(f"{where}: NAME must be kebab-case, not {name!r}")
    if code[0] not in CATEGORIES:
        raise RegistryError(f"{where}: {code} is not in a rule group ({', '.join(CATEGORIES)})")
    if code in RESERVED and RESERVED[code] != name:
        raise RegistryError(f"{where}: {code} is reserved for {RESERVED[code]!r}")
    for low, high in _FOREIGN_RANGES:
        if low <= code <= high:
            raise RegistryError(f"{where}: {code} is in the range {low}-{high} kept for suppressions")
    severity = getattr(module, "SEVERITY", Severity.WARNING)
    if not isinstance(severity, Severity):
        raise RegistryError(f"{where}: SEVERITY must be a glslx.diagnostics.Severity")
    check = getattr(module, "check", None)
    if not callable(check):
        raise RegistryError(f"{where}: no check(ctx) function")
    opt_in = getattr(module, "OPT_IN", False)
    if not isinstance(opt_in, bool):
        raise RegistryError(f"{where}: OPT_IN must be True or False")
    if opt_in != (code in OPT_IN):
        listed = "is not" if opt_in else "is"
        raise RegistryError(f"{where}: OPT_IN is {opt_in} but {code} {listed} in glslx.rules.selection.OPT_IN")
    doc = (module.__doc__ or "").strip()
    found = tuple(parse_sections(doc))
    if found != SECTIONS:
        raise RegistryError(f"{where}: the docstring sections must be {list(SECTIONS)}, found {list(found)}")
    if doc[: doc.find("## ")].strip():
        raise RegistryError(f"{where}: the docstring must start with '## What it does'")
    return Rule(code, name, severity, category, where, doc, check, opt_in)


def discover(package: str = __package__) -> tuple[Rule, ...]:
    """Import every ``<package>.<category>.<name>`` module and return its rules, by code."""
    root = importlib.import_module(package)
    rules: list[Rule] = []
    for category in _subpackages(root.__path__):
        category_package = importlib.import_module(f"{package}.{category}")
        for name in _modules(category_package.__path__):
            module = importlib.import_module(f"{package}.{category}.{name}")
            rules.append(rule_from_module(module, category))
    _check_unique(rules)
    return tuple(sorted(rules, key=lambda rule: rule.code))


def _subpackages(paths) -> list[str]:
    """Names of the packages in ``paths``, sorted.  (A directory scan rather
    than :func:`pkgutil.iter_modules`, which imports :mod:`inspect` and costs
    the hook's start-up.)"""
    return sorted({entry.name for path in paths for entry in os.scandir(path)
                   if entry.is_dir() and os.path.exists(os.path.join(entry.path, "__init__.py"))})


def _modules(paths) -> list[str]:
    """Names of the public (not ``_``-prefixed) modules in ``paths``, sorted."""
    return sorted({entry.name[:-3] for path in paths for entry in os.scandir(path)
                   if entry.is_file() and entry.name.endswith(".py") and not entry.name.startswith("_")})


def _check_unique(rules: list[Rule]) -> None:
    for attribute in ("code", "name"):
        seen: dict[str, str] = {}
        for rule in rules:
            key = getattr(rule, attribute)
            if key in seen:
                raise RegistryError(f"{attribute} {key!r} is used by both {seen[key]} and {rule.module}")
            seen[key] = rule.module


@cache
def all_rules() -> tuple[Rule, ...]:
    """Every rule glslx has, sorted by code (discovered once per process);
    their codes are declared into :mod:`glslx.codes` on discovery."""
    rules = discover()
    declare(__name__, {rule.code: (rule.name, rule.summary) for rule in rules})
    return rules


def declare_codes() -> None:
    """Declare the rules' codes (:func:`glslx.codes.all_codes` calls it)."""
    all_rules()


def rule_for(code_or_name: str) -> Rule | None:
    """The rule with this code (``W007``, any case) or name (``bool-uniform``)."""
    key = code_or_name.strip()
    for rule in all_rules():
        if rule.code == key.upper() or rule.name == key.lower():
            return rule
    return None


def rule_codes() -> dict[str, tuple[str, str]]:
    """The rules as a ``CODES`` table: code -> (name, summary)."""
    return {rule.code: (rule.name, rule.summary) for rule in all_rules()}


def __getattr__(name: str):
    # ``registry.CODES`` like the other phases, built on first use so that
    # importing this module does not import every rule.
    if name == "CODES":
        return rule_codes()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
