"""Writing files safely: atomic, all-or-nothing per program, modes kept.

Every file glslx writes (``check -o FILE``, ``translate -o DIR``,
``translate --in-place``) goes through :func:`write_files`:

* each file is written completely to a temporary file in its target's
  directory, flushed and ``fsync``-ed, then renamed over the target, so a
  reader (or a crash, or ``SIGKILL``) sees the old content or the new,
  never a partial file;
* all the temporary files of one call are written before the first rename,
  so a failure while writing (a full disk, a read-only directory) leaves
  every target as it was: ``--in-place`` is all-or-nothing per program;
* a new file gets the mode ``0666 & ~umask`` (what ``open()`` would give),
  an existing one keeps its mode;
* a symbolic link is written through: its target is replaced, the link
  stays;
* a file with several hard links is replaced under this name only (the
  other names keep the old content): :func:`write_files` returns a note for
  each such file, which the command prints;
* with ``expected`` (the bytes read earlier), each file is compared with
  what was read once every temporary file is complete, just before the
  renames; a file that changed on disk since it was read is not replaced
  (:class:`FileChanged`) and nothing of the program is written.

A kill between two renames leaves each file old or new; the renames are the
last step and run back to back.
"""

from __future__ import annotations

import os
import tempfile

from .records import record


class FileChanged(OSError):
    """A file changed on disk between glslx's read and its write."""


@record
class _Pending:
    path: str      # the name given
    target: str    # where the bytes go (symbolic links resolved)
    temp: str


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _encode(data: "str | bytes") -> bytes:
    return data if isinstance(data, bytes) else data.encode("utf-8", errors="surrogateescape")


def write_files(files: "list[tuple[str, str | bytes]]", *, expected: "dict[str, bytes] | None" = None) -> list[str]:
    """Write every ``(path, data)`` or none; returns notes to print (hard
    links).  Raises :class:`OSError` (:class:`FileChanged` for a file edited
    since it was read); then no target has been replaced."""
    expected = expected or {}
    pending: list[_Pending] = []
    notes: list[str] = []
    mask = _umask()
    try:
        for path, data in files:
            target = os.path.realpath(path)
            directory = os.path.dirname(target) or "."
            fd, temp = tempfile.mkstemp(prefix=f".{os.path.basename(target)}.", suffix=".glslx-tmp", dir=directory)
            pending.append(_Pending(path, target, temp))
            try:
                _write_all(fd, _encode(data))
                try:
                    st = os.stat(target)
                    mode = st.st_mode & 0o7777
                    if st.st_nlink > 1:
                        notes.append(f"{path} has {st.st_nlink} hard links: only this name gets the new "
                                     f"content, the other {st.st_nlink - 1} keep the old")
                except FileNotFoundError:
                    mode = 0o666 & ~mask
                os.fchmod(fd, mode)
                os.fsync(fd)
            finally:
                os.close(fd)
        for item in pending:
            if item.path in expected and _current(item.target) != expected[item.path]:
                raise FileChanged(f"{item.path} changed on disk since glslx read it; nothing was written "
                                  "(run the command again)")
        for item in pending:
            os.replace(item.temp, item.target)
            item.temp = ""
        for directory in {os.path.dirname(item.target) for item in pending}:
            _fsync_directory(directory)
    finally:
        for item in pending:
            if item.temp:
                try:
                    os.unlink(item.temp)
                except OSError:
                    pass
    return notes


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


def _current(path: str) -> bytes | None:
    try:
        with open(path, "rb") as f:
            return f.read()
    except FileNotFoundError:
        return None


def _fsync_directory(directory: str) -> None:
    try:
        fd = os.open(directory or ".", os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
