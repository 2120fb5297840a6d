"""``glslx check --fix``/``--unsafe-fixes``/``--fix-only``/``--diff`` on the corpus and on small cases."""

from __future__ import annotations

import os
import shutil
import stat
import subprocess
from collections import Counter
from pathlib import Path

import pytest

from glslx.checking import check_file
from glslx.cli import main
from glslx.rules.selection import Selection
from glslx.stages import stage_from_filename

CORPUS = Path(__file__).resolve().parents[2] / "corpus" / "lambert"


def _copy_broken(directory: Path) -> list[Path]:
    paths = []
    for suffix in ("vert", "frag"):
        target = directory / f"lambert-broken.{suffix}"
        shutil.copyfile(CORPUS / target.name, target)
        paths.append(target)
    return paths


def _codes(path: Path, extend_select=()) -> Counter:
    selection = Selection.build(extend_select=extend_select)
    report = check_file(str(path), path.read_bytes(), stage_from_filename(str(path)), selection)
    return Counter(d.code for d in report.diagnostics)


@pytest.mark.parametrize("selected,bool_uniforms", [([], 0), (["--extend-select", "W007"], 1)])
def test_fix_on_the_broken_lambert_leaves_only_warnings_without_a_safe_fix(tmp_path, capsys, selected,
                                                                           bool_uniforms):
    vert, frag = _copy_broken(tmp_path)
    status = main(["check", "--fix", "--output-format", "concise", *selected, str(vert), str(frag)])
    captured = capsys.readouterr()
    assert status == 1
    remaining = Counter(line.split(": ")[2].split()[0] for line in captured.out.splitlines())
    # W006 (trust decides), W001 (unsafe), L004 (the fragment never reads it), and the opt-in W007
    # (display-only note) where it is selected.
    assert remaining == Counter({"W006": 3, "W001": 1, "L004": 1}) + Counter({"W007": bool_uniforms})
    assert f"5 fixed, {5 + bool_uniforms} remaining" in captured.err
    text = vert.read_text()
    assert "vec3 myvert = myvert4.xyz / myvert4.w;" in text
    assert "gl_NormalMatrix * gl_Normal" in text and "gl_ModelViewMatrix * vec4(gl_Normal" not in text
    assert "max(0.0, dot(normalize(lightdir), normalize(mynorm)))" in text
    assert frag.read_bytes() == (CORPUS / frag.name).read_bytes()
    # The result compiles: no error from glslx, nor from glslangValidator where it is installed.
    for path in (vert, frag):
        assert not any(code[0] in "XPSE" for code in _codes(path))
    if shutil.which("glslangValidator"):
        subprocess.run(["glslangValidator", str(vert), str(frag)], check=True, capture_output=True)


def test_diff_prints_exactly_what_fix_writes(tmp_path, capsys):
    fixed_dir, diff_dir = tmp_path / "fixed", tmp_path / "diffed"
    fixed_dir.mkdir()
    diff_dir.mkdir()
    _copy_broken(fixed_dir)
    originals = _copy_broken(diff_dir)
    before = [p.read_bytes() for p in originals]
    assert main(["check", "--diff", *map(str, originals)]) == 1
    diff = capsys.readouterr().out
    assert [p.read_bytes() for p in originals] == before  # --diff writes nothing
    assert main(["check", "--fix", *(str(fixed_dir / p.name) for p in originals)]) == 1
    capsys.readouterr()
    # Apply the printed diff with patch(1) and compare with what --fix wrote.
    patch = shutil.which("patch")
    assert patch, "patch(1) is needed to apply the diff"
    subprocess.run([patch, "-p1", "-s", "-d", "/", "--no-backup-if-mismatch"],
                   input=diff, text=True, check=True)
    for path in originals:
        assert path.read_bytes() == (fixed_dir / path.name).read_bytes()


def test_diff_exits_0_and_prints_nothing_when_nothing_is_fixable(tmp_path, capsys):
    shader = tmp_path / "ok.frag"
    shader.write_text("#version 110\nvoid main() { gl_FragColor = vec4(1.0); }\n")
    assert main(["check", "--diff", str(shader)]) == 0
    assert capsys.readouterr().out == ""


def test_fix_only_reports_the_count_and_exits_0(tmp_path, capsys):
    vert, frag = _copy_broken(tmp_path)
    assert main(["check", "--fix-only", str(vert), str(frag)]) == 0
    captured = capsys.readouterr()
    assert captured.out == ""
    assert "Fixed 5 findings" in captured.err


FIXES = [
    # (stage, before, after, code fixed)
    ("frag", "varying vec3 n;\nvoid main() { vec3 l = normalize(gl_LightSource[0].position.xyz);\n"
             "  gl_FragColor = vec4(max(0.0, dot(l, n))); }\n",
     "varying vec3 n;\nvoid main() { vec3 l = normalize(gl_LightSource[0].position.xyz);\n"
     "  gl_FragColor = vec4(max(0.0, dot(l, normalize(n)))); }\n", "W004"),
    ("vert", "void main() { vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
             "  vec3 l = normalize(vec3(1.0) - vec3(gl_ModelViewMatrix * gl_Vertex));\n"
             "  gl_FrontColor = dot(l, n) * gl_Color; gl_Position = ftransform(); }\n",
     "void main() { vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
     "  vec3 l = normalize(vec3(1.0) - vec3(gl_ModelViewMatrix * gl_Vertex));\n"
     "  gl_FrontColor = max(0.0, dot(l, n)) * gl_Color; gl_Position = ftransform(); }\n", "W005"),
    ("vert", "void main() { vec4 p = gl_ModelViewMatrix * gl_Vertex;\n"
             "  gl_FrontColor = vec4(p.xyz * 2.0, 1.0); gl_Position = ftransform(); }\n",
     "void main() { vec4 p = gl_ModelViewMatrix * gl_Vertex;\n"
     "  gl_FrontColor = vec4((p.xyz / p.w) * 2.0, 1.0); gl_Position = ftransform(); }\n", "W002"),
    ("vert", "void main() { vec3 n = normalize(vec3(gl_ModelViewMatrix * vec4(gl_Normal, 0.0)));\n"
             "  gl_FrontColor = vec4(n, 1.0); gl_Position = ftransform(); }\n",
     "void main() { vec3 n = normalize(vec3(vec4(gl_NormalMatrix * gl_Normal, 0.0)));\n"
     "  gl_FrontColor = vec4(n, 1.0); gl_Position = ftransform(); }\n", "W003"),
    ("frag", "void main() { gl_FragColor = vec4(0.5f); }\n",
     "void main() { gl_FragColor = vec4(0.5); }\n", "S004"),
    ("frag", "void main() { gl_FragColor = vec4(0.5); } // glslx: ignore[W007]\n",
     "void main() { gl_FragColor = vec4(0.5); }\n", "W090"),
    ("frag", "// glslx: file-ignore[W001]\nvoid main() { gl_FragColor = vec4(0.5); }\n",
     "void main() { gl_FragColor = vec4(0.5); }\n", "W090"),
    ("frag", "void main() { gl_FragColor = vec4(0.5); } // keep this // noqa: W007\n",
     "void main() { gl_FragColor = vec4(0.5); } // keep this\n", "W090"),
]


@pytest.mark.parametrize("stage,before,after,code", FIXES, ids=[f"{f[3]}-{i}" for i, f in enumerate(FIXES)])
def test_each_safe_fix_rewrites_and_the_result_checks_clean_of_it(stage, before, after, code, tmp_path, capsys):
    shader = tmp_path / f"case.{stage}"
    shader.write_text("#version 110\n" + before)
    assert code in _codes(shader, ["W007"])  # the W090 cases suppress the opt-in W007: it is selected
    main(["check", "--fix", "--no-link", "--extend-select", "W007", str(shader)])
    capsys.readouterr()
    assert shader.read_text() == "#version 110\n" + after
    codes = _codes(shader, ["W007"])
    assert code not in codes
    assert not any(c[0] in "XPSE" and c != "S004" for c in codes)


def test_unused_suppression_keeps_the_codes_that_are_used(tmp_path, capsys):
    shader = tmp_path / "case.frag"
    shader.write_text("#version 110\nuniform bool b; // glslx: ignore[W007, W001]\n"
                      "void main() { gl_FragColor = vec4(b ? 1.0 : 0.0); }\n")
    main(["check", "--fix", "--extend-select", "W007", str(shader)])
    capsys.readouterr()
    assert "uniform bool b; // glslx: ignore[W007]\n" in shader.read_text()
    assert _codes(shader, ["W007"]) == Counter()


UNSAFE_W003 = ("void main() { vec3 n = normalize(vec3(gl_ModelViewMatrixInverse * vec4(gl_Normal, 0.0)));\n"
               "  gl_FrontColor = vec4(n, 1.0); gl_Position = ftransform(); }\n")


def test_unsafe_fix_is_applied_only_with_unsafe_fixes(tmp_path, capsys):
    shader = tmp_path / "case.vert"
    shader.write_text("#version 110\n" + UNSAFE_W003)
    assert main(["check", "--fix", str(shader)]) == 1
    assert "1 more fix with --unsafe-fixes" in capsys.readouterr().err
    assert shader.read_text() == "#version 110\n" + UNSAFE_W003
    main(["check", "--fix", "--unsafe-fixes", str(shader)])
    capsys.readouterr()
    assert "vec4(gl_NormalMatrix * gl_Normal, 0.0)" in shader.read_text()
    assert "W003" not in _codes(shader)


def test_display_only_fix_of_bool_uniform_is_never_applied(tmp_path, capsys):
    shader = tmp_path / "case.frag"
    text = "#version 110\nuniform bool b;\nvoid main() { gl_FragColor = vec4(b ? 1.0 : 0.0); }\n"
    shader.write_text(text)
    report = check_file(str(shader), shader.read_bytes(), None, Selection.build(extend_select=["W007"]))
    (w007,) = [d for d in report.diagnostics if d.code == "W007"]
    assert w007.fix.applicability.value == "display-only"
    assert [e.replacement for e in w007.fix.edits] == [" // glslx: ignore[bool-uniform]"]
    assert main(["check", "--fix", "--unsafe-fixes", "--extend-select", "W007", str(shader)]) == 1
    capsys.readouterr()
    assert shader.read_text() == text


def test_fix_keeps_mode_crlf_line_endings_and_undecodable_bytes(tmp_path, capsys):
    shader = tmp_path / "case.frag"
    data = b"#version 110\r\n// caf\xe9\r\nvoid main() { gl_FragColor = vec4(0.5f); }\r\n"
    shader.write_bytes(data)
    os.chmod(shader, 0o750)
    main(["check", "--fix", "--no-link", str(shader)])
    capsys.readouterr()
    assert shader.read_bytes() == data.replace(b"0.5f", b"0.5")
    assert stat.S_IMODE(os.stat(shader).st_mode) == 0o750
    assert [p.name for p in tmp_path.iterdir()] == ["case.frag"]  # no temporary file left


def test_errors_are_reported_after_fixing(tmp_path, capsys):
    shader = tmp_path / "case.frag"
    shader.write_text("#version 110\nvoid main() { gl_FragColor = vec4(0.5f) + undefined_name; }\n")
    assert main(["check", "--fix", "--output-format", "concise", str(shader)]) == 1
    out = capsys.readouterr().out
    assert ": error: E" in out


def test_fix_of_standard_input_goes_to_standard_output(tmp_path, capfdbinary, monkeypatch):
    import io
    import sys

    data = b"#version 110\nvoid main() { gl_FragColor = vec4(0.5f); }\n"
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(data)))
    main(["check", "--fix", "--stdin-filename", "x.frag", "-"])
    captured = capfdbinary.readouterr()
    assert captured.out == data.replace(b"0.5f", b"0.5")


VERT_W001 = ("#version 110\nvarying vec4 eye;\nvoid main() {\n  eye = gl_ModelViewMatrix * gl_Vertex;\n"
             "  gl_Position = ftransform();\n}\n")


@pytest.mark.parametrize("read,fixable", [("eye.xyz", True), ("vec3(eye.x, eye.y, 0.0)", True),
                                          ("eye.xyz / eye.w", False), ("vec3(eye)", False)])
def test_vec4_position_varying_fix_changes_both_stages_only_where_readers_take_a_vec3(read, fixable, tmp_path,
                                                                                       capsys):
    vert, frag = tmp_path / "p.vert", tmp_path / "p.frag"
    vert.write_text(VERT_W001)
    frag_text = f"#version 110\nvarying vec4 eye;\nvoid main() {{ gl_FragColor = vec4(normalize({read}), 1.0); }}\n"
    frag.write_text(frag_text)
    assert main(["check", "--fix", str(vert), str(frag)]) == 1  # unsafe: not applied by --fix alone
    capsys.readouterr()
    assert vert.read_text() == VERT_W001
    main(["check", "--fix", "--unsafe-fixes", "--output-format", "concise", str(vert), str(frag)])
    out = capsys.readouterr().out
    if not fixable:
        assert vert.read_text() == VERT_W001 and frag.read_text() == frag_text
        return
    assert "varying vec3 eye;" in vert.read_text() and "varying vec3 eye;" in frag.read_text()
    assert ("eye = (gl_ModelViewMatrix * gl_Vertex).xyz / (gl_ModelViewMatrix * gl_Vertex).w;"
            in vert.read_text())
    assert "W001" not in out and ": error:" not in out and " L0" not in out


def test_broken_lambert_with_unsafe_fixes_compiles_and_links(tmp_path, capsys):
    vert, frag = _copy_broken(tmp_path)
    main(["check", "--fix", "--unsafe-fixes", "--output-format", "concise", "--extend-select", "W007", str(vert),
          str(frag)])
    out = capsys.readouterr().out
    remaining = Counter(line.split(": ")[2].split()[0] for line in out.splitlines())
    assert remaining == Counter({"W006": 3, "W007": 1, "L004": 1})
    if shutil.which("glslangValidator"):
        subprocess.run(["glslangValidator", "-l", str(vert), str(frag)], check=True, capture_output=True)


def test_normalize_fix_outside_a_lambert_cosine_is_unsafe(tmp_path, capsys):
    # Gram-Schmidt with an axis that is not unit length: the projection is no
    # cosine (the length of what is projected is meant), so --fix leaves it.
    vert = tmp_path / "frame.vert"
    vert.write_text("attribute vec3 tangent;\nvarying vec3 vTangent;\nvoid main() {\n"
                    "    vec3 n = gl_NormalMatrix * gl_Normal;\n    vec3 t = gl_NormalMatrix * tangent;\n"
                    "    vTangent = normalize(t - n * dot(n, t));\n    gl_Position = ftransform();\n}\n")
    projection = "normalize(t - n * dot(n, t))"
    assert "W004" in _codes(vert)
    main(["check", "--fix", str(vert)])
    capsys.readouterr()
    assert projection in vert.read_text()
    main(["check", "--fix", "--unsafe-fixes", str(vert)])
    capsys.readouterr()
    assert "dot(normalize(n), t)" in vert.read_text()


def test_json_output_places_each_edit_of_a_two_stage_fix_in_its_file(tmp_path, capsys):
    import json

    vert, frag = _copy_broken(tmp_path)
    main(["check", "--output-format", "json", str(vert), str(frag)])
    found = json.loads(capsys.readouterr().out)
    (w001,) = [d for d in found if d["code"] == "W001"]
    paths = [edit.get("path", w001["path"]) for edit in w001["fix"]["edits"]]
    assert sorted(set(paths)) == sorted({str(vert), str(frag)})
    frag_edit = next(e for e in w001["fix"]["edits"] if e.get("path") == str(frag))
    assert frag_edit["content"] == "vec3" and frag_edit["start"]["line"] == 8


def test_summary_without_fix_counts_what_fix_would_apply(tmp_path, capsys):
    vert, frag = _copy_broken(tmp_path)
    main(["check", str(vert), str(frag)])
    assert "10 warnings (5 fixable with --fix)" in capsys.readouterr().err
    main(["check", "--extend-select", "W007", str(vert), str(frag)])  # W007's note is display-only
    assert "11 warnings (5 fixable with --fix)" in capsys.readouterr().err


def test_fix_through_a_symbolic_link_keeps_the_link(tmp_path, capsys):
    target = tmp_path / "real.frag"
    target.write_text("#version 110\nvoid main() { gl_FragColor = vec4(0.5f); }\n")
    link = tmp_path / "link.frag"
    link.symlink_to(target)
    main(["check", "--fix", str(link)])
    capsys.readouterr()
    assert link.is_symlink() and "0.5f" not in target.read_text()
