"""ANSI colours for the text formats: only severity words and codes are coloured."""

from __future__ import annotations

import os

from ..diagnostics import Severity

_RESET = "\x1b[0m"
_SEVERITY = {Severity.ERROR: "\x1b[1;31m", Severity.WARNING: "\x1b[1;33m", Severity.NOTE: "\x1b[1;36m"}
_CODE = "\x1b[1m"


def use_color(choice: str, stream=None, environ=None) -> bool:
    """Resolve ``--color auto|always|never``.

    ``always`` and ``never`` win over the environment.  With ``auto``:
    a non-empty ``NO_COLOR`` turns colour off, then a non-empty
    ``FORCE_COLOR`` (other than ``0``) turns it on, else colour is used when
    ``stream`` is a terminal and ``TERM`` is not ``dumb``.
    """
    environ = os.environ if environ is None else environ
    if choice == "always":
        return True
    if choice == "never":
        return False
    if environ.get("NO_COLOR"):
        return False
    force = environ.get("FORCE_COLOR")
    if force and force != "0":
        return True
    if environ.get("TERM") == "dumb":
        return False
    isatty = getattr(stream, "isatty", None)
    try:
        return bool(isatty and isatty())
    except ValueError:  # a closed stream
        return False


def severity(text: str, level: Severity) -> str:
    return f"{_SEVERITY[level]}{text}{_RESET}"


def code(text: str) -> str:
    return f"{_CODE}{text}{_RESET}"
