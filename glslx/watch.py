"""``glslx check --watch``: check, then check again whenever a file changes.

The files watched are the ones given and the partners their programs link
(found as ``glslx check`` finds them), and the configuration files that
apply to them.  Changes are seen by polling each file's modification time
and size every :data:`POLL_S` seconds (no dependency); a burst of writes
(an editor's save) is waited out before checking.  Ctrl-C stops it (exit 0).
"""

from __future__ import annotations

import os
import sys
import time

POLL_S = 0.25


def _stamp(path: str):
    try:
        status = os.stat(path)
    except OSError:
        return None
    return status.st_mtime_ns, status.st_size


def watched_paths(args, make_settings) -> list[str]:
    """The given files, their programs' partners on disk and their configuration
    files; ``make_settings(args)`` gives the check's configuration lookup."""
    from .link.grouping import group_files
    from .stages import stage_from_filename

    files = [(path, (args.stage or [None])[0] or stage_from_filename(path)) for path in args.files]
    paths = list(args.files)
    settings = make_settings(args)
    try:
        config_for = None if args.isolated else settings.config_for
        for group in group_files([(p, s) for p, s in files if s], one_program=args.program, config_for=config_for):
            paths += [path for path, _ in group.partners]
    except Exception:  # a usage error is reported by the check itself
        pass
    for path in args.files:
        try:
            config = settings.config_for(path)
        except Exception:
            continue
        if getattr(config, "path", None):
            paths.append(str(config.path))
    return list(dict.fromkeys(paths))


def watch(args, run_check, make_settings, *, poll: float = POLL_S, out=None) -> int:
    from .usage import EXIT_CLEAN, EXIT_USAGE, UsageError

    err = sys.stderr
    if "-" in (args.files or []):
        print("glslx: error: --watch cannot read standard input; name the files", file=err)
        return EXIT_USAGE
    if args.diff:
        print("glslx: error: --watch and --diff do not go together", file=err)
        return EXIT_USAGE
    try:
        while True:
            try:
                run_check(args, out)
            except UsageError as error:
                print(f"glslx: error: {error}", file=err)
            paths = watched_paths(args, make_settings)
            stamps = {path: _stamp(path) for path in paths}
            print(f"[{time.strftime('%H:%M:%S')}] watching {len(paths)} file{'s' if len(paths) != 1 else ''} "
                  f"for changes (Ctrl-C to stop)", file=err, flush=True)
            while True:
                time.sleep(poll)
                now = {path: _stamp(path) for path in paths}
                if now != stamps:
                    time.sleep(poll)  # let a save finish
                    break
            print(f"[{time.strftime('%H:%M:%S')}] change detected; checking again", file=err, flush=True)
    except KeyboardInterrupt:
        return EXIT_CLEAN
