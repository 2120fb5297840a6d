"""The program model: sources to a linked :class:`Program`, once.

GLSL 1.10 §2.1 (and ES 1.00 §2.1): "A shader is a unit of source code in
one stage; a program is a set of shaders that are compiled and linked
together."  Desktop GLSL 1.x lets several shaders of one stage link into one
executable (GLSL 1.10 §2.1: "multiple shaders of the same type ... linked
together"), so a :class:`Program` holds any number of shaders per stage.

This is the one module that runs the front end (:mod:`glslx.frontend`:
preprocess, parse, analyse) for a consumer.  :meth:`Program.from_sources`
reads every source of a program, reads the shaders without ``#version``
as GLSL ES 1.00 when another shader of the program was detected as ES
(:func:`glslx.frontend.align_program_dialect`), and links the result on
first use (:attr:`Program.link_diagnostics`).  Check and its rules,
translate, the interpreter, the GL back end, shader_test, verify, bench,
the API and the language server take a :class:`Program` (or, for a file
checked on its own before its program is known, a shader read by
:func:`read_shader_bytes`) and never run the front end themselves.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping

from .frontend import FrontEnd, align_program_dialect, front_end_bytes, run_front_end
from .records import field, record
from .source import SourceFile
from .version import Version

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

STAGE_ORDER = ("vertex", "geometry", "fragment")

__all__ = ["Program", "STAGE_ORDER", "read_shader", "read_shader_bytes"]


def read_shader(source: SourceFile | str, stage: str | None = None, *, path: str = "<string>", options=None,
                semantic: bool = True, later_builtins: Version | None = None) -> FrontEnd:
    """One shader through the front end (preprocess, parse and, unless
    ``semantic`` is false, analyse): ``source`` is a
    :class:`~glslx.source.SourceFile` or the text of one named ``path``;
    ``options`` its :class:`~glslx.source_options.SourceOptions`.  Never
    raises on bad input."""
    if isinstance(source, str):
        source = SourceFile(path, source)
    return run_front_end(source, stage, semantic=semantic, later_builtins=later_builtins, options=options)


def read_shader_bytes(path: str, data: bytes, stage: str | None = None, options=None) -> FrontEnd:
    """One shader file's bytes through the front end, the input bounds
    checked first (X002, X003: see :mod:`glslx.frontend`)."""
    return front_end_bytes(path, data, stage, options)


def _options_of(options) -> Callable[[str], object]:
    """``options`` (None, one SourceOptions, or a callable path -> options) as a callable."""
    return options if callable(options) else (lambda _path: options)


def _items(sources, stages) -> list[tuple[str, str | bytes, str | None]]:
    """``(name, text or bytes, stage)`` of ``sources``: a mapping name ->
    text, or an iterable of ``(name, text[, stage])`` or of
    :class:`~glslx.source.SourceFile`; ``stages`` (a mapping name -> stage,
    or a sequence in the order of ``sources``) names stages not given;
    otherwise the stage comes from the file name."""
    from .stages import stage_from_filename

    items = []
    entries = sources.items() if isinstance(sources, Mapping) else sources
    for index, entry in enumerate(entries):
        if isinstance(entry, SourceFile):
            name, text, given = entry.path, entry, None
        else:
            name, text, *rest = entry
            given = rest[0] if rest else None
        if not given and stages is not None:
            given = stages.get(name) if isinstance(stages, Mapping) else stages[index]
        items.append((name, text, given or stage_from_filename(name)))
    return items


@record(eq=False)
class Program:
    """The shaders of one program (front-end results), in the order given,
    and what linking them found.  Build one with :meth:`from_sources` (or,
    from shaders already read, :meth:`from_shaders`)."""

    shaders: list[FrontEnd] = field(default_factory=list)
    name: Optional[str] = None
    #: how the sources were read: one SourceOptions, a callable name -> options, or None
    options: object = field(default=None, repr=False)
    #: the link diagnostics, once :attr:`link_diagnostics` ran the linker
    linked: Optional[list] = field(default=None, repr=False)
    #: the geometry stage's primitive types and vertex count, which
    #: GL_EXT_geometry_shader4 takes from the API
    #: (:class:`~glslx.geometry_layout.GeometryLayout`); None: not given
    geometry_layout: object = field(default=None, repr=False)

    # -- building -------------------------------------------------------
    @classmethod
    def from_sources(cls, sources, stages=None, options=None, *, name: str | None = None,
                     later_builtins: Version | None = None, semantic: bool = True,
                     align: bool = True, stage_defines: Mapping[str, tuple] | None = None) -> "Program":
        """Preprocess, parse and analyse every source of a program, once.

        ``sources``: a mapping name -> text, or ``(name, text[, stage])``
        tuples (text may be bytes: the input bounds are checked then), or
        :class:`~glslx.source.SourceFile` objects; ``stages``: see
        :func:`_items`; ``options``: one
        :class:`~glslx.source_options.SourceOptions` or a callable name ->
        options; ``later_builtins``: see :func:`glslx.semantic.analyze`;
        ``align``: read shaders without ``#version`` as ES 1.00 when another
        shader of the program is ES (note P080); ``stage_defines``: stage ->
        ``(name, value)`` macros added to that stage's shaders (a one-file
        program, :mod:`glslx.conventions`, read once per stage build)."""
        given_options_of = _options_of(options)
        options_of = given_options_of
        if stage_defines:
            from .source_options import SourceOptions

            def options_of(path, stage=None):
                base = given_options_of(path)
                if stage not in stage_defines:
                    return base
                return (base or SourceOptions()).merged(SourceOptions(defines=tuple(stage_defines[stage])))
        shaders = []
        for path, text, stage in _items(sources, stages):
            options_here = options_of(path, stage) if stage_defines else options_of(path)
            if isinstance(text, bytes):
                shaders.append(front_end_bytes(path, text, stage, options_here))
            else:
                source = text if isinstance(text, SourceFile) else SourceFile(path, text)
                shaders.append(run_front_end(source, stage, semantic=semantic, later_builtins=later_builtins,
                                             options=options_here))
        if align and semantic:
            if stage_defines:
                def shader_options(front):
                    return options_of(front.source.path, front.stage)
            else:
                def shader_options(front):
                    return options_of(front.source.path)
            shaders = align_program_dialect(shaders, shader_options, later_builtins=later_builtins)
        return cls(shaders, name=name, options=options)

    @classmethod
    def from_shaders(cls, shaders: Iterable[FrontEnd], *, name: str | None = None, options=None,
                     align: bool = True) -> "Program":
        """A program of shaders read already (each file of ``glslx check``
        is read once, then grouped into programs), the dialect aligned as
        :meth:`from_sources` aligns it; the shaders read again for that are
        the program's, the others are the ones given."""
        shaders = list(shaders)
        if align:
            options_of = _options_of(options)
            shaders = align_program_dialect(shaders, lambda front: options_of(front.source.path))
        return cls(shaders, name=name, options=options)

    # -- what it holds -------------------------------------------------
    @property
    def sources(self) -> list[SourceFile]:
        """The source files of the shaders, in order (for rendering diagnostics)."""
        return [s.source for s in self.shaders]

    @property
    def link_diagnostics(self) -> list:
        """What the linker (:func:`glslx.link.link`) found; linked once, on first use."""
        if self.linked is None:
            from .link import link

            self.linked = link(self)
        return self.linked

    @property
    def diagnostics(self) -> list:
        """Every shader's diagnostics, in order, then the link diagnostics."""
        return [d for s in self.shaders for d in s.diagnostics] + self.link_diagnostics

    @property
    def has_errors(self) -> bool:
        return any(s.has_errors for s in self.shaders)

    @property
    def version(self) -> Optional[Version]:
        """The highest version among the shaders (None if none has one)."""
        versions = [s.version for s in self.shaders if s.version is not None]
        return max(versions) if versions else None

    @property
    def is_es(self) -> bool:
        version = self.version
        return bool(version and version.is_es)

    @property
    def is_analysed(self) -> bool:
        """Every shader has a semantic analysis (none stopped at an error)."""
        return bool(self.shaders) and all(s.analysis is not None for s in self.shaders)

    @property
    def stages(self) -> list[str]:
        present = {s.stage or "fragment" for s in self.shaders}
        return [stage for stage in STAGE_ORDER if stage in present] + sorted(present - set(STAGE_ORDER))

    def shaders_of(self, stage: str) -> list[FrontEnd]:
        """The analysed shaders of ``stage``."""
        return [s for s in self.shaders if (s.stage or "fragment") == stage and s.analysis is not None]

    def all_shaders_of(self, stage: str) -> list[FrontEnd]:
        """Every shader of ``stage``, analysed or not."""
        return [s for s in self.shaders if (s.stage or "fragment") == stage]

    def has_stage(self, stage: str) -> bool:
        return bool(self.shaders_of(stage))

    def units(self, stage: str) -> list:
        """The translation units of ``stage``'s shaders."""
        return [s.unit for s in self.all_shaders_of(stage)]

    def analyses(self, stage: str) -> list:
        """The analyses of ``stage``'s analysed shaders."""
        return [s.analysis for s in self.shaders_of(stage)]

    def first_error(self):
        """The first error of a shader, then of the link (None when it compiles and links)."""
        return next((d for d in self.diagnostics if d.is_error), None)
