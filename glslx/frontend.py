"""The front end: bytes to preprocessed text to AST, with all diagnostics.

Input bounds (hostile input gets a diagnostic, not a traceback):

* a file larger than :data:`MAX_SOURCE_BYTES` (4 MiB) is rejected with X002
  before anything else runs; real shaders are far smaller;
* a file containing a NUL byte is treated as binary data and rejected with
  X003 (GLSL's character set has no NUL);
* the preprocessor and the parser bound macro expansion, nesting depth and
  token counts themselves (see their ``Limits``).
"""

from __future__ import annotations

from .records import field, record

from .diagnostics import Diagnostic, DiagnosticSink
from .source import SourceFile, Span
from .syntax.preprocess import preprocess
from .syntax.preprocessed import Preprocessed

MAX_SOURCE_BYTES = 4 * 1024 * 1024


@record(eq=False)
class FrontEnd:
    """What the front end made of one shader."""

    source: SourceFile
    stage: str | None
    preprocessed: Preprocessed | None = None
    unit: object | None = None  # glslx.ast.nodes.TranslationUnit
    analysis: object | None = None  # glslx.semantic.Analysis, when the syntax is sound
    diagnostics: list[Diagnostic] = field(default_factory=list)

    @property
    def has_errors(self) -> bool:
        return any(d.is_error for d in self.diagnostics)

    @property
    def version(self):
        return self.preprocessed.version if self.preprocessed else None


def source_from_bytes(path: str, data: bytes) -> tuple[SourceFile, list[Diagnostic]]:
    """Decode ``data``; the diagnostics say why it cannot be processed (empty: it can)."""
    if len(data) > MAX_SOURCE_BYTES:
        source = SourceFile(path, "")
        sink = DiagnosticSink(source)
        sink.error(
            "X002", Span(0, 0),
            f"file is {len(data):,} bytes; the limit is {MAX_SOURCE_BYTES:,}",
            help="split the shader, or check that this is really GLSL source",
        )
        return source, sink.items
    source = SourceFile.from_bytes(path, data)
    sink = DiagnosticSink(source)
    nul = data.find(b"\0")
    if nul != -1:
        offset = len(data[:nul].decode("utf-8", errors="surrogateescape"))
        sink.error(
            "X003", Span(offset, offset + 1),
            "file contains a NUL byte; it looks like binary data, not GLSL source",
            help="check the file name; GLSL sources are text",
        )
    return source, sink.items


def run_front_end(source: SourceFile, stage: str | None = None, *, semantic: bool = True,
                  later_builtins=None) -> FrontEnd:
    """Preprocess, parse and (unless ``semantic`` is false) analyse ``source``.

    The semantic checker runs only on a syntactically sound unit: on a
    recovered, partial tree it would report errors that are not there.
    ``later_builtins`` (a :class:`~glslx.version.Version`) is passed to the
    semantic checker: see :func:`glslx.semantic.analyze`.  Never raises on
    bad input.
    """
    from .syntax.parser import parse

    result = FrontEnd(source, stage)
    pp = preprocess(source, stage=stage)
    result.preprocessed = pp
    result.diagnostics.extend(pp.diagnostics)
    parsed = parse(pp)
    result.unit = parsed.unit
    result.diagnostics.extend(parsed.diagnostics)
    if semantic and parsed.unit is not None and not result.has_errors:
        from .semantic import analyze

        analysis = analyze(parsed.unit, stage or "fragment", pp.version, source, extensions=pp.extensions,
                           later_builtins=later_builtins)
        result.analysis = analysis
        result.diagnostics.extend(analysis.diagnostics)
    return result


def front_end_bytes(path: str, data: bytes, stage: str | None = None) -> FrontEnd:
    source, problems = source_from_bytes(path, data)
    if problems:
        return FrontEnd(source, stage, diagnostics=problems)
    return run_front_end(source, stage)
