"""Checking one file: front end, lint rules, selection, suppressions.

1. :func:`front_end` (the same call :func:`glslx.api.check_bytes` makes):
   preprocessor, parser and, once the front end runs it, the semantic
   checker (its result is read from ``front.analysis`` when present);
2. the selected lint rules, only on files with no error (they need a sound
   AST);
3. the selection (``select``/``ignore``/``per-file-ignores``);
4. inline suppressions (:mod:`glslx.suppress`), whose own findings obey
   the selection too.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from ..diagnostics import Diagnostic, sort_key
from ..suppress import apply_suppressions
from .context import RuleContext
from .registry import Rule, all_rules
from .selection import FileSelection, Selection, code_table


def front_end(path: str, data: bytes, stage: str | None):
    """The front end's result for one file (a :class:`glslx.frontend.FrontEnd`)."""
    from ..frontend import front_end_bytes

    return front_end_bytes(path, data, stage)


def run_rules(rules: Iterable[Rule], front) -> list[Diagnostic]:
    """Run ``rules`` on the front end's result ``front`` (which must have a unit)."""
    context = RuleContext(
        source=front.source,
        stage=front.stage,
        version=front.version,
        unit=front.unit,
        analysis=getattr(front, "analysis", None),
    )
    for rule in rules:
        context.rule = rule
        try:
            rule.check(context)
        except Exception as error:  # a bug in a rule must name the rule and the file
            raise RuntimeError(f"rule {rule.code} ({rule.name}) failed on {front.source.path}: {error!r}") from error
    return context.diagnostics


@dataclass
class FileReport:
    """What was reported for one file, and how many findings were suppressed."""

    path: str
    diagnostics: list[Diagnostic] = field(default_factory=list)
    suppressed: int = 0


def check_file(path: str, data: bytes, stage: str | None, selection: Selection | FileSelection) -> FileReport:
    """Every diagnostic reported for one file, after selection and suppressions, sorted."""
    if isinstance(selection, Selection):
        selection = selection.for_path(path)
    table = code_table()
    front = front_end(path, data, stage)
    diagnostics = list(front.diagnostics)
    rules = all_rules()
    rules_ran = not front.has_errors and front.unit is not None
    if rules_ran:
        diagnostics += run_rules([rule for rule in rules if selection.is_enabled(rule.code)], front)
    diagnostics = selection.filter(diagnostics)
    rule_codes = {rule.code for rule in rules}
    kept, suppressed = apply_suppressions(
        front.source,
        diagnostics,
        table=table,
        is_enabled=selection.is_enabled,
        report_unused=lambda code: rules_ran or code not in rule_codes,
    )
    return FileReport(path, sorted(kept, key=sort_key), suppressed)
