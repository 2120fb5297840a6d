"""Translate legacy GLSL programs (1.10, 1.20, ES 1.00) to modern GLSL.

>>> t = translate({"a.frag": "void main() { gl_FragColor = vec4(1.0); }"}, "330 core")
>>> print(t.sources["a.frag"])
#version 330 core
layout(location = 0) out vec4 glx_FragColor;
<BLANKLINE>
void main() { glx_FragColor = vec4(1.0); }
>>> sorted(t.sources)
['a.frag', 'a.vert']

The translation of a program is one unit: the stages are translated
together so their interfaces stay matched, a missing vertex or fragment
stage is generated (:mod:`glslx.translate.synthesize`), and the shaders of
one stage can be merged into one source (:mod:`glslx.translate.merge`).  Every rewrite is a
set of text edits on the original source (:mod:`glslx.translate.edits`), so
comments, layout and preprocessor directives survive.  Before it is
returned, the translation is compiled and linked by glslx itself in the
target version (:mod:`glslx.translate.selfcheck`); what fails is an M014
or M015 error and ``ok`` is false.
"""

from __future__ import annotations

from typing import Iterable, Mapping, Union

from ..diagnostics import Diagnostic, Severity
from ..source import SourceFile, Span
from ..stages import stem_of
from .context import ProgramContext, StageContext
from .edits import OverlappingEdits
from .selfcheck import already_modern, self_check
from .target import TARGET_NAMES, Target
from .translation import Translation
from .translation import line_ends_like as _line_ends_like
from .translation import source_items as _items

__all__ = ["translate", "Translation", "Target", "TARGET_NAMES"]

SourceList = Union[Mapping[str, str], Iterable[tuple]]


def translate(sources: SourceList, target: Union[str, Target] = "330 core", *, clamp_colors: bool = True,
              synthesize: bool = True, format: bool = False, pipeline=None, merge_stages: bool | None = None,
              textures_1d_as_2d: bool = False, options=None, configurations=None, geometry_layout=None,
              _contexts: list | None = None, _locations: dict | None = None) -> Translation:
    """Translate a program: ``sources`` is a dict name -> text or a list of
    ``(name, text[, stage])``; the stage comes from the name when not given.

    ``merge_stages``: merge the shaders of a stage into one translated
    source (:mod:`glslx.translate.merge`); ``None`` (the default) merges for
    ES targets, which link one shader per stage.  ``textures_1d_as_2d``:
    rewrite 1D samplers and lookups as 2D textures of height 1
    (:mod:`glslx.translate.rewrite.textures_1d`); always on for targets
    without 1D textures.  ``options``: a
    :class:`~glslx.source_options.SourceOptions` for every source, or a
    callable name -> options (dialect, macros, include directories,
    preludes).  ``configurations``: translate under each of these
    :class:`~glslx.variants.Variant` macro sets and merge the translations
    on the original text (:mod:`glslx.translate.configurations`); ``"all"``
    derives them from the sources' conditionals, ``"auto"`` does so when
    the sources test macros they never define."""
    if configurations is not None:
        from .configurations import translate_configurations

        return translate_configurations(
            sources, target, configurations, translate_one=translate, options=options, format=format,
            keywords=dict(clamp_colors=clamp_colors, synthesize=synthesize, pipeline=pipeline,
                          merge_stages=merge_stages, textures_1d_as_2d=textures_1d_as_2d,
                          geometry_layout=geometry_layout))
    from ..program import Program, read_shader
    from . import finalise
    from . import manifest as manifest_module
    from .merge import merge_items
    from .pipeline import PIPELINE
    from .synthesize import fragment_for, vertex_for

    tgt = Target.named(target) if isinstance(target, str) else target
    program = ProgramContext(tgt, clamp_colors=clamp_colors,
                             textures_1d_as_2d=textures_1d_as_2d or not tgt.HAS_TEXTURE_1D,
                             geometry_layout=geometry_layout)
    if _locations:  # locations a caller fixes in advance (the configurations' shared attribute locations)
        program.plan.locations = dict(_locations)
    merge = tgt.ONE_SHADER_PER_STAGE if merge_stages is None else merge_stages
    items = _items(sources)
    options_of = options if callable(options) else (lambda name: options)

    def front_end(source, stage, **kw):
        return read_shader(source, stage, options=options_of(source.path), **kw)
    merges = []
    if merge:
        items, merges = merge_items(items, front_end, program.diagnostics)
        program.merged = [m.manifest_entry() for m in merges]
        for entry in (entry for m in merges for entry in m.renamed):
            program.renamed.append(entry)
            # a stage that renames the same name later takes the same new name
            program.plan.fresh["glx_" + entry.old] = entry.new
    # the target's built-ins as the translator reads them (see glslx.semantic.analyze)
    staged = [(name, text, stage) for name, text, stage in items if stage is not None]
    fronts = dict(zip([name for name, _, _ in staged],
                      Program.from_sources(staged, options=options_of, later_builtins=tgt.version).shaders))
    for name, text, stage in items:
        if stage is None:
            program.diagnostics.append(Diagnostic("M007", Severity.ERROR, f"cannot tell the stage of {name!r}",
                                                  Span(0, 0), SourceFile(name, text)))
            continue
        front = fronts[name]
        program.diagnostics.extend(d for d in front.diagnostics if d.code == "E157")
        note = already_modern(name, front.version, front.source)
        if note is not None:
            program.diagnostics.append(note)
        if front.has_errors or front.analysis is None:
            program.diagnostics.extend(d for d in front.diagnostics if d.is_error)
            program.diagnostics.append(Diagnostic("M001", Severity.ERROR, f"{name} does not compile; not translated",
                                                  Span(0, 0), front.source))
            continue
        if stage == "geometry" and not tgt.HAS_GEOMETRY_STAGE:
            # GLSL ES 3.00 has vertex and fragment stages only (geometry
            # shaders come with ES 3.20).
            program.diagnostics.append(Diagnostic(
                "M065", Severity.ERROR, f"{tgt.name} has no geometry stage; {name} cannot be translated",
                Span(0, 0), front.source, help="translate the program to 330 core or later"))
            continue
        if stage not in ("vertex", "fragment", "geometry"):
            program.diagnostics.append(Diagnostic("M007", Severity.ERROR, f"{stage} shaders are not translated",
                                                  Span(0, 0), front.source))
            continue
        program.stages.append(StageContext(name, stage, text, front, program))
    program.diagnostics.extend(_without_main(program))
    if tgt.ONE_SHADER_PER_STAGE and not merge:
        for kind in ("vertex", "fragment"):
            extra = program.of(kind)[1:]
            for stage in extra:
                program.diagnostics.append(Diagnostic(
                    "M011", Severity.ERROR, f"{tgt.name} links one {kind} shader per program; "
                    f"{stage.name} is a second one", Span(0, 0), stage.source,
                    help="merge the shaders of this stage into one source (merge_stages, --merge)"))
    if any(d.is_error for d in program.diagnostics):
        return Translation({}, {}, _remapped(program.diagnostics, merges))
    generated = []
    if synthesize and program.stages:
        kinds = {s.stage for s in program.stages}
        stem = stem_of(program.stages[0].name)
        if "geometry" in kinds:
            pass  # a geometry stage's neighbours are not generated
        elif "vertex" not in kinds:
            text = vertex_for([s.front for s in program.of("fragment")])
            generated.append(_add_generated(program, stem + ".vert", text, "vertex"))
        elif "fragment" not in kinds:
            text = fragment_for([s.front for s in program.of("vertex")])
            generated.append(_add_generated(program, stem + ".frag", text, "fragment"))
    out: dict[str, str] = {}
    for stage in program.stages:
        for rewrite in pipeline if pipeline is not None else PIPELINE:
            rewrite(stage, program)
    for stage in program.stages:
        try:
            out[stage.name] = finalise.finish(stage)
        except OverlappingEdits as error:
            program.diagnostics.append(Diagnostic("M006", Severity.ERROR, f"internal: {error}", error.second.span,
                                                  stage.source))
            out[stage.name] = stage.text
    from .preludes import manifest_entries, translate_preludes

    preludes = translate_preludes(program)
    manifest = manifest_module.build(program)
    if preludes:
        manifest["preludes"] = manifest_entries(program, preludes)
    if _contexts is not None:  # one configuration of several: merged and checked by the caller
        _contexts.append(program)
        return Translation(out, manifest, _remapped(program.diagnostics, merges), generated,
                           {m.name: list(m.inputs) for m in merges}, preludes)
    if format:
        out = {name: _formatted(name, text, stage.stage)
               for (name, text), stage in zip(out.items(), program.stages)}
    out = {name: _line_ends_like(stage.text, text) for (name, text), stage in zip(out.items(), program.stages)}
    if not any(d.is_error for d in program.diagnostics):
        # read as the engine hands it over: after the translated preludes
        program.diagnostics.extend(self_check(
            [(name, text, stage.stage) for (name, text), stage in zip(out.items(), program.stages)], tgt,
            (lambda name: (options_of(name) or _plain()).with_preludes(preludes)) if options is not None else None))
    return Translation(out, manifest, _remapped(program.diagnostics, merges), generated,
                       {m.name: list(m.inputs) for m in merges}, preludes)


def _plain():
    from ..source_options import SourceOptions

    return SourceOptions()


def _without_main(program: ProgramContext) -> list[Diagnostic]:
    """M054 for a stage none of whose shaders defines ``main`` (an empty
    file, a library of functions given alone).  GLSL 1.10 §2.1 / 3.30
    §7: each stage of a linked program has a ``main``, which "is the
    entry point to a shader executable"; without one there is nothing to
    translate, and the translation would only fail to link (M015)."""
    from ..checking import defines_main

    found = []
    for kind in ("vertex", "fragment"):
        shaders = program.of(kind)
        if shaders and not any(defines_main(s.front) for s in shaders):
            names = ", ".join(s.name for s in shaders)
            empty = all(not s.text.strip() for s in shaders)
            found.append(Diagnostic(
                "M054", Severity.ERROR, f"{names} {'is empty' if empty else 'defines no `main`'}: the {kind} "
                f"stage has no `main`, so there is no program to translate", Span(0, 0), shaders[0].source,
                help="give the shader that defines `void main()` with it (a file of functions is translated "
                     "with the program that includes or links it)"))
    return found


def _remapped(diagnostics: list[Diagnostic], merges: list) -> list[Diagnostic]:
    """Diagnostics about a merged source pointed back at the inputs."""
    for merged in merges:
        diagnostics = [merged.remap(d) for d in diagnostics]
    return diagnostics


def _add_generated(program: ProgramContext, name: str, text: str, stage: str) -> str:
    from ..program import read_shader

    taken = {s.name for s in program.stages}
    while name in taken:
        name = "generated-" + name
    front = read_shader(SourceFile(name, text), stage)
    program.stages.append(StageContext(name, stage, text, front, program, generated=True))
    return name


def _formatted(name: str, text: str, stage: str) -> str:
    """The translation re-parsed and printed by the normalising printer."""
    from ..ast.printer import print_unit
    from ..program import read_shader

    front = read_shader(SourceFile(name, text), stage, semantic=False)
    if front.unit is None or front.has_errors:
        return text
    version = front.preprocessed.version_span
    head = text[version.start:version.end] + "\n" if version is not None else ""
    return head + print_unit(front.unit)
