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
