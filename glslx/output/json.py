"""``json``: one array of diagnostic objects (see :func:`glslx.output.base.record`).

Keys: ``code name severity message path start end labels help fix``;
``start``/``end`` are ``{line, column, offset}``, physical and 1-based, the
end exclusive.
"""

from __future__ import annotations

import json

from ..diagnostics import Diagnostic
from .base import OutputContext, record


def render(diagnostics: list[Diagnostic], context: OutputContext) -> str:
    return json.dumps([record(d, context) for d in diagnostics], indent=2, ensure_ascii=False) + "\n"
