"""``-j N`` for ``translate`` and ``shader-test``: the output of one job,
whatever N (``check``'s: tests/test_cache.py)."""

from __future__ import annotations

import shutil
from pathlib import Path

from glslx.cli import main
from glslx.jobs import ordered_map

CORPUS = Path(__file__).resolve().parent.parent / "corpus"


def test_ordered_map_keeps_the_order_of_the_items():
    assert ordered_map(lambda n: n * n, range(7), 3) == [n * n for n in range(7)]
    assert ordered_map(lambda n: n, [], 3) == []


def test_translate_with_jobs_writes_what_one_job_writes(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for name in ("lambert.vert", "lambert.frag", "phong.vert", "phong.frag"):
        shutil.copy(CORPUS / "lambert" / name, name)
    files = ["lambert.vert", "lambert.frag", "phong.vert", "phong.frag"]
    outputs = {}
    for jobs in ("1", "2"):
        assert main(["translate", "-j", jobs, *files, "-o", f"out{jobs}"]) == 0
        outputs[jobs] = {p.name: p.read_text() for p in sorted((tmp_path / f"out{jobs}").iterdir())}
        assert main(["translate", "-j", jobs, "--diff", *files]) == 0
        outputs[jobs]["diff"] = capsys.readouterr().out
    assert len(outputs["1"]) >= 6 and outputs["1"]["diff"]
    assert outputs["2"] == outputs["1"]


PASSING = """[require]
GLSL >= 1.10

[fragment shader]
void main() { gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); }

[test]
draw rect -1 -1 2 2
probe all rgba 0.0 1.0 0.0 1.0
"""


def test_shader_test_with_jobs_reports_in_the_order_given(tmp_path, capsys):
    for index in range(5):
        text = PASSING if index % 2 else PASSING.replace("probe all rgba 0.0 1.0", "probe all rgba 1.0 1.0")
        (tmp_path / f"t{index}.shader_test").write_text(text)
    rows = {}
    for jobs in ("1", "3"):
        assert main(["shader-test", "--json", "-j", jobs, str(tmp_path)]) == 1
        rows[jobs] = [line for line in capsys.readouterr().out.splitlines()]
    strip = [[part for part in row.split(",") if "seconds" not in part and "time" not in part] for row in rows["1"]]
    assert strip == [[part for part in row.split(",") if "seconds" not in part and "time" not in part]
                     for row in rows["3"]]
    assert len(rows["1"]) == 5 and '"fail"' in rows["1"][0] and '"pass"' in rows["1"][1]


def test_the_convention_prefix_is_the_check_paths():
    from glslx import checking, jobs

    assert jobs.CONVENTION_PREFIX == checking.CONVENTION_PREFIX


def test_a_run_served_from_the_cache_does_not_import_the_checker(tmp_path):
    """A warm re-run reads its reports: the check path, the front end and the
    rules stay unimported (start-up, issue 14)."""
    import os
    import subprocess
    import sys

    (tmp_path / "a.frag").write_text("uniform bool flag;\nvoid main() { gl_FragColor = vec4(float(flag)); }\n")
    env = {k: v for k, v in os.environ.items() if k != "GLSLX_NO_CACHE"}
    code = ("import sys\nfrom glslx.cli import main\ncode = main(['check', '--extend-select', 'W007', 'a.frag'])\n"
            "print(sorted(m for m in sys.modules if m.startswith(('glslx.checking', 'glslx.syntax.parser', "
            "'glslx.semantic', 'glslx.link.program', 'glslx.program'))))\nsys.exit(code)")
    first = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True)
    second = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert first.returncode == second.returncode == 1
    assert "glslx.checking" in first.stdout.splitlines()[-1]
    assert second.stdout.splitlines()[-1] == "[]"
    assert "W007" in second.stdout
