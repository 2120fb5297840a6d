"""The results cache of ``glslx check`` (glslx/cache.py, glslx/jobs.py): a
warm run reports exactly what a cold one does, and every input of a result
is part of its key."""

from __future__ import annotations

import os
import pickle
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from glslx import cache as cache_module
from glslx.cli import main

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "corpus"


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    monkeypatch.delenv("GLSLX_NO_CACHE", raising=False)
    monkeypatch.delenv("GLSLX_CACHE_DIR", raising=False)
    monkeypatch.chdir(tmp_path)
    return tmp_path


def _copy_corpus(into: Path) -> list[str]:
    for name in ("lambert", "link", "large"):
        shutil.copytree(CORPUS / name, into / name)
    shutil.copytree(CORPUS / "sources" / "terrain", into / "terrain")
    suppressed = into / "suppressed"
    suppressed.mkdir()
    (suppressed / "s.frag").write_text(
        "#version 110\nuniform bool flag; // glslx: ignore[W007]\nuniform float unused; // noqa: W001\n"
        "void main() { gl_FragColor = vec4(float(flag)); }\n")
    return sorted(str(p.relative_to(into)) for p in into.rglob("*") if p.suffix in (".vert", ".frag"))


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def _entries(root: Path) -> list[Path]:
    """The cached reports (not the table of codes, ``codes-*``)."""
    return sorted(p for p in root.glob(".glslx_cache/*/*") if p.is_file() and not p.name.startswith("codes-"))


def _forbid_checking(monkeypatch) -> None:
    def refuse(*args, **kwargs):
        raise AssertionError("checked again: the cache was not used")

    monkeypatch.setattr("glslx.checking.check_files", refuse)


def test_warm_run_reports_byte_for_byte_what_a_cold_run_reports(workdir, capsys, monkeypatch):
    files = _copy_corpus(workdir)
    (workdir / "glslx.toml").write_text('extend-select = ["W007"]\n')  # the opt-in rule too
    cold = _run(capsys, "check", "--no-cache", "-j", "1", *files)
    assert cold[0] == 1 and "W007" in cold[1] and "L0" in cold[1]
    assert not (workdir / ".glslx_cache").exists()
    first = _run(capsys, "check", *files)
    assert _entries(workdir)
    _forbid_checking(monkeypatch)
    warm = _run(capsys, "check", *files)
    assert first == cold
    assert warm == cold
    for output_format in ("json", "sarif", "concise"):
        monkeypatch.undo()
        monkeypatch.delenv("GLSLX_NO_CACHE", raising=False)
        expected = _run(capsys, "check", "--no-cache", "--output-format", output_format, *files)
        _forbid_checking(monkeypatch)
        assert _run(capsys, "check", "--output-format", output_format, *files) == expected


def test_cache_directory_is_ignored_by_git_and_tagged(workdir, capsys):
    (workdir / "a.frag").write_text("void main() { gl_FragColor = vec4(1.0); }\n")
    _run(capsys, "check", "a.frag")
    root = workdir / ".glslx_cache"
    assert (root / ".gitignore").read_text().splitlines()[-1] == "*"
    assert (root / "CACHEDIR.TAG").read_text().startswith("Signature: 8a477f597d28d172789f06886806bc55")
    mode = _entries(workdir)[0].stat().st_mode & 0o777
    umask = os.umask(0)
    os.umask(umask)
    assert mode == 0o666 & ~umask


def _lambert(workdir: Path) -> None:
    for name in ("lambert.vert", "lambert.frag"):
        shutil.copy(CORPUS / "lambert" / name, workdir / name)


def test_a_changed_partner_file_read_from_disk_is_a_miss(workdir, capsys):
    (workdir / "p.vert").write_text("varying vec3 v;\nvoid main() { v = vec3(1.0); gl_Position = ftransform(); }\n")
    (workdir / "p.frag").write_text("varying vec3 v;\nvoid main() { gl_FragColor = vec4(v, 1.0); }\n")
    clean = _run(capsys, "check", "p.vert")
    assert clean[0] == 0
    (workdir / "p.frag").write_text("varying vec4 v;\nvoid main() { gl_FragColor = v; }\n")
    changed = _run(capsys, "check", "p.vert")
    assert "L0" in changed[1] and changed[0] == 1
    assert changed == _run(capsys, "check", "--no-cache", "p.vert")


def test_a_new_partner_file_on_disk_is_a_miss(workdir, capsys):
    (workdir / "p.vert").write_text("varying vec3 v;\nvoid main() { v = vec3(1.0); gl_Position = ftransform(); }\n")
    alone = _run(capsys, "check", "p.vert")
    (workdir / "p.frag").write_text("varying vec4 v;\nvoid main() { gl_FragColor = v; }\n")
    paired = _run(capsys, "check", "p.vert")
    assert paired != alone and "L0" in paired[1]


def test_a_changed_included_file_is_a_miss(workdir, capsys):
    (workdir / "inc").mkdir()
    (workdir / "inc" / "light.glsl").write_text("float light() { return 1.0; }\n")
    (workdir / "a.frag").write_text("#version 110\n#extension GL_GOOGLE_include_directive : require\n"
                                    '#include "light.glsl"\nvoid main() { gl_FragColor = vec4(light()); }\n')
    before = _run(capsys, "check", "-I", "inc", "a.frag")
    assert before[0] == 0
    (workdir / "inc" / "light.glsl").write_text("float light() { return 1; }\n")
    after = _run(capsys, "check", "-I", "inc", "a.frag")
    assert after[0] == 1 and after == _run(capsys, "check", "--no-cache", "-I", "inc", "a.frag")


def test_an_include_that_appears_earlier_on_the_search_path_is_a_miss(workdir, capsys):
    for name in ("first", "second"):
        (workdir / name).mkdir()
    (workdir / "second" / "light.glsl").write_text("float light() { return 1.0; }\n")
    (workdir / "a.frag").write_text("#version 110\n#extension GL_GOOGLE_include_directive : require\n"
                                    '#include <light.glsl>\nvoid main() { gl_FragColor = vec4(light()); }\n')
    assert _run(capsys, "check", "-I", "first", "-I", "second", "a.frag")[0] == 0
    (workdir / "first" / "light.glsl").write_text("float light() { return true; }\n")
    assert _run(capsys, "check", "-I", "first", "-I", "second", "a.frag")[0] == 1


def test_configuration_and_options_are_part_of_the_key(workdir, capsys):
    (workdir / "a.frag").write_text("uniform bool flag;\nvoid main() { gl_FragColor = vec4(float(flag)); }\n")
    assert "W007" not in _run(capsys, "check", "a.frag")[1]  # opt-in
    assert "W007" in _run(capsys, "check", "--extend-select", "W007", "a.frag")[1]
    assert "W007" not in _run(capsys, "check", "a.frag")[1]
    (workdir / "glslx.toml").write_text('extend-select = ["W007"]\n')
    assert "W007" in _run(capsys, "check", "a.frag")[1]
    (workdir / "glslx.toml").write_text('extend-select = ["W007"]\nignore = ["W007"]\n')
    assert "W007" not in _run(capsys, "check", "a.frag")[1]
    assert "W007" not in _run(capsys, "check", "--ignore", "W006", "a.frag")[1]
    (workdir / "glslx.toml").write_text("")
    assert "W007" not in _run(capsys, "check", "a.frag")[1]
    assert "W007" in _run(capsys, "check", "--select", "ALL", "a.frag")[1]
    assert "W007" not in _run(capsys, "check", "--select", "ALL", "--ignore", "W007", "a.frag")[1]
    (workdir / "b.frag").write_text("void main() {\n#ifdef BAD\n  int x = 1.0;\n#endif\n"
                                    "  gl_FragColor = vec4(1.0); }\n")
    assert _run(capsys, "check", "b.frag")[0] == 0
    assert _run(capsys, "check", "-D", "BAD", "b.frag")[0] == 1
    assert _run(capsys, "check", "b.frag")[0] == 0


def test_a_broken_entry_is_ignored_and_rewritten(workdir, capsys):
    _lambert(workdir)
    expected = _run(capsys, "check", "lambert.vert", "lambert.frag")
    (entry,) = _entries(workdir)
    good = entry.read_bytes()
    for broken in (good[: len(good) // 2], b"", b"glslx-cache\n" + b"\x80\x05garbage", b"not a cache entry"):
        entry.write_bytes(broken)
        assert _run(capsys, "check", "lambert.vert", "lambert.frag") == expected
        assert entry.read_bytes() != broken


class _Planted:
    def __reduce__(self):
        return (os.system, ("touch planted-ran",))


def test_a_planted_entry_does_not_run_code(workdir, capsys):
    _lambert(workdir)
    expected = _run(capsys, "check", "lambert.vert", "lambert.frag")
    (entry,) = _entries(workdir)
    key = entry.name
    entry.write_bytes(b"glslx-cache\n" + pickle.dumps({"key": key, "value": _Planted(), "depends": []}))
    assert _run(capsys, "check", "lambert.vert", "lambert.frag") == expected
    assert not (workdir / "planted-ran").exists()


def test_no_cache_and_cache_dir(workdir, capsys, monkeypatch):
    (workdir / "a.frag").write_text("void main() { gl_FragColor = vec4(1.0); }\n")
    _run(capsys, "check", "--no-cache", "a.frag")
    monkeypatch.setenv("GLSLX_NO_CACHE", "1")
    _run(capsys, "check", "a.frag")
    assert not (workdir / ".glslx_cache").exists()
    monkeypatch.delenv("GLSLX_NO_CACHE")
    _run(capsys, "check", "--cache-dir", "elsewhere", "a.frag")
    assert list((workdir / "elsewhere").glob("*/*")) and not (workdir / ".glslx_cache").exists()
    (workdir / "glslx.toml").write_text('cache-dir = "build/lint-cache"\n')
    _run(capsys, "check", "a.frag")
    assert list((workdir / "build" / "lint-cache").glob("*/*"))


def test_clean_removes_the_cache(workdir, capsys):
    (workdir / "sub").mkdir()
    (workdir / "a.frag").write_text("void main() { gl_FragColor = vec4(1.0); }\n")
    _run(capsys, "check", "a.frag")
    os.chdir(workdir / "sub")
    shutil.copy(workdir / "a.frag", "a.frag")
    _run(capsys, "check", "a.frag")
    os.chdir(workdir)
    (workdir / "keep").mkdir()
    (workdir / "keep" / ".glslx_cache").mkdir()  # not a glslx cache (no tag): left alone
    code, _, err = _run(capsys, "clean")
    assert code == 0 and "Removing cache at" in err
    assert not (workdir / ".glslx_cache").exists() and not (workdir / "sub" / ".glslx_cache").exists()
    assert (workdir / "keep" / ".glslx_cache").exists()


def test_jobs_give_the_output_of_one_job(workdir, capsys):
    files = _copy_corpus(workdir)
    one = _run(capsys, "check", "--no-cache", "-j", "1", *files)
    assert _run(capsys, "check", "--no-cache", "-j", "3", *files) == one
    assert _run(capsys, "check", "--no-cache", "-j", "2", *reversed(files))[0] == one[0]


def test_units_give_the_order_of_one_run_over_all_files(workdir, capsys):
    """Partner reports (files read from disk that a link finding points into)
    come in the order of one check_files run over everything, even when the
    directories are given interleaved."""
    from glslx.checking import check_files
    from glslx.cli import _check_options, _Settings, check_arguments
    from glslx.jobs import check_in_units

    for name in ("x", "y"):
        (workdir / name).mkdir()
        (workdir / name / "p.frag").write_text("varying vec4 v;\nvoid main() { gl_FragColor = v; }\n")
        (workdir / name / "p.vert").write_text("varying vec3 v;\nvoid main() { v = vec3(1.0); gl_Position = ftransform(); }\n")
        (workdir / name / "q.vert").write_text("varying vec2 w;\nvoid main() { w = vec2(1.0); gl_Position = ftransform(); }\n")
        (workdir / name / "q.frag").write_text("varying vec3 w;\nvoid main() { gl_FragColor = vec4(w, 1.0); }\n")
    names = ["x/p.vert", "y/q.frag", "y/p.vert", "x/q.frag"]
    inputs = [(n, (workdir / n).read_bytes(), "vertex" if n.endswith("vert") else "fragment") for n in names]
    args = check_arguments(["--no-cache", "-j", "2", *names])
    settings = _Settings(args)
    common = _check_options(args, settings)["common"]
    whole = check_files(inputs, settings.selection_for, **common)
    split = check_in_units(inputs, args, settings, common)
    assert [r.path for r in split] == [r.path for r in whole]
    assert len(whole) > len(names)  # partner reports are part of it
    assert [[(d.code, d.message) for d in r.diagnostics] for r in split] == \
        [[(d.code, d.message) for d in r.diagnostics] for r in whole]


def test_concurrent_runs_share_one_cache(workdir):
    files = _copy_corpus(workdir)
    env = {k: v for k, v in os.environ.items() if k != "GLSLX_NO_CACHE"}
    command = [sys.executable, "-m", "glslx", "check", "-j", "1", *files]
    cold = subprocess.run([*command, "--no-cache"], capture_output=True, env=env, check=False)
    runs = [subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env) for _ in range(3)]
    for run in runs:
        out, err = run.communicate(timeout=600)
        assert (run.returncode, out, err) == (cold.returncode, cold.stdout, cold.stderr)
    warm = subprocess.run(command, capture_output=True, env=env, check=False)
    assert (warm.returncode, warm.stdout, warm.stderr) == (cold.returncode, cold.stdout, cold.stderr)
    assert not list(workdir.glob(".glslx_cache/*/*.tmp-*"))


def test_an_unwritable_cache_costs_time_not_results(workdir, capsys, monkeypatch):
    (workdir / "a.frag").write_text("uniform bool flag;\nvoid main() { gl_FragColor = vec4(float(flag)); }\n")
    (workdir / "blocked").write_text("a file where the cache directory would go")
    expected = _run(capsys, "check", "--no-cache", "a.frag")
    assert _run(capsys, "check", "--cache-dir", "blocked", "a.frag") == expected


def test_a_warm_run_takes_the_table_of_codes_from_the_cache(workdir, capsys, monkeypatch):
    (workdir / "a.frag").write_text("uniform bool flag;\nvoid main() { gl_FragColor = vec4(float(flag)); }\n")
    expected = _run(capsys, "check", "a.frag")
    from glslx import codes

    monkeypatch.setattr(codes, "PRESET", None)
    (table,) = workdir.glob(".glslx_cache/*/codes-*")
    monkeypatch.setattr(codes, "all_codes", lambda: (_ for _ in ()).throw(AssertionError("gathered again")))
    _forbid_checking(monkeypatch)
    assert _run(capsys, "check", "a.frag") == expected
    assert table.exists()


def test_code_fingerprint_names_the_version(monkeypatch):
    monkeypatch.setattr(cache_module, "_CODE_FINGERPRINT", None)
    first = cache_module.code_fingerprint()
    monkeypatch.setattr(cache_module, "_CODE_FINGERPRINT", None)
    monkeypatch.setattr(cache_module, "__version__", "0.0.0-other")
    assert cache_module.code_fingerprint() != first
