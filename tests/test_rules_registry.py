"""Rule discovery, the rule-module contract, rule contexts, selection, and W007 on a hand-made AST."""

from __future__ import annotations

import types

import pytest

from glslx.ast import nodes as ast
from glslx.diagnostics import Severity
from glslx.rules import registry
from glslx.rules.context import RuleContext, run_rules, walk
from glslx.rules.registry import RegistryError, Rule, all_rules, rule_for, rule_from_module
from glslx.rules.selection import Selection, SelectionError, parse_per_file_ignore, resolve
from glslx.source import SourceFile, Span

GOOD_DOC = """## What it does
Flags things.

## Why is this bad?
Because.

## Example
```glsl
x
```

## Use instead
y

## Fix safety
No fix.
"""


def fake_module(**attributes) -> types.ModuleType:
    module = types.ModuleType("glslx.rules.fake.sample")
    module.__doc__ = attributes.pop("doc", GOOD_DOC)
    module.CODE = attributes.pop("CODE", "W100")
    module.NAME = attributes.pop("NAME", "sample-rule")
    module.check = attributes.pop("check", lambda ctx: None)
    for key, value in attributes.items():
        setattr(module, key, value)
    return module


# -- discovery and the contract ------------------------------------------------


def test_discovery_finds_bool_uniform_with_its_metadata():
    rule = rule_for("W007")
    assert rule is not None
    assert (rule.name, rule.severity, rule.category) == ("bool-uniform", Severity.WARNING, "warnings")
    assert rule.module == "glslx.rules.warnings.bool_uniform"
    assert list(rule.sections) == list(registry.SECTIONS)


def test_rules_are_sorted_by_code_and_unique():
    codes = [rule.code for rule in all_rules()]
    assert codes == sorted(set(codes))


def test_rule_lookup_accepts_code_or_name_in_any_case():
    assert rule_for("w007") is rule_for("bool-uniform") is rule_for("BOOL-UNIFORM")
    assert rule_for("W999") is None


def test_codes_table_lists_rules_with_name_and_summary():
    assert registry.CODES["W007"] == ("bool-uniform", rule_for("W007").summary)
    assert rule_for("W007").summary.startswith("Flags `uniform` declarations")


def test_rule_page_is_titled_with_code_and_name():
    page = rule_for("W007").page()
    assert page.startswith("# W007 bool-uniform\n")
    for heading in registry.SECTIONS:
        assert f"\n## {heading}\n" in page


def test_a_well_formed_module_becomes_a_rule_with_default_severity():
    rule = rule_from_module(fake_module(), "fake")
    assert isinstance(rule, Rule)
    assert rule.severity is Severity.WARNING and rule.summary == "Flags things."


@pytest.mark.parametrize(
    "attributes,complaint",
    [
        ({"CODE": "W7"}, "CODE must be"),
        ({"NAME": "Sample_Rule"}, "kebab-case"),
        ({"CODE": "Q100"}, "not in a rule group"),
        ({"CODE": "W001", "NAME": "something-else"}, "reserved for 'vec4-position-varying'"),
        ({"CODE": "W091"}, "kept for suppressions"),
        ({"SEVERITY": "warning"}, "SEVERITY"),
        ({"check": None}, r"no check\(ctx\)"),
        ({"doc": GOOD_DOC.replace("## Use instead\ny\n\n", "")}, "docstring sections"),
        ({"doc": "Intro.\n\n" + GOOD_DOC}, "must start with"),
    ],
)
def test_a_module_breaking_the_contract_is_rejected(attributes, complaint):
    with pytest.raises(RegistryError, match=complaint):
        rule_from_module(fake_module(**attributes), "fake")


def test_an_opt_in_module_must_be_listed_as_opt_in_and_a_listed_one_must_say_so():
    with pytest.raises(RegistryError, match="OPT_IN is True but W100 is not in"):
        rule_from_module(fake_module(OPT_IN=True), "fake")
    with pytest.raises(RegistryError, match="OPT_IN is False but W007 is in"):
        rule_from_module(fake_module(CODE="W007", NAME="bool-uniform"), "warnings")
    with pytest.raises(RegistryError, match="OPT_IN must be True or False"):
        rule_from_module(fake_module(OPT_IN="yes"), "fake")


def test_the_opt_in_rules_are_discovered_rules_and_bool_uniform_is_one():
    assert registry.OPT_IN == {rule.code for rule in all_rules() if rule.opt_in}
    assert rule_for("W007").opt_in and not rule_for("W004").opt_in


def test_a_rule_page_says_whether_the_rule_is_selected_by_default():
    assert "\nOpt-in: not in the default selection; `--extend-select W007`" in rule_for("W007").page()
    assert "Selected by default" not in rule_for("W007").page()
    assert "\nSelected by default.\n" in rule_for("W004").page()
    assert "opt-in" in rule_for("W007").sections["What it does"].lower()


def test_reserved_code_with_its_reserved_name_is_accepted():
    assert rule_from_module(fake_module(CODE="W006", NAME="unused-uniform"), "warnings").code == "W006"


def test_two_rules_with_one_code_are_rejected():
    first = rule_from_module(fake_module(), "fake")
    second = rule_from_module(fake_module(NAME="other-rule"), "fake")
    with pytest.raises(RegistryError, match="used by both"):
        registry._check_unique([first, second])


# -- contexts and the runner --------------------------------------------------


def span(start: int, end: int) -> Span:
    return Span(start, end)


def uniform(type_name: str, *names: str, qualifier: str = "uniform", array: bool = False) -> ast.VariableDeclaration:
    specifier = ast.TypeSpecifier(type_name, None, None, span(8, 12))
    declarators = [
        ast.Declarator(name, ast.ArraySpecifier([None], span(0, 0)) if array else None, None, span(20 + i, 21 + i), span(20 + i, 21 + i))
        for i, name in enumerate(names)
    ]
    full = ast.FullySpecifiedType([ast.Qualifier(qualifier, span(0, 7))], specifier, span(0, 12))
    return ast.VariableDeclaration(full, declarators, span(0, 30))


def front_for(*declarations) -> types.SimpleNamespace:
    source = SourceFile("hand.frag", "x" * 64)
    unit = ast.TranslationUnit(list(declarations), span(0, 64))
    return types.SimpleNamespace(source=source, stage="fragment", version=None, unit=unit)


def test_bool_uniform_flags_every_boolean_uniform_declarator():
    front = front_for(uniform("bool", "a"), uniform("bvec3", "b", "c", array=True), uniform("float", "d"),
                      uniform("bool", "e", qualifier="varying"))
    found = run_rules([rule_for("W007")], front)
    assert [(d.code, d.span.start) for d in found] == [("W007", 20), ("W007", 20), ("W007", 21)]
    assert "glUniform1i" in found[0].message and "glUniform3iv" in found[1].message
    assert all(d.source is front.source and d.severity is Severity.WARNING for d in found)


def test_a_rule_context_reports_with_the_current_rule_code_and_severity():
    front = front_for()
    context = RuleContext(front.source, "fragment", None, front.unit, rule=rule_for("W007"))
    diagnostic = context.report(span(1, 2), "msg", help="h")
    assert (diagnostic.code, diagnostic.help, context.diagnostics) == ("W007", "h", [diagnostic])
    assert context.analysis is None


def test_reporting_outside_a_rule_is_a_bug():
    front = front_for()
    with pytest.raises(RuntimeError):
        RuleContext(front.source, "fragment", None, front.unit).report(span(0, 1), "x")


def test_walk_visits_every_node_parents_first():
    front = front_for(uniform("bool", "a"))
    kinds = [type(node).__name__ for node in walk(front.unit)]
    assert kinds[:3] == ["TranslationUnit", "VariableDeclaration", "FullySpecifiedType"]
    assert "Declarator" in kinds and "Span" not in kinds


def test_a_crashing_rule_names_itself_and_the_file():
    broken = Rule("W100", "broken-rule", Severity.WARNING, "fake", "m", GOOD_DOC, lambda ctx: 1 / 0)
    with pytest.raises(RuntimeError, match="W100 .broken-rule. failed on hand.frag"):
        run_rules([broken], front_for())


# -- selection ----------------------------------------------------------------

TABLE = {
    "S001": ("syntax-error", ""), "W001": ("vec4-position-varying", ""), "W007": ("bool-uniform", ""),
    "W090": ("unused-suppression", ""), "E102": ("operand-not-numeric", ""),
}


@pytest.mark.parametrize(
    "selector,codes",
    [
        ("ALL", set(TABLE)), ("all", set(TABLE)), ("W", {"W001", "W007", "W090"}), ("W0", {"W001", "W007", "W090"}),
        ("W00", {"W001", "W007"}), ("w007", {"W007"}), ("bool-uniform", {"W007"}),
    ],
)
def test_selectors_resolve_codes_prefixes_names_and_all(selector, codes):
    assert resolve(selector, TABLE).codes == codes


@pytest.mark.parametrize("selector,suggestion", [("W07", "W007"), ("bool-uniforms", "bool-uniform"), ("Q", "rule")])
def test_an_unknown_selector_names_close_matches(selector, suggestion):
    with pytest.raises(SelectionError, match=suggestion):
        resolve(selector, TABLE)


def test_default_selection_enables_everything_but_the_opt_in_rules():
    selection = Selection.build(table=TABLE)
    assert [code for code in TABLE if not selection.is_enabled(code)] == ["W007"]


@pytest.mark.parametrize("select,extend", [(None, ["W007"]), (None, ["bool-uniform"]), (None, ["W"]), (["ALL"], []),
                                           (["W"], []), (["W0"], []), (["W007"], []), (["S"], ["W007"])])
def test_a_selector_that_is_given_turns_an_opt_in_rule_on(select, extend):
    assert Selection.build(select=select, extend_select=extend, table=TABLE).is_enabled("W007")


def test_an_opt_in_rule_selected_by_all_is_still_ignored_by_name():
    assert not Selection.build(select=["ALL"], ignore=["bool-uniform"], table=TABLE).is_enabled("W007")
    assert not Selection.build(extend_select=["W"], ignore=["W007"], table=TABLE).is_enabled("W007")


def test_the_most_specific_selector_wins_and_ignore_wins_ties():
    selection = Selection.build(select=["W"], ignore=["W00"], extend_select=["bool-uniform"], table=TABLE)
    assert [c for c in TABLE if selection.is_enabled(c)] == ["W007", "W090"]
    assert not Selection.build(select=["W007"], ignore=["W007"], table=TABLE).is_enabled("W007")


def test_errors_can_be_ignored_too():
    assert not Selection.build(ignore=["S"], table=TABLE).is_enabled("S001")


@pytest.mark.parametrize(
    "pattern,path,ignored",
    [
        ("*.frag", "shaders/a.frag", True), ("shaders/*.frag", "shaders/a.frag", True),
        ("shaders/*.frag", "other/a.frag", False), ("**/a.frag", "a.frag", True), ("a.vert", "a.frag", False),
    ],
)
def test_per_file_ignores_match_globs_relative_to_their_base(tmp_path, pattern, path, ignored):
    rule = parse_per_file_ignore(f"{pattern}:W007,E102", TABLE, base=str(tmp_path))
    selection = Selection.build(extend_select=["W007"], per_file_ignores=[rule], table=TABLE)
    assert selection.is_enabled("W007", str(tmp_path / path)) is not ignored
    assert selection.for_path(str(tmp_path / path)).is_enabled("W001")


@pytest.mark.parametrize("text", ["*.frag", "*.frag:", ":W007"])
def test_a_malformed_per_file_ignore_is_a_selection_error(text):
    with pytest.raises(SelectionError):
        parse_per_file_ignore(text, TABLE)
