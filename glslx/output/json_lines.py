"""``json-lines``: one JSON object per line, the same objects as ``json``."""

from __future__ import annotations

import json

from ..diagnostics import Diagnostic
from .base import OutputContext, record


def render(diagnostics: list[Diagnostic], context: OutputContext) -> str:
    return "".join(json.dumps(record(d, context), ensure_ascii=False) + "\n" for d in diagnostics)
