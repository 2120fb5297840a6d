"""Lint rules: one module per rule under ``glslx/rules/<category>/<name>.py``.

A rule module has a docstring made of the sections ``## What it does``,
``## Why is this bad?``, ``## Example``, ``## Use instead`` and
``## Fix safety``; the constants ``CODE`` (``W007``), ``NAME``
(kebab-case, ``bool-uniform``), optionally ``SEVERITY`` (default
:attr:`~glslx.diagnostics.Severity.WARNING`) and ``OPT_IN = True`` (outside
the default selection, listed in :data:`glslx.rules.selection.OPT_IN`); and a function
``check(ctx: RuleContext) -> None`` that calls ``ctx.report(...)``.

:mod:`glslx.rules.registry` discovers the modules, so a new rule is two files:
the module and its page of examples ``tests/rules/<CODE>-<NAME>.md``.

>>> from glslx.rules.registry import rule_for
>>> rule_for("bool-uniform").code
'W007'
"""
