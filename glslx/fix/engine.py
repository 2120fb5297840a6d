"""The passes of ``glslx check --fix``.

Each pass checks the current texts (the same :func:`glslx.checking.check_files`
as ``glslx check``, so only diagnostics that are reported -- selected and not
suppressed -- are fixed), applies the applicable fixes of every file, and
checks again.  It stops when no applicable fix is left, or after
:data:`MAX_PASSES` passes (ruff's bound is 100; a fix that keeps producing
new fixes is a bug, and the remaining ones are reported, not applied).

Fixes never hide errors: a pass that would give a file an error it did not
have is undone for that file, and the file is left as the previous pass left
it (and says so); the final report is a full check of the fixed texts, so
whatever errors the file still has are reported.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Sequence

from ..records import field, record
from .apply import apply_all

MAX_PASSES = 100


@record
class FixOutcome:
    """What the passes did: the final texts and reports, and what was fixed."""

    texts: dict[str, str]
    originals: dict[str, str]
    reports: list
    fixed: Counter = field(default_factory=Counter)
    reverted: dict[str, list] = field(default_factory=dict)
    converged: bool = True

    @property
    def changed(self) -> list[str]:
        return [path for path, text in self.texts.items() if text != self.originals[path]]

    @property
    def fixed_total(self) -> int:
        return sum(self.fixed.values())


def _decode(data: bytes) -> str:
    return data.decode("utf-8", errors="surrogateescape")


def encode(text: str) -> bytes:
    """The bytes of a fixed text: undecodable bytes of the original come back unchanged."""
    return text.encode("utf-8", errors="surrogateescape")


def _errors(report) -> list:
    return [d for d in report.diagnostics if d.is_error]


def fix_inputs(
    inputs: Sequence[tuple[str, bytes, str]],
    check: Callable[[list[tuple[str, bytes, str]]], list],
    *,
    unsafe: bool = False,
    max_passes: int = MAX_PASSES,
) -> FixOutcome:
    """Fix ``inputs`` (``(path, data, stage)``) to a fixed point; ``check``
    returns one report per input (first, in order) and per partner file."""
    stages = {path: stage for path, _, stage in inputs}
    texts = {path: _decode(data) for path, data, _ in inputs}
    originals = dict(texts)
    outcome = FixOutcome(texts, originals, [])

    def run() -> list:
        return check([(path, encode(texts[path]), stages[path]) for path in texts])

    reports = run()
    frozen: set[str] = set()  # files a pass would have given errors: not fixed any more
    for _ in range(max_passes):
        previous = dict(texts)
        found = [d for report in reports if report.path in texts for d in report.diagnostics]
        new_texts, fixed = apply_all(texts, found, unsafe=unsafe, frozen=frozenset(frozen))
        if not fixed:
            break
        texts.update(new_texts)
        before = {report.path: len(_errors(report)) for report in reports}
        reports = run()
        worse = [r.path for r in reports
                 if r.path in texts and texts[r.path] != previous[r.path] and len(_errors(r)) > before.get(r.path, 0)]
        if worse:
            # Undo the whole pass (a fix may span files), and fix those files no more.
            texts.update(previous)
            for path in worse:
                outcome.reverted[path] = sorted({d.code for d in fixed})
                frozen.add(path)
            reports = run()
            continue
        outcome.fixed.update(d.code for d in fixed)
    else:
        outcome.converged = False
    outcome.reports = reports
    return outcome


def unified_diff(path: str, before: str, after: str) -> str:
    """The change to one file as a unified diff (``--- a/PATH``/``+++ b/PATH``,
    git's form: ``patch -p1`` applies it, from ``/`` for an absolute path),
    line endings as they are in the file."""
    import difflib

    lines = difflib.unified_diff(before.splitlines(keepends=True), after.splitlines(keepends=True),
                                 fromfile=f"a/{path.lstrip('/')}", tofile=f"b/{path.lstrip('/')}")
    out = []
    for line in lines:
        out.append(line if line.endswith("\n") else line + "\n\\ No newline at end of file\n")
    return "".join(out)


def write_keeping_mode(path: str, data: bytes) -> None:
    """Replace ``path`` with ``data`` atomically (a temporary file in the same
    directory, then a rename), keeping the file's permission bits; a
    symbolic link stays a link to the rewritten file."""
    import os
    import tempfile

    path = os.path.realpath(path)  # write through a symbolic link, keeping the link
    directory = os.path.dirname(path)
    mode = os.stat(path).st_mode & 0o7777
    fd, temp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.", suffix=".tmp", dir=directory)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(temp, mode)
        os.replace(temp, path)
    except BaseException:
        try:
            os.unlink(temp)
        except OSError:
            pass
        raise
