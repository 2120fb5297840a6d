"""``glslx check`` links: stems, partners on disk, ``--program``, the
configuration's ``programs`` table, ``--no-link``, selection and
suppression of link codes, and the rendered form showing both sides."""

from __future__ import annotations

from pathlib import Path

from glslx.cli import main
from glslx.diagnostics import render_full
from glslx.link.grouping import group_files

VERT = "varying vec2 vUv;\nvoid main() {\n    vUv = gl_MultiTexCoord0.xy;\n    gl_Position = ftransform();\n}\n"
FRAG_BAD = "varying vec3 vUv;\nvoid main() {\n    gl_FragColor = vec4(vUv, 1.0);\n}\n"
FRAG_OK = "varying vec2 vUv;\nvoid main() {\n    gl_FragColor = vec4(vUv, 0.0, 1.0);\n}\n"


def write(directory: Path, name: str, text: str) -> str:
    path = directory / name
    path.write_text(text)
    return str(path)


def concise(capsys) -> list[str]:
    return capsys.readouterr().out.strip().splitlines()


def run(*argv: str) -> int:
    return main(["check", "--no-summary", "--isolated", "--output-format", "concise", *argv])


def test_two_files_with_one_stem_link(tmp_path, capsys):
    vert, frag = write(tmp_path, "phong.vert", VERT), write(tmp_path, "phong.frag", FRAG_BAD)
    assert run(vert, frag) == 1
    (line,) = concise(capsys)
    assert line.startswith(f"{frag}:1:14: error: L002 varying `vUv` is vec2 in the vertex shader")


def test_a_clean_pair_exits_zero(tmp_path, capsys):
    assert run(write(tmp_path, "a.vert", VERT), write(tmp_path, "a.frag", FRAG_OK)) == 0
    assert concise(capsys) == []


def test_a_file_given_alone_finds_its_partner_on_disk(tmp_path, capsys):
    write(tmp_path, "phong.vert", VERT)
    frag = write(tmp_path, "phong.frag", FRAG_BAD)
    assert run(frag) == 1
    assert " L002 " in concise(capsys)[0]


def test_a_partner_side_edit_is_reported_with_the_primary_span_in_the_partner(tmp_path, capsys):
    vert = write(tmp_path, "phong.vert", VERT)
    frag = write(tmp_path, "phong.frag", FRAG_BAD)
    assert run(vert) == 1
    (line,) = concise(capsys)
    assert line.startswith(f"{frag}:1:14: error: L002")


def test_partner_findings_without_a_span_in_the_given_file_are_not_reported(tmp_path, capsys):
    vert = "varying vec2 vUv;\nvarying vec3 spare;\nvoid main() { vUv = vec2(0.0); spare = vec3(1.0); gl_Position = ftransform(); }\n"
    write(tmp_path, "p.vert", vert)
    frag = write(tmp_path, "p.frag", FRAG_OK)
    assert run(frag) == 0  # the L004 warning lies in p.vert only
    assert run(str(tmp_path / "p.vert")) == 1
    assert " L004 " in concise(capsys)[-1]


def test_no_link_checks_each_file_alone(tmp_path, capsys):
    write(tmp_path, "phong.vert", VERT)
    assert run("--no-link", write(tmp_path, "phong.frag", FRAG_BAD)) == 0


def test_different_stems_each_missing_a_stage_link_as_one_program(tmp_path, capsys):
    # The grouping rule's step 5: each borrows the stage it lacks from the other.
    assert run(write(tmp_path, "a.vert", VERT), write(tmp_path, "b.frag", FRAG_BAD)) == 1
    assert " L002 " in concise(capsys)[0]


def test_different_stems_with_partners_on_disk_do_not_link(tmp_path, capsys):
    write(tmp_path, "a.frag", FRAG_OK)
    write(tmp_path, "b.vert", VERT)
    assert run(write(tmp_path, "a.vert", VERT), write(tmp_path, "b.frag", FRAG_BAD)) == 1
    assert [line.split(" ")[2] for line in concise(capsys)] == ["L002"]  # b.frag with b.vert only


def test_program_flag_links_arbitrary_names_with_stages(tmp_path, capsys):
    vert, frag = write(tmp_path, "one.glsl", VERT), write(tmp_path, "two.glsl", FRAG_BAD)
    assert run("--program", "--stage", "vert,frag", vert, frag) == 1
    assert " L002 " in concise(capsys)[0]
    assert run("--no-link", "--stage", "vert,frag", vert, frag) == 0


def test_program_flag_links_several_shaders_of_one_stage(tmp_path, capsys):
    a = write(tmp_path, "a.glsl", "void f();\nvoid main() { f(); }\n")
    b = write(tmp_path, "b.glsl", "void f() { gl_Position = ftransform(); }\n")
    assert run("--program", "--stage", "vert", a, b) == 0
    assert run("--program", "--stage", "vert", a) == 1
    assert " L032 " in concise(capsys)[-1]


def test_stage_list_must_match_the_files(tmp_path, capsys):
    assert main(["check", "--stage", "vert,frag", write(tmp_path, "a.glsl", VERT)]) == 2


def test_configured_programs_link_files_with_unrelated_names(tmp_path, capsys):
    (tmp_path / "glslx.toml").write_text('programs = [{ name = "blur", files = ["shaders/v.vert", "f.frag"] }]\n')
    (tmp_path / "shaders").mkdir()
    write(tmp_path / "shaders", "v.vert", VERT)
    frag = write(tmp_path, "f.frag", FRAG_BAD)
    assert main(["check", "--no-summary", "--output-format", "concise", frag]) == 1
    assert " L002 " in concise(capsys)[0]


def test_link_codes_can_be_ignored_and_selected(tmp_path, capsys):
    vert, frag = write(tmp_path, "a.vert", VERT), write(tmp_path, "a.frag", FRAG_BAD)
    assert run("--ignore", "L002", vert, frag) == 0
    assert run("--ignore", "varying-type-mismatch", vert, frag) == 0
    assert run("--select", "L", vert, frag) == 1


def test_link_diagnostics_obey_inline_suppressions(tmp_path, capsys):
    vert = write(tmp_path, "a.vert", VERT)
    frag = write(tmp_path, "a.frag", "varying vec3 vUv; // glslx: ignore[L002]\n" + FRAG_BAD.split("\n", 1)[1])
    status = run(vert, frag)
    lines = concise(capsys)
    assert [line for line in lines if ": error: L002 " in line] == []
    # the silenced link error is still told of, as a note (exit 0)
    assert len(lines) == 1 and ": note: W094 1 error of compilation or linking is silenced (the first here: L002 " \
        "varying `vUv` is vec2 in the vertex shader, vec3 in the fragment shader)" in lines[0]
    assert status == 0


def test_rendered_mismatch_shows_both_sides(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    write(tmp_path, "blur.vert", VERT)
    write(tmp_path, "blur.frag", FRAG_BAD)
    assert main(["check", "--no-summary", "--isolated", "--color", "never", "blur.frag"]) == 1
    assert capsys.readouterr().out.strip() == "\n".join([
        "error[L002]: varying `vUv` is vec2 in the vertex shader, vec3 in the fragment shader",
        " --> blur.frag:1:14",
        "  |",
        "1 | varying vec3 vUv;",
        "  |              ^^^",
        " ::: blur.vert:1:14",
        "  |",
        "1 | varying vec2 vUv;",
        "  |              --- vertex declaration (vec2)",
        "  = help: declare the varying with the same type and array size in both stages",
    ])


def test_render_full_of_a_missing_varying(tmp_path):
    from glslx.frontend import front_end_bytes
    from glslx.link import link
    from glslx.program import Program

    vert = front_end_bytes("v.vert", b"void main() { gl_Position = ftransform(); }\n", "vertex")
    frag = front_end_bytes("v.frag", b"varying vec3 n;\nvoid main() { gl_FragColor = vec4(n, 1.0); }\n", "fragment")
    (diagnostic,) = link(Program([vert, frag]))
    assert render_full(diagnostic) == "\n".join([
        "error[L001]: varying `n` is read by the fragment shader but not declared in the vertex shader",
        " --> v.frag:2:35",
        "  |",
        "2 | void main() { gl_FragColor = vec4(n, 1.0); }",
        "  |                                   ^",
        "  |",
        "1 | varying vec3 n;",
        "  |              - fragment declaration",
        " ::: v.vert:1:6",
        "  |",
        "1 | void main() { gl_Position = ftransform(); }",
        "  |      ---- declare and write `n` in this vertex shader",
        "  = help: declare `varying vec3 n;` in the vertex shader and assign it there (GLSL 1.10 §4.3.6: "
        "varyings read in the fragment shader must be declared in the vertex shader)",
    ])


def test_grouping_by_stem_and_ambiguous_partners(tmp_path):
    frag = write(tmp_path, "x.frag", FRAG_OK)
    write(tmp_path, "x.vert", VERT)
    (group,) = group_files([(frag, "fragment")])
    assert [Path(p).name for p, _ in group.partners] == ["x.vert"]
    write(tmp_path, "x.vs", VERT)
    (group,) = group_files([(frag, "fragment")])
    assert group.partners == []  # x.vert or x.vs: neither is taken


def test_a_missing_varying_is_reported_through_the_vertex_file_alone(tmp_path, monkeypatch, capsys):
    """Issue 15 item 11: the fix (declare the varying) belongs in the vertex
    shader, so checking only that file (as the pre-commit hook does) reports it."""
    monkeypatch.chdir(tmp_path)
    write(tmp_path, "m.vert", "void main() { gl_Position = ftransform(); }\n")
    write(tmp_path, "m.frag", "varying vec3 n;\nvoid main() { gl_FragColor = vec4(n, 1.0); }\n")
    assert main(["check", "--no-summary", "--isolated", "--output-format", "concise", "m.vert"]) == 1
    assert "L001 varying `n` is read by the fragment shader" in capsys.readouterr().out


def test_an_unwritten_fixed_function_varying_is_reported_through_either_file(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    write(tmp_path, "t.vert", "void main() { gl_Position = ftransform(); }\n")
    write(tmp_path, "t.frag", "uniform sampler2D s;\nvoid main() { gl_FragColor = texture2D(s, gl_TexCoord[0].st); }\n")
    for given in ("t.vert", "t.frag"):
        assert main(["check", "--no-summary", "--isolated", "--output-format", "concise", given]) == 1
        out = capsys.readouterr().out
        assert out.startswith("t.vert:1:6: warning: L007 the fragment shader reads `gl_TexCoord[0]`"), out
