"""``glslx check --watch``: a change to a watched file (given, or a partner of its program) checks again."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _wait_for(stream_lines: list[str], proc, needle: str, timeout: float = 60.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        line = proc.stderr.readline()
        if line:
            stream_lines.append(line)
            if needle in line:
                return
        elif proc.poll() is not None:
            break
    raise AssertionError(f"{needle!r} not seen; stderr so far: {''.join(stream_lines)}")


def test_watch_checks_again_when_a_file_or_its_partner_changes(tmp_path):
    vert, frag = tmp_path / "p.vert", tmp_path / "p.frag"
    vert.write_text("#version 110\nvarying vec3 v;\nvoid main() { v = vec3(1.0); gl_Position = ftransform(); }\n")
    frag.write_text("#version 110\nvarying vec3 v;\nvoid main() { gl_FragColor = vec4(v, 1.0); }\n")
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    proc = subprocess.Popen([sys.executable, "-m", "glslx", "check", "--watch", "--output-format", "concise",
                             "--extend-select", "W007", str(vert)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    seen: list[str] = []
    try:
        _wait_for(seen, proc, "watching 2 files")  # the given file and its partner
        assert "no problems found" in "".join(seen)
        frag.write_text("#version 110\nvarying vec4 v;\nvoid main() { gl_FragColor = v; }\n")  # a link mismatch
        _wait_for(seen, proc, "change detected")
        _wait_for(seen, proc, "watching")
        assert "1 error" in "".join(seen)
        vert.write_text(vert.read_text() + "uniform bool b;\n")
        _wait_for(seen, proc, "change detected")
        _wait_for(seen, proc, "watching")
    finally:
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=30)
    assert proc.returncode == 0
    assert "L00" in out and "W007" in out


def test_watch_refuses_standard_input(capsys):
    from glslx.cli import main

    assert main(["check", "--watch", "-"]) == 2
    assert "--watch cannot read standard input" in capsys.readouterr().err
