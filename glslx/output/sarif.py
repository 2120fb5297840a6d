"""``sarif``: SARIF 2.1.0, one run, as GitHub code scanning reads it.

``tool.driver.rules`` lists every code glslx knows (and any other code in
the results), so ``ruleIndex`` is stable within a version.  Locations are
physical, with URIs relative to the run's root (forward slashes); labels
become ``relatedLocations``.
"""

from __future__ import annotations

import json

from .. import code_pages
from ..about import __version__
from ..diagnostics import Diagnostic
from .base import LEVELS, OutputContext, relative_uri, start_end

SCHEMA = "https://json.schemastore.org/sarif-2.1.0.json"
INFORMATION_URI = "https://pypi.org/project/glslx/"
_ERROR_GROUPS = frozenset("XPSEL")


def _default_level(code: str) -> str:
    from ..rules.registry import rule_for

    rule = rule_for(code)
    if rule is not None and rule.code == code:
        return LEVELS[rule.severity]
    return "error" if code[:1] in _ERROR_GROUPS else "warning"


def _rule_descriptor(code: str, context: OutputContext) -> dict:
    from ..rules.registry import rule_for

    name, summary = context.table.get(code, (code.lower(), code))
    rule = rule_for(code)
    descriptor = {
        "id": code,
        "name": name,
        "shortDescription": {"text": summary},
        "fullDescription": {"text": summary},
        "defaultConfiguration": {"level": _default_level(code)},
    }
    if rule is not None and rule.code == code and rule.opt_in:
        descriptor["defaultConfiguration"]["enabled"] = False  # outside the default selection
    uri = _help_uri(code, rule)
    if uri:
        descriptor["helpUri"] = uri
    page = code_pages.page(code)
    if page is not None:
        descriptor["help"] = {"text": page, "markdown": page}
    if rule is not None and rule.code == code:
        what = " ".join(rule.sections["What it does"].split())
        descriptor["fullDescription"] = {"text": what}
        page = rule.page()
        descriptor["help"] = {"text": page, "markdown": page}
    return descriptor


def _help_uri(code: str, rule) -> str | None:
    """A URI of the code's page that exists where glslx is installed: the
    shipped page file at the code's heading, or a lint rule's module (whose
    docstring is its page)."""
    if rule is not None and rule.code == code:
        import importlib
        from pathlib import Path

        return Path(importlib.import_module(rule.module).__file__).resolve().as_uri()
    return code_pages.help_uri(code)


def _physical_location(source, span, context: OutputContext) -> dict:
    start, end = start_end(source, span)
    return {
        "artifactLocation": {"uri": relative_uri(source.path if source else "", context.root)},
        "region": {
            "startLine": start.line,
            "startColumn": start.column,
            "endLine": end.line,
            "endColumn": end.column,
        },
    }


def document(diagnostics: list[Diagnostic], context: OutputContext) -> dict:
    """The SARIF log as a dict."""
    codes = sorted(set(context.table) | {d.code for d in diagnostics})
    index = {code: i for i, code in enumerate(codes)}
    results = []
    for diagnostic in diagnostics:
        result = {
            "ruleId": diagnostic.code,
            "ruleIndex": index[diagnostic.code],
            "level": LEVELS[diagnostic.severity],
            "message": {"text": diagnostic.message + (f"\nhelp: {diagnostic.help}" if diagnostic.help else "")},
            "locations": [{"physicalLocation": _physical_location(diagnostic.source, diagnostic.span, context)}],
        }
        related = []
        for number, label in enumerate(diagnostic.labels, start=1):
            related.append({
                "id": number,
                "physicalLocation": _physical_location(label.source or diagnostic.source, label.span, context),
                "message": {"text": label.message},
            })
        if related:
            result["relatedLocations"] = related
        results.append(result)
    return {
        "$schema": SCHEMA,
        "version": "2.1.0",
        "runs": [{
            "tool": {"driver": {
                "name": "glslx",
                "version": __version__,
                "semanticVersion": __version__,
                "informationUri": INFORMATION_URI,
                "rules": [_rule_descriptor(code, context) for code in codes],
            }},
            "columnKind": "unicodeCodePoints",
            "results": results,
        }],
    }


def render(diagnostics: list[Diagnostic], context: OutputContext) -> str:
    return json.dumps(document(diagnostics, context), indent=2, ensure_ascii=False) + "\n"

