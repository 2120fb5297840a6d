"""No lint rule fires on a correct program of the corpus (issue 19's
acceptance), and each deliberately broken one trips what it announces.

Every program of ``corpus/`` is checked as ``glslx check`` checks it:
linked (a ``.vert`` and the ``.frag`` of the same stem), every
configuration of the engine-style sources (``--all-configurations``, their
include directories).  A program is deliberately broken where a file says
so: ``Deliberately wrong (W005)`` in its header (``corpus/bench``) or a
file named ``*-broken.*`` whose comments name the codes of its lines; its
findings must be among the codes it names, every one of them reported.
A correct program must report no rule finding at all under the default
selection (which leaves out the opt-in W007, ``uniform bool``: it fires on
every declaration by design), except one that is about the application,
not the shader's data flow: W006 on ``translate/variants.frag`` in the
default configuration, where the sampler is read only under ``USE_MAP``, so
without it the uniform really is inactive (location -1).  A broken program
that announces an opt-in code is checked with ``--extend-select`` of it, so
that everything it announces must be reported.

The ``broken-*`` sources do not compile (their ``expected.txt`` says
which error), so no rule runs on them and they are not listed.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from glslx.cli import main
from glslx.rules.registry import OPT_IN, all_rules

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "corpus"
PAIRED = ("lambert", "bench", "translate", "large", "link")
RULE_CODES = {rule.code for rule in all_rules()}
ABOUT_THE_APPLICATION = {("corpus/translate/variants.frag", "W006")}
FINDING = re.compile(r"^(?P<path>[^:\s]+):\d+:\d+: \w+: (?P<code>[A-Z]\d{3}) ", re.M)


def _programs() -> list[tuple[str, list[str]]]:
    """(name, glslx check arguments) of every program of the corpus."""
    programs = []
    for directory in PAIRED:
        stems: dict[str, list[str]] = {}
        for path in sorted((CORPUS / directory).glob("*")):
            if path.suffix in (".vert", ".frag"):
                stems.setdefault(path.stem, []).append(str(path.relative_to(ROOT)))
        programs += [(f"{directory}/{stem}", files) for stem, files in stems.items()]
    for directory in sorted(p for p in (CORPUS / "sources").iterdir() if p.is_dir()):
        if directory.name.startswith("broken-"):
            continue
        files = [str(p.relative_to(ROOT)) for p in sorted(directory.glob("*"))
                 if p.suffix in (".vert", ".frag", ".glsl") and not p.name.startswith("prefix.")]
        include = ["-I", str((directory / "include").relative_to(ROOT))] if (directory / "include").is_dir() else []
        programs.append((f"sources/{directory.name}", ["--all-configurations", *include, *files]))
    return programs


def _announced(path: Path) -> set[str] | None:
    """The codes a deliberately broken file names; None for a correct one."""
    text = path.read_text()
    header = "\n".join(text.splitlines()[:6])
    match = re.search(r"Deliberately wrong \(([A-Z]\d{3})\)", header)
    if match:
        return {match.group(1)}
    if "-broken." in path.name:
        return {code for comment in re.findall(r"//[^\n]*", text) for code in re.findall(r"\b[A-Z]\d{3}\b", comment)}
    return None


PROGRAMS = _programs()


def test_the_corpus_programs_are_all_listed():
    names = {name for name, _ in PROGRAMS}
    assert len(PROGRAMS) >= 60
    assert {"lambert/phong", "large/forward-lights", "sources/webgl-phong", "sources/threejs-material",
            "translate/light_struct", "bench/blinn-phong"} <= names


@pytest.mark.parametrize("name,arguments", PROGRAMS, ids=[name for name, _ in PROGRAMS])
def test_no_rule_fires_on_a_correct_program(name, arguments, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    files = sorted({p for p in arguments if p.endswith((".vert", ".frag", ".glsl"))})
    opt_in = sorted({code for path in files for code in (_announced(ROOT / path) or set()) & OPT_IN})
    extend = ["--extend-select", ",".join(opt_in)] if opt_in else []
    main(["check", "--output-format", "concise", "--no-summary", *extend, *arguments])
    out = capsys.readouterr().out
    found: dict[str, set[str]] = {}
    for match in FINDING.finditer(out):
        if match.group("code") in RULE_CODES:
            if (match.group("path"), match.group("code")) not in ABOUT_THE_APPLICATION:
                found.setdefault(match.group("path"), set()).add(match.group("code"))
    for path in files:
        announced = _announced(ROOT / path)
        codes = found.pop(path, set())
        if announced is None:
            assert codes == set(), f"{path} is correct but reports {sorted(codes)}:\n{out}"
        else:
            assert codes == announced, f"{path} announces {sorted(announced)}:\n{out}"
    assert found == {}, f"findings in files not given (includes, preludes): {found}\n{out}"

