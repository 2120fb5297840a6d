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

import re

from .collector import paused_collector
from .diagnostics import Diagnostic, DiagnosticSink, Severity
from .records import field, record
from .source import SourceFile, Span
from .syntax.pp_extensions import is_es_only
from .syntax.preprocess import preprocess
from .syntax.preprocessed import Preprocessed
from .version import ESSL_100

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


#: The collector paused over the front end (:mod:`glslx.collector`).
collection_paused = paused_collector


def run_front_end(source: SourceFile, stage: str | None = None, *, semantic: bool = True,
                  later_builtins=None, options=None) -> FrontEnd:
    """Preprocess, parse and (unless ``semantic`` is false) analyse ``source``.

    The semantic checker runs only on a syntactically sound unit: on a
    recovered, partial tree it would report errors that are not there.
    ``later_builtins`` (a :class:`~glslx.version.Version`) is passed to the
    semantic checker: see :func:`glslx.semantic.analyze`.  ``options`` (a
    :class:`~glslx.source_options.SourceOptions`) picks the dialect of a
    file without ``#version``, predefines macros, and gives the include
    directories and preludes.  Spans inside included files and preludes
    lie in ``source.regions``; :func:`glslx.diagnostics.relocate` (which
    the renderers and reports apply) names those files.  Never raises on
    bad input.  Runs with the cyclic collector paused (:mod:`glslx.collector`).
    """
    with paused_collector():
        return _run_front_end(source, stage, semantic, later_builtins, options)


def _run_front_end(source: SourceFile, stage: str | None, semantic: bool, later_builtins, options) -> FrontEnd:
    from .syntax.parser import parse

    result = FrontEnd(source, stage)
    pp = preprocess_with(source, stage, options)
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


_PRECISION = re.compile(r"\b(?:precision|highp|mediump|lowp)\b")


def preprocess_with(source: SourceFile, stage: str | None, options=None) -> Preprocessed:
    """Preprocess ``source`` under ``options``, detecting ES 1.00 in a file
    without ``#version`` when no default version is given (see
    :mod:`glslx.source_options`: the detection and note P080)."""
    if options is None:
        pp = preprocess(source, stage=stage)
        kwargs: dict = {}
    else:
        kwargs = dict(defines=dict(options.defines), include_dirs=options.include_dirs,
                      preludes=options.preludes)
        if options.default_version is not None:
            return preprocess(source, stage=stage, default_version=options.default_version, **kwargs)
        pp = preprocess(source, stage=stage, **kwargs)
    if pp.version_span is not None:
        return pp
    evidence = _es_evidence(pp)
    if evidence is None:
        return pp
    where, message = evidence
    pp = preprocess(source, stage=stage, default_version=ESSL_100, **kwargs)
    pp.diagnostics.append(Diagnostic(
        "P080", Severity.NOTE, message, where, source,
        help="write `#version 100` first (or pass --default-version 100, `default-version` in the "
             "configuration) to make it explicit; --default-version 110 reads it as desktop GLSL"))
    return pp


def _es_evidence(pp: Preprocessed) -> "tuple[Span, str] | None":
    """What in a file without ``#version``, preprocessed as desktop GLSL
    1.10, shows it is written for GLSL ES 1.00 (GLSL ES 1.00 §3.4: "Shaders
    that do not include a #version directive will be treated as targeting
    version 1.00"): the span and the words of note P080, or None.

    The evidence, first found first: a ``precision`` statement or precision
    qualifier in the active text (desktop GLSL 1.10 has none); else an
    ``#extension`` that enables (``require``, ``enable``, ``warn``) an
    extension glslx knows only for GLSL ES, such as
    GL_OES_standard_derivatives, whose specification is written against
    "The OpenGL ES Shading Language": the WebGL header
    ``#ifdef GL_ES / precision mediump float; / #endif`` hides its
    precision line from a desktop reading, while its ``#extension`` line
    is active in both."""
    match = _PRECISION.search(pp.text)
    if match is not None:
        where = pp.span(match.start(), match.end())
        return (Span(where.start, where.end),
                f"no #version, and `{match.group()}` is a GLSL ES precision qualifier: read as GLSL ES 1.00")
    for directive in pp.extensions:
        if directive.behavior != "disable" and is_es_only(directive.name):
            where = directive.span
            at = pp.source.text.find(directive.name, where.start, where.end)
            if at >= 0:
                where = Span(at, at + len(directive.name))
            return (Span(where.start, where.end),
                    f"no #version, and `{directive.name}` is a GLSL ES extension: read as GLSL ES 1.00")
    return None


def front_end_bytes(path: str, data: bytes, stage: str | None = None, options=None) -> FrontEnd:
    source, problems = source_from_bytes(path, data)
    if problems:
        return FrontEnd(source, stage, diagnostics=problems)
    return run_front_end(source, stage, options=options)


def align_program_dialect(fronts: list[FrontEnd], options_of=lambda front: None, *,
                          later_builtins=None) -> list[FrontEnd]:
    """The shaders of one program, with those that have no ``#version``
    read as GLSL ES 1.00 when another shader of the program was detected
    as ES (note P080): a WebGL vertex shader often has no precision
    statement of its own, while its fragment shader must have one.  A shader
    whose options name a default version is left as it is.  ``options_of``
    gives each shader's :class:`~glslx.source_options.SourceOptions`;
    ``later_builtins``: the shaders read again are analysed with it (see
    :func:`run_front_end`)."""
    detected = next((f for f in fronts if any(d.code == "P080" for d in f.diagnostics)), None)
    if detected is None:
        return fronts
    out = []
    for front in fronts:
        options = options_of(front)
        pp = front.preprocessed
        if (pp is None or pp.version_span is not None or pp.version.is_es
                or (options is not None and options.default_version is not None)):
            out.append(front)
            continue
        from .source_options import SourceOptions

        base = options or SourceOptions()
        again = run_front_end(front.source, front.stage, later_builtins=later_builtins,
                              options=SourceOptions(ESSL_100, base.defines, base.include_dirs, base.preludes))
        again.diagnostics.append(Diagnostic(
            "P080", Severity.NOTE,
            f"no #version: read as GLSL ES 1.00, as {detected.source.path} of the same program is",
            Span(0, 0), front.source,
            help="write `#version 100` first (or pass --default-version 100) to make it explicit"))
        out.append(again)
    return out
