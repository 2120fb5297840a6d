"""Every diagnostic code has a page (issue 12, item 11): ``glslx rule CODE``
prints it, the SARIF report's ``helpUri`` points at it, and each example
written as a ``glsl`` block reports its code."""

from __future__ import annotations

import json
import re
from pathlib import Path
from urllib.parse import unquote, urlparse

import pytest

import glslx
from glslx import code_pages
from glslx.cli import main
from glslx.codes import all_codes
from glslx.rules.registry import rule_for

CODES = all_codes()
PAGED = [code for code in CODES if rule_for(code) is None]
FENCE = re.compile(r"^```(?P<info>[^\n]*)\n(?P<body>.*?)^```\s*$", re.MULTILINE | re.DOTALL)
SUFFIX = {"vertex": "vert", "fragment": "frag", "geometry": "geom"}


def test_every_registered_code_has_a_page():
    missing = [code for code in CODES if rule_for(code) is None and code_pages.section(code) is None]
    assert missing == []


@pytest.mark.parametrize("code", PAGED)
def test_a_page_says_what_why_example_and_fix_in_that_order(code):
    name, body = code_pages.section(code)
    assert name == CODES[code][0]
    positions = [body.find(f"**{part}**") for part in code_pages.PARTS]
    assert -1 not in positions and positions == sorted(positions), positions
    example = body[positions[2]:positions[3]]
    assert FENCE.search(example), "the example has no code block"


def test_every_page_is_of_a_registered_code():
    for path in Path(code_pages.DIRECTORY).glob("*.md"):
        for code in re.findall(r"^## ([A-Z][0-9]{3}) ", path.read_text(), re.MULTILINE):
            assert code in CODES, f"{path.name} documents {code}, which is not registered"


def _example(code: str) -> list[tuple[list[str], str]]:
    _, body = code_pages.section(code)
    example = body[body.find("**Example.**"):body.find("**Fix.**")]
    return [(m.group("info").split(), m.group("body")) for m in FENCE.finditer(example)
            if m.group("info").split()[:1] == ["glsl"]]


CHECKED = [code for code in PAGED if _example(code)]


def test_most_pages_have_an_example_that_is_checked():
    assert len(CHECKED) >= 130, len(CHECKED)


@pytest.mark.parametrize("code", CHECKED)
def test_the_example_reports_its_code(code):
    blocks = _example(code)
    sources, target = {}, None
    for index, (info, body) in enumerate(blocks):
        sources[f"example{index}.{SUFFIX[info[1]]}"] = body
        for word in info[2:]:
            if word.startswith("translate"):
                target = word.partition("=")[2].replace("-", " ") or "330 core"
    if target:
        found = [d.code for d in glslx.translate(sources, target=target).diagnostics]
    else:
        found = [d.code for d in glslx.check(sources, isolated=True, select=["ALL"], program=len(sources) > 1)]
    assert code in found


@pytest.mark.parametrize("code", PAGED)
def test_the_rule_command_prints_the_page_of_every_code(code, capsys):
    assert main(["rule", code]) == 0
    assert capsys.readouterr().out.startswith(f"# {code} {CODES[code][0]}\n\n**What it means.**")


def test_the_rule_command_finds_a_code_by_name(capsys):
    assert main(["rule", "varying-type-mismatch"]) == 0
    assert capsys.readouterr().out.startswith("# L002 varying-type-mismatch\n")


def test_sarif_help_uris_point_at_pages_that_exist(tmp_path, capsys):
    shader = tmp_path / "a.frag"
    shader.write_text("void main() { gl_FragColor = vec4(1.0); }\n")
    main(["check", "--isolated", "--no-summary", "--output-format", "sarif", str(shader)])
    rules = json.loads(capsys.readouterr().out)["runs"][0]["tool"]["driver"]["rules"]
    assert {rule["id"] for rule in rules} >= set(CODES)
    for rule in rules:
        uri = urlparse(rule["helpUri"])
        path = Path(unquote(uri.path))
        assert uri.scheme == "file" and path.is_file(), rule["helpUri"]
        text = path.read_text()
        if uri.fragment:
            code, _, name = uri.fragment.partition("-")
            assert f"\n## {code.upper()} {name}\n" in text
        else:
            assert f'CODE = "{rule["id"]}"' in text  # a lint rule's module, whose docstring is its page
