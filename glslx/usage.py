"""Exit statuses and the usage error, shared by every subcommand (ruff's
convention: 0 clean, 1 findings, 2 a usage or I/O error).

A module of its own so that the subcommands' helpers (``--fix``, ``--watch``,
the source options) raise and return them without importing the command
line they are part of.
"""

from __future__ import annotations

EXIT_CLEAN, EXIT_FINDINGS, EXIT_USAGE = 0, 1, 2


class UsageError(Exception):
    """A problem with the command line, the configuration or the files named (exit 2)."""
