"""Output formats for ``glslx check``: one module per format.

=============  ==============================================================
format         module
=============  ==============================================================
full           :mod:`glslx.output.full` (snippets and carets)
concise        :mod:`glslx.output.concise` (one line each)
json           :mod:`glslx.output.json` (one array)
json-lines     :mod:`glslx.output.json_lines` (one object per line)
sarif          :mod:`glslx.output.sarif` (SARIF 2.1.0, GitHub code scanning)
github         :mod:`glslx.output.github` (GitHub Actions annotations)
=============  ==============================================================

Each module has ``render(diagnostics, context) -> str``.  Also here:
``--statistics`` and writing the report to a file atomically.
"""

from __future__ import annotations

import importlib
from collections import Counter

from ..diagnostics import Diagnostic
from .base import OutputContext
from .color import use_color

FORMATS = {
    "full": "full",
    "concise": "concise",
    "json": "json",
    "json-lines": "json_lines",
    "sarif": "sarif",
    "github": "github",
}

__all__ = ["FORMATS", "OutputContext", "render", "statistics", "use_color", "write_atomically"]


def render(output_format: str, diagnostics: list[Diagnostic], context: OutputContext) -> str:
    """The whole report in ``output_format``."""
    from ..diagnostics import relocate

    module = importlib.import_module(f"{__name__}.{FORMATS[output_format]}")
    return module.render([relocate(d) for d in diagnostics], context)


def statistics(output_format: str, diagnostics: list[Diagnostic], context: OutputContext) -> str:
    """Count per code, most frequent first: a table, or JSON for the JSON formats."""
    counts = Counter(d.code for d in diagnostics)
    rows = sorted(counts.items(), key=lambda item: (-item[1], item[0]))
    if output_format in ("json", "json-lines", "sarif"):
        data = [{"code": code, "name": context.name_of(code), "count": count} for code, count in rows]
        import json

        return json.dumps(data, indent=2) + "\n"
    if not rows:
        return ""
    width = max(len(str(count)) for _, count in rows)
    return "".join(f"{count:>{width}}  {code}  {context.name_of(code) or ''}".rstrip() + "\n" for code, count in rows)


def write_atomically(path: str, text: str) -> list[str]:
    """Write ``text`` to ``path`` through a temporary file in the same
    directory and a rename, so readers never see half a report; the mode of
    an existing file is kept, a new one honours the umask
    (:func:`glslx.fileio.write_files`).  Returns notes to print."""
    from ..fileio import write_files

    return write_files([(path, text)])
