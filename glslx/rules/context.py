"""What a lint rule sees of one shader, and how it reports."""

from __future__ import annotations

from collections.abc import Iterable, Iterator

from ..ast.visit import walk
from ..diagnostics import Diagnostic, Fix, Label, Severity
from ..records import field, record
from ..source import SourceFile, Span

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from ..version import Version
    from .registry import Rule


@record(eq=False)
class RuleContext:
    """One shader as the rules see it.

    ``unit`` is the AST (:class:`glslx.ast.nodes.TranslationUnit`); rules
    only run on shaders without errors, so it is sound.  ``analysis`` is the
    semantic checker's result (types and symbols) when it ran, else None:
    a rule that needs it must return quietly without it.  ``programs`` are
    the linked programs (:class:`glslx.program.Program`) the shader is part
    of, empty when it is checked alone: what another stage wrote to a
    varying comes from there (:mod:`glslx.rules.upstream`).
    """

    source: SourceFile
    stage: str | None
    version: "Version | None"
    unit: object
    analysis: object | None = None
    rule: "Rule | None" = None
    programs: tuple = ()
    diagnostics: list[Diagnostic] = field(default_factory=list)

    def report(
        self,
        span: Span,
        message: str,
        *,
        labels: list[Label] | None = None,
        help: str | None = None,
        fix: Fix | None = None,
    ) -> Diagnostic:
        """Report the current rule's finding at ``span``."""
        if self.rule is None:
            raise RuntimeError("RuleContext.report called outside a rule")
        diagnostic = Diagnostic(
            self.rule.code, self.rule.severity, message, span, self.source, list(labels or []), help, fix
        )
        self.diagnostics.append(diagnostic)
        return diagnostic

    @property
    def severity(self) -> Severity:
        return self.rule.severity if self.rule else Severity.WARNING

    def walk(self) -> Iterator[object]:
        """Every AST node of the unit, parents before children, in source order."""
        return walk(self.unit)


def run_rules(rules: "Iterable[Rule]", front, programs=()) -> list[Diagnostic]:
    """Run ``rules`` on the front end's result ``front`` (which must have a
    unit); ``programs``: the linked programs it is part of."""
    context = RuleContext(
        source=front.source,
        stage=front.stage,
        version=front.version,
        unit=front.unit,
        analysis=getattr(front, "analysis", None),
        programs=tuple(programs),
    )
    for rule in rules:
        context.rule = rule
        try:
            rule.check(context)
        except Exception as error:  # a bug in a rule must name the rule and the file
            raise RuntimeError(f"rule {rule.code} ({rule.name}) failed on {front.source.path}: {error!r}") from error
    return context.diagnostics
