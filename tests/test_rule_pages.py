"""Every ``tests/rules/*.md`` page: its ``glsl`` blocks report exactly their markers.

A page is prose with fenced ``glsl`` blocks (the info string may name the
stage: ```` ```glsl vertex ````; default fragment).  A line that must be
flagged ends with a marker comment ``// warning: [W007]`` (several codes:
``// warning: [W007] [W007]``; severities ``error``, ``warning``,
``note``).  A ```` ```snapshot ```` block right after a ``glsl`` block is the
full rendering of that block's diagnostics; ``pytest --update-goldens``
rewrites it.  Every registered rule has a page named ``<CODE>-<NAME>.md``
and every page belongs to a rule or to a link code (``L...``): on a link
page, consecutive blocks marked ``program`` (```` ```glsl vertex program ````,
```` ```glsl fragment program ````) are linked as one program and each
block reports exactly its markers.  A page's blocks are checked under the
default selection with the page's own code selected too (``--extend-select
CODE``), so an opt-in rule's page (W007) shows what it reports once selected.
"""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

import pytest

from glslx.checking import check_file
from glslx.output import OutputContext, render
from glslx.rules.registry import all_rules
from glslx.rules.selection import Selection
from glslx.stages import ALIASES

PAGES = Path(__file__).parent / "rules"
FENCE = re.compile(r"^```(?P<info>[^\n]*)\n(?P<body>.*?)^```\s*$", re.MULTILINE | re.DOTALL)
MARKER = re.compile(r"//\s*(?P<severity>error|warning|note):\s*(?P<codes>(?:\[[A-Z][0-9]{3}\]\s*)+)\s*$")
SUFFIX = {"vertex": "vert", "fragment": "frag", "geometry": "geom", "tess_control": "tesc",
          "tess_evaluation": "tese", "compute": "comp"}


def blocks(text: str):
    """(info words, body, match) of every fenced block, in order."""
    return [(m.group("info").split(), m.group("body"), m) for m in FENCE.finditer(text)]


def markers(body: str) -> Counter:
    found: Counter = Counter()
    for number, line in enumerate(body.splitlines(), start=1):
        match = MARKER.search(line)
        if match:
            for code in re.findall(r"[A-Z][0-9]{3}", match.group("codes")):
                found[(number, match.group("severity"), code)] += 1
    return found


def check_block(info: list[str], body: str, program=(), code: str | None = None):
    """The diagnostics of one block; ``program`` are the ``(info, body)`` of
    the blocks linked with it (the block itself among them); ``code``: the
    page's code, selected as well."""
    stage = ALIASES[info[1]] if len(info) > 1 else "fragment"
    path = f"test.{SUFFIX[stage]}"
    selection = Selection.build(extend_select=[code] if code else [])
    if not program:
        return check_file(path, body.encode(), stage, selection).diagnostics
    from glslx.checking import check_files

    inputs = []
    for other_info, other_body in program:
        other_stage = ALIASES[other_info[1]]
        inputs.append((f"test.{SUFFIX[other_stage]}", other_body.encode(), other_stage))
    reports = check_files(inputs, selection.for_path)
    return [d for r in reports for d in r.diagnostics if d.source.path == path]


def program_of(glsl: list, index: int) -> list:
    """The blocks linked with block ``index``: consecutive ``program`` blocks
    of different stages around it (a repeated stage starts the next program)."""
    if "program" not in glsl[index][0]:
        return []
    groups: list[list[int]] = []
    for i, (info, _, _) in enumerate(glsl):
        if "program" not in info:
            groups.append([])
            continue
        if not groups or not groups[-1] or info[1] in {glsl[j][0][1] for j in groups[-1]}:
            groups.append([])
        groups[-1].append(i)
    group = next(g for g in groups if index in g)
    return [(glsl[i][0], glsl[i][1]) for i in group]


def page_code(page: Path) -> str:
    """``W007`` for ``W007-bool-uniform.md``."""
    return page.stem.split("-", 1)[0]


def reported(diagnostics) -> Counter:
    return Counter((d.source.physical_line_col(d.span.start)[0], str(d.severity), d.code) for d in diagnostics)


def link_pages() -> set[str]:
    from glslx.link.codes import CODES

    return {f"{code}-{name}.md" for code, (name, _) in CODES.items()}


def test_every_rule_has_a_page_and_every_page_a_rule():
    expected = {f"{rule.code}-{rule.name}.md" for rule in all_rules()}
    present = {path.name for path in PAGES.glob("*.md")} - link_pages()
    assert present - expected == set(), "pages without a rule"
    assert expected - present == set(), "rules without a page"


def _cases():
    for page in sorted(PAGES.glob("*.md")):
        glsl = [b for b in blocks(page.read_text()) if b[0][:1] == ["glsl"]]
        for index, _ in enumerate(glsl):
            yield pytest.param(page, index, id=f"{page.stem}-{index + 1}")


@pytest.mark.parametrize("page,index", list(_cases()))
def test_page_block_reports_exactly_its_markers(page, index):
    glsl = [b for b in blocks(page.read_text()) if b[0][:1] == ["glsl"]]
    info, body, _ = glsl[index]
    assert reported(check_block(info, body, program_of(glsl, index), page_code(page))) == markers(body)


@pytest.mark.parametrize("page", sorted(PAGES.glob("*.md")), ids=lambda p: p.stem)
def test_page_snapshots_match_the_full_rendering(page, request):
    text = page.read_text()
    found = blocks(text)
    updated = text
    snapshots = 0
    glsl = [b for b in found if b[0][:1] == ["glsl"]]
    for (info, body, block), (next_info, snapshot, match) in zip(found, found[1:]):
        if info[:1] != ["glsl"] or next_info[:1] != ["snapshot"]:
            continue
        snapshots += 1
        program = program_of(glsl, next(i for i, b in enumerate(glsl) if b[2] is block))
        rendered = render("full", check_block(info, body, program, page_code(page)), OutputContext()).rstrip("\n") + "\n"
        if request.config.getoption("--update-goldens"):
            updated = updated.replace(match.group(0), f"```snapshot\n{rendered}```", 1)
        else:
            assert rendered == snapshot
    assert snapshots, f"{page.name} has no ```snapshot block"
    if updated != text:
        page.write_text(updated)
