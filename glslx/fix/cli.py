"""``glslx check --fix``, ``--unsafe-fixes``, ``--fix-only`` and ``--diff`` (ruff's options).

* ``--fix`` applies the safe fixes, writes the files and reports what remains
  (a full check of the fixed files: errors are never hidden);
* ``--unsafe-fixes`` adds the unsafe fixes;
* ``--fix-only`` applies them and prints only how many were applied (exit 0
  unless a file cannot be written);
* ``--diff`` prints the changes as a unified diff and writes nothing (exit 1
  when there is something to fix).

Standard input (``-``) is never written back: the fixed text goes to standard
output and the report to standard error.
"""

from __future__ import annotations

import sys

from ..diagnostics import Applicability
from .engine import FixOutcome, encode, fix_inputs, unified_diff, write_keeping_mode


def _plural(n: int, word: str) -> str:
    return f"{n} {word}{'' if n == 1 else 's'}"


def _codes(counter) -> str:
    return ", ".join(f"{code} x{n}" if n > 1 else code for code, n in sorted(counter.items()))


def apply_and_write(args, inputs, check, out):
    """Run the passes and write (or show) the result.  Returns the outcome,
    an exit status when nothing more is to be printed (else None), and the
    stream the remaining report goes to."""
    from ..usage import EXIT_CLEAN, EXIT_FINDINGS, UsageError

    outcome = fix_inputs(inputs, check, unsafe=args.unsafe_fixes)
    err = sys.stderr
    for path, codes in outcome.reverted.items():
        print(f"glslx: warning: the fixes ({', '.join(sorted(set(codes)))}) of one pass were not applied to {path}: "
              f"they would give it errors; please report this", file=err)
    if not outcome.converged:
        print("glslx: warning: the fixes did not settle after the pass limit; what remains is reported", file=err)
    stdin_path = _stdin_path(args, inputs)
    if args.diff:
        for path in outcome.changed:
            out.write(unified_diff(path, outcome.originals[path], outcome.texts[path]))
        out.flush()
        if not args.no_summary:
            print(f"Would fix {_plural(outcome.fixed_total, 'finding')}"
                  f"{f' ({_codes(outcome.fixed)})' if outcome.fixed else ''}", file=err)
        return outcome, EXIT_FINDINGS if outcome.changed else EXIT_CLEAN, out
    for path in outcome.changed:
        if path == stdin_path:
            continue
        try:
            write_keeping_mode(path, encode(outcome.texts[path]))
        except OSError as error:
            raise UsageError(f"cannot write {path}: {error.strerror or error}") from None
    report_out = out
    if stdin_path is not None:
        sys.stdout.buffer.write(encode(outcome.texts[stdin_path]))
        sys.stdout.flush()
        report_out = err
    if args.fix_only:
        if not args.no_summary:
            print(f"Fixed {_plural(outcome.fixed_total, 'finding')}"
                  f"{f' ({_codes(outcome.fixed)})' if outcome.fixed else ''}", file=err)
        return outcome, EXIT_CLEAN, report_out
    return outcome, None, report_out


def _stdin_path(args, inputs) -> str | None:
    names = args.files or []
    if "-" not in names:
        return None
    return inputs[names.index("-")][0]


def fixable_summary(diagnostics, unsafe: bool) -> str:
    """``" (5 fixable with --fix)"`` after a check without ``--fix``."""
    from .apply import applicable

    n = sum(1 for d in diagnostics if applicable(d.fix, unsafe=unsafe))
    if not n:
        return ""
    option = "--fix --unsafe-fixes" if unsafe and any(
        d.fix is not None and d.fix.applicability is Applicability.UNSAFE for d in diagnostics) else "--fix"
    return f" ({n} fixable with {option})"


def fixed_summary(outcome: FixOutcome, remaining, unsafe: bool) -> str:
    """``" (3 fixed, 2 remaining)"`` and the unsafe fixes left for ``--unsafe-fixes``."""
    text = f" ({outcome.fixed_total} fixed, {len(remaining)} remaining)"
    hidden = sum(1 for d in remaining if d.fix is not None and d.fix.applicability is Applicability.UNSAFE)
    if hidden and not unsafe:
        text += f"; {_plural(hidden, 'more fix')} with --unsafe-fixes".replace("more fixs", "more fixes")
    return text
