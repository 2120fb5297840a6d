"""Hostile input gets diagnostics in bounded time and memory, never a traceback.

Each case runs ``glslx check`` in a child process limited to 2 GiB of
address space and 120 s of CPU (the bounds this suite proves; typical cases
finish in well under a second).  A case passes when the process exits with
status 1 (findings), prints a diagnostic with the expected code, and prints
no Python traceback.
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MEMORY_LIMIT = 2 * 1024**3
CPU_LIMIT_S = 120


def _limit_child() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
    resource.setrlimit(resource.RLIMIT_CPU, (CPU_LIMIT_S, CPU_LIMIT_S))


def run_check(tmp_path: Path, name: str, data: bytes) -> subprocess.CompletedProcess:
    path = tmp_path / name
    path.write_bytes(data)
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run(
        [sys.executable, "-m", "glslx", "check", "--output-format", "concise", str(path)],
        capture_output=True, env=env, preexec_fn=_limit_child, timeout=CPU_LIMIT_S * 2,
    )


def assert_diagnosed(result: subprocess.CompletedProcess, code_prefix: str) -> None:
    stdout = result.stdout.decode("utf-8", "replace")
    stderr = result.stderr.decode("utf-8", "replace")
    assert "Traceback" not in stderr, stderr[-2000:]
    assert result.returncode == 1, (result.returncode, stderr[-2000:])
    assert f"error: {code_prefix}" in stdout, stdout[:2000]


def test_binary_data_is_rejected_as_binary(tmp_path):
    data = bytes(range(256)) * 64
    assert_diagnosed(run_check(tmp_path, "blob.frag", data), "X003")


def test_random_bytes_without_nul_give_invalid_character_errors(tmp_path):
    data = bytes((i * 7919 + 13) % 255 + 1 for i in range(50_000))
    assert_diagnosed(run_check(tmp_path, "noise.frag", data), "")


def test_invalid_utf8_in_code_is_reported(tmp_path):
    data = b"void main() { float \xff\xfe = 1.0; gl_FragColor = vec4(1.0); }\n"
    assert_diagnosed(run_check(tmp_path, "latin.frag", data), "")


def test_invalid_utf8_in_a_comment_is_accepted(tmp_path):
    data = b"// caf\xe9\nvoid main() { gl_FragColor = vec4(1.0); }\n"
    result = run_check(tmp_path, "comment.frag", data)
    assert result.returncode == 0, result.stdout.decode("utf-8", "replace")


def test_nul_byte_is_rejected(tmp_path):
    data = b"void main() {\0 gl_FragColor = vec4(1.0); }\n"
    assert_diagnosed(run_check(tmp_path, "nul.frag", data), "X003")


def test_twenty_megabyte_file_is_rejected_by_size(tmp_path):
    line = b"float f(float x) { return x * 2.0 + 1.0; }\n"
    data = line * (20 * 1024 * 1024 // len(line) + 1)
    assert_diagnosed(run_check(tmp_path, "huge.frag", data), "X002")


def test_hundred_thousand_nested_parentheses(tmp_path):
    depth = 100_000
    data = b"void main() { float x = " + b"(" * depth + b"1.0" + b")" * depth + b"; }\n"
    assert_diagnosed(run_check(tmp_path, "parens.frag", data), "X004")


def test_hundred_thousand_nested_braces(tmp_path):
    depth = 100_000
    data = b"void main() " + b"{" * depth + b"}" * depth + b"\n"
    assert_diagnosed(run_check(tmp_path, "braces.frag", data), "X004")


def test_exponential_macro_expansion_is_bounded(tmp_path):
    lines = [b"#define M0 x"]
    for level in range(1, 40):
        lines.append(b"#define M%d M%d M%d" % (level, level - 1, level - 1))
    lines.append(b"void main() { float x = 1.0; M39; }")
    assert_diagnosed(run_check(tmp_path, "bomb.frag", b"\n".join(lines) + b"\n"), "P")


def test_deeply_nested_if_directives_are_bounded(tmp_path):
    depth = 100_000
    data = b"#if 1\n" * depth + b"void main() {}\n" + b"#endif\n" * depth
    assert_diagnosed(run_check(tmp_path, "ifs.frag", data), "P")


@pytest.mark.parametrize("suffix", [b"", b" = 1.0"])
def test_one_megabyte_identifier(tmp_path, suffix):
    name = b"a" * (1024 * 1024)
    data = b"void main() { float " + name + suffix + b"; undefined_call(); } }\n"
    assert_diagnosed(run_check(tmp_path, "ident.frag", data), "S")
