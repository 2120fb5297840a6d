"""The one grouping rule (issue 12, item 8): a shader without ``main`` is a
library linked into the programs of its stage, and a program missing a
stage borrows it from the one other program that has it — for ``check``
and ``translate`` alike."""

from __future__ import annotations

import json
from pathlib import Path

from glslx.cli import main
from glslx.link.grouping import group_files

VERT = "varying vec3 n;\nvoid main() { n = gl_Normal; gl_Position = ftransform(); }\n"
FRAG_A = "varying vec3 n;\nvoid main() { gl_FragColor = vec4(normalize(n), 1.0); }\n"
FRAG_B = "varying vec3 n;\nvoid main() { gl_FragColor = vec4(0.5 * normalize(n), 1.0); }\n"
FRAG_MAIN = "varying vec3 n;\nvec4 shade(vec3 n);\nvoid main() { gl_FragColor = shade(normalize(n)); }\n"
FRAG_LIBRARY = "vec4 shade(vec3 n) { return vec4(n, 1.0); }\n"
FRAG_WRONG = "varying vec2 n;\nvoid main() { gl_FragColor = vec4(n, 0.0, 1.0); }\n"


def write(directory: Path, name: str, text: str) -> str:
    path = directory / name
    path.write_text(text)
    return str(path)


def check(capsys, *argv: str) -> tuple[int, list[str]]:
    status = main(["check", "--no-summary", "--isolated", "--output-format", "concise", *argv])
    return status, capsys.readouterr().out.strip().splitlines()


def test_two_fragment_shaders_sharing_one_vertex_shader_check_clean(tmp_path, capsys):
    files = [write(tmp_path, "a.vert", VERT), write(tmp_path, "a.frag", FRAG_A), write(tmp_path, "b.frag", FRAG_B)]
    assert check(capsys, *files) == (0, [])


def test_the_borrowed_vertex_shader_is_linked_with_the_second_fragment_shader(tmp_path, capsys):
    files = [write(tmp_path, "a.vert", VERT), write(tmp_path, "a.frag", FRAG_A),
             write(tmp_path, "b.frag", FRAG_WRONG)]
    status, lines = check(capsys, *files)
    assert status == 1
    assert [line.split(" ")[2] for line in lines] == ["L002"] and lines[0].startswith(files[2])


def test_a_library_shader_without_main_joins_the_program_of_its_stage(tmp_path, capsys):
    files = [write(tmp_path, "main.vert", VERT), write(tmp_path, "main.frag", FRAG_MAIN),
             write(tmp_path, "lighting.frag", FRAG_LIBRARY)]
    assert check(capsys, *files) == (0, [])


def test_a_vertex_shader_shared_by_two_programs_with_two_candidates_is_not_borrowed(tmp_path):
    files = [(str(tmp_path / n), s) for n, s in (("a.vert", "vertex"), ("a.frag", "fragment"),
                                                 ("b.vert", "vertex"), ("b.frag", "fragment"),
                                                 ("c.frag", "fragment"))]
    groups = group_files(files, on_disk=False)
    assert [sorted(Path(p).name for p in g.given) for g in groups] == [
        ["a.frag", "a.vert"], ["b.frag", "b.vert"], ["c.frag"]]


def test_a_common_vertex_shader_is_shared_and_forms_no_program_of_its_own(tmp_path):
    files = [(str(tmp_path / n), s) for n, s in (("common.vert", "vertex"), ("a.frag", "fragment"),
                                                 ("b.frag", "fragment"))]
    groups = group_files(files, on_disk=False)
    assert [sorted(Path(p).name for p in g.given) for g in groups] == [
        ["a.frag", "common.vert"], ["b.frag", "common.vert"]]


def test_a_varying_written_for_only_one_of_the_fragment_shaders_is_no_warning(tmp_path, capsys):
    vert = ("varying vec3 n;\nvarying vec3 extra;\n"
            "void main() { n = gl_Normal; extra = vec3(1.0); gl_Position = ftransform(); }\n")
    frag_b = "varying vec3 extra;\nvoid main() { gl_FragColor = vec4(extra, 1.0); }\n"
    files = [write(tmp_path, "a.vert", vert), write(tmp_path, "a.frag", FRAG_A), write(tmp_path, "b.frag", frag_b)]
    assert check(capsys, *files) == (0, [])


def test_translate_groups_the_files_by_the_same_rule(tmp_path, capsys):
    files = [write(tmp_path, "a.vert", VERT), write(tmp_path, "a.frag", FRAG_A), write(tmp_path, "b.frag", FRAG_B)]
    out = tmp_path / "out"
    assert main(["translate", *files, "-o", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["a.frag", "a.interface.json", "a.vert", "b.frag",
                                                    "b.interface.json"]
    manifest = json.loads((out / "b.interface.json").read_text())
    assert [Path(f).name for f in manifest["stages"]["vertex"]["files"]] == ["a.vert"]
    assert [Path(f).name for f in manifest["stages"]["fragment"]["files"]] == ["b.frag"]


def test_translate_links_a_library_shader_into_its_program(tmp_path, capsys):
    files = [write(tmp_path, "main.vert", VERT), write(tmp_path, "main.frag", FRAG_MAIN),
             write(tmp_path, "lighting.frag", FRAG_LIBRARY)]
    out = tmp_path / "out"
    assert main(["translate", *files, "-o", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["interface.json", "lighting.frag", "main.frag", "main.vert"]


def test_a_shared_shader_that_translates_differently_per_program_is_m030_and_nothing_is_written(tmp_path, capsys):
    vert = ("varying vec3 n;\nvarying vec3 m;\n"
            "void main() { n = gl_Normal; m = gl_Vertex.xyz; gl_Position = ftransform(); }\n")
    colour = "void main() { gl_FragColor = gl_Color; }\n"  # needs gl_FrontColor from the vertex stage
    files = [write(tmp_path, "a.vert", vert), write(tmp_path, "a.frag", FRAG_A), write(tmp_path, "c.frag", colour)]
    out = tmp_path / "out"
    assert main(["translate", *files, "-o", str(out)]) == 1
    assert "error: M030 " in capsys.readouterr().err
    assert not out.exists() or not any(out.iterdir())


def test_a_library_that_no_program_needs_stays_alone_and_has_no_main(tmp_path, capsys):
    files = [write(tmp_path, "a.vert", VERT), write(tmp_path, "a.frag", FRAG_A),
             write(tmp_path, "lighting.frag", FRAG_LIBRARY)]
    status, lines = check(capsys, *files)
    assert status == 1
    assert [line.split(" ")[2] for line in lines] == ["L030"] and lines[0].startswith(files[2])


def test_a_shader_without_main_that_has_a_stem_partner_stays_with_it(tmp_path, capsys):
    files = [write(tmp_path, "main.vert", VERT), write(tmp_path, "main.frag", FRAG_MAIN),
             write(tmp_path, "lighting.vert", VERT), write(tmp_path, "lighting.frag", FRAG_LIBRARY)]
    status, lines = check(capsys, *files)
    assert status == 1
    assert sorted(line.split(" ")[2] for line in lines) == ["L004", "L030", "L032"]


def test_grouping_a_directory_of_many_shaders_is_linear(tmp_path, monkeypatch):
    """piglit's layout, thousands of single shaders in one directory: the
    directory is listed once and each program's directory computed once
    (it was a listing per program and a directory per pair of programs)."""
    import os

    from glslx.link import grouping

    files = []
    for index in range(300):
        name = tmp_path / f"s{index:04d}.{'vert' if index % 3 == 0 else 'frag'}"
        name.write_text("void main() {}\n")
        files.append((str(name), "vertex" if index % 3 == 0 else "fragment"))
    listed, directories = [], []
    real_listdir, real_directory = os.listdir, grouping._directory
    monkeypatch.setattr(grouping.os, "listdir", lambda path: listed.append(path) or real_listdir(path))
    monkeypatch.setattr(grouping, "_directory", lambda group: directories.append(1) or real_directory(group))
    groups = grouping.group_files(files)
    assert len(listed) == 1
    assert len(directories) <= 2 * len(files)
    assert sorted(p for g in groups for p in g.given) == sorted(p for p, _ in files)
