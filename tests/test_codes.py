"""The registry of diagnostic codes is complete and consistent."""

import re

from glslx.codes import all_codes

GROUPS = "XPSELWM"


def test_every_code_is_a_group_letter_and_three_digits_with_a_kebab_case_name():
    for code, (name, summary) in all_codes().items():
        assert re.fullmatch(rf"[{GROUPS}]\d{{3}}", code), code
        assert re.fullmatch(r"[a-z0-9]+(-[a-z0-9]+)*", name), (code, name)
        assert summary, code


def test_names_are_unique():
    names = [name for name, _ in all_codes().values()]
    assert len(names) == len(set(names)), sorted(n for n in names if names.count(n) > 1)


def test_every_phase_contributes_codes():
    groups = {code[0] for code in all_codes()}
    assert set("XPSELWM") <= groups


def test_declare_refuses_a_code_another_module_declared():
    import pytest

    from glslx.codes import CodeError, declare, owner_of

    assert owner_of("E001") == "glslx.semantic.codes"
    with pytest.raises(CodeError, match="E001 is declared by both glslx.semantic.codes and tests.elsewhere"):
        declare("tests.elsewhere", {"E001": ("undeclared-identifier", "again")})
    assert owner_of("E001") == "glslx.semantic.codes"


def test_declare_refuses_malformed_codes_and_names():
    import pytest

    from glslx.codes import CodeError, declare

    with pytest.raises(CodeError, match="group letter"):
        declare("tests.malformed", {"E1": ("short", "x")})
    with pytest.raises(CodeError, match="kebab-case"):
        declare("tests.malformed", {"Q999": ("Not Kebab", "x")})


def test_every_code_is_declared_by_a_listed_phase():
    from glslx.codes import PHASES, owner_of

    owners = {owner_of(code) for code in all_codes()}
    assert owners <= set(PHASES)
    assert "glslx.rules.registry" in owners and "glslx.syntax.pp_include" in owners


def test_no_module_keeps_a_code_table_outside_the_registry():
    # a CODES table assigned a dict literal would not be declared (and not checked for reuse)
    import ast
    from pathlib import Path

    import glslx

    offenders = []
    for path in sorted(Path(glslx.__file__).parent.rglob("*.py")):
        for node in ast.parse(path.read_text(encoding="utf-8")).body:
            target = node.target if isinstance(node, ast.AnnAssign) else (
                node.targets[0] if isinstance(node, ast.Assign) and len(node.targets) == 1 else None)
            if isinstance(target, ast.Name) and target.id.endswith("CODES") and isinstance(node.value, ast.Dict):
                offenders.append(f"{path.name}:{node.lineno}")
    assert offenders == []
