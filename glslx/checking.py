"""Checking files: front end, lint rules, linking, selection, suppressions.

What ``glslx check`` and :func:`glslx.check` run (one code path, so the
same answers):

1. :func:`front_end` (:func:`glslx.program.read_shader_bytes`, the same
   call :func:`glslx.api.check_bytes` makes): preprocessor, parser and,
   once the front end runs it, the semantic checker (its result is read
   from ``front.analysis`` when present);
2. the selected lint rules, only on files with no error (they need a sound
   AST);
3. (:func:`check_files`) the program linker over the programs the files
   form (see :mod:`glslx.link.grouping`), partners found on disk included;
4. the selection (``select``/``ignore``/``per-file-ignores``);
5. inline suppressions (:mod:`glslx.suppress`), whose own findings obey
   the selection too.

A link diagnostic belongs to the file of its primary span: that file's
selection and suppressions decide it, even when the file is a partner read
from disk (then only link diagnostics are taken from it).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence

from .diagnostics import Diagnostic, relocate, sort_key
from .program import Program, read_shader_bytes
from .records import field, record
from .rules.context import run_rules
from .rules.registry import all_rules
from .rules.selection import SILENCED_ERROR, FileSelection, Selection, always_reported, code_table
from .suppress import apply_suppressions


def full_code_table() -> dict[str, tuple[str, str]]:
    """Every code glslx can report (the linker's included)."""
    return code_table()


def front_end(path: str, data: bytes, stage: str | None, options=None):
    """The front end's result for one file (a :class:`glslx.frontend.FrontEnd`,
    read by :func:`glslx.program.read_shader_bytes`); ``options``: its
    :class:`~glslx.source_options.SourceOptions`."""
    return read_shader_bytes(path, data, stage, options)


@record
class FileReport:
    """What was reported for one file, and how many findings were suppressed."""

    path: str
    diagnostics: list[Diagnostic] = field(default_factory=list)
    suppressed: int = 0


def _report(front, selection: FileSelection, diagnostics: list[Diagnostic], *, rules_ran: bool,
            linked: bool, table: dict) -> FileReport:
    rule_codes = {rule.code for rule in all_rules()}
    errors = [d for d in diagnostics if always_reported(d)]
    diagnostics = selection.filter(diagnostics)

    def could_report(code: str) -> bool:
        if code.startswith("L"):
            return linked
        return rules_ran or code not in rule_codes

    # Findings inside included files and preludes are not governed by this
    # file's suppression comments but by their own file's (named after it);
    # a prelude is the engine's text, not the author's: lint rules (an unused
    # engine uniform) are not reported inside it; errors are.
    source = front.source
    if source.regions:
        diagnostics = [d for d in diagnostics if not (d.code in rule_codes and d.source is source
                                                      and _in_prelude(source, d.span.start))]
    included = [d for d in diagnostics if d.source is source and source.region_at(d.span.start) is not None]
    if included:
        diagnostics = [d for d in diagnostics if not (d.source is source and source.region_at(d.span.start))]
    kept, suppressed = apply_suppressions(
        source, diagnostics, table=table, is_enabled=selection.is_enabled, report_unused=could_report)
    relocated = [relocate(d) for d in included]
    inside, silenced = _suppressed_in_own_file(relocated, table)
    inside_ids = {id(d) for d in inside}
    still = {id(d) for d in kept} | {id(original) for original, copy in zip(included, relocated)
                                     if id(copy) in inside_ids}
    kept = [relocate(d) for d in kept] + inside
    hidden = [d for d in errors if id(d) not in still]
    if hidden:
        note = _silenced_error_note(hidden)
        if selection.keeps(note):  # whatever select says; an ignore naming W094 hides it
            kept.append(note)
    return FileReport(front.source.path, sorted(kept, key=sort_key), suppressed + silenced)


def _silenced_error_note(hidden: list[Diagnostic]) -> Diagnostic:
    """W094 at the first silenced error: an ignore or a suppression comment
    hides that the shader does not compile (or the program does not link).
    Reported whatever ``select`` says; only an ignore naming W094 hides it."""
    from .diagnostics import Severity

    first = min(hidden, key=sort_key)
    first = relocate(first)
    count = len(hidden)
    errors = f"{count} error{'s' if count != 1 else ''} of compilation or linking {'are' if count != 1 else 'is'}"
    return Diagnostic(SILENCED_ERROR, Severity.NOTE,
                      f"{errors} silenced (the first here: {first.code} {first.message}): the shader does "
                      f"not compile or link as written (and lint rules run only on shaders without errors)",
                      first.span, first.source,
                      help="the errors stay hidden while an --ignore, per-file-ignores or a suppression comment "
                           "names them; ignore W094 as well to hide this note")


def _suppressed_in_own_file(diagnostics: list[Diagnostic], table: dict) -> tuple[list[Diagnostic], int]:
    """The diagnostics inside included files and preludes (relocated to
    them) that their own file's suppression comments leave, and how many
    those silenced.  A suppression there that silences nothing is not
    reported: the file is read into other shaders, whose findings it may be
    for."""
    from .suppress import parse_suppressions

    kept: list[Diagnostic] = []
    silenced = 0
    parsed: dict[int, object] = {}
    for diagnostic in diagnostics:
        inner = diagnostic.source
        if inner is None:
            kept.append(diagnostic)
            continue
        suppressions = parsed.get(id(inner))
        if suppressions is None:
            suppressions = parsed[id(inner)] = parse_suppressions(inner, table)
        if suppressions.suppresses(diagnostic):
            silenced += 1
        else:
            kept.append(diagnostic)
    return kept, silenced


def _in_prelude(source, offset: int) -> bool:
    region = source.region_at(offset)
    while region is not None and region.kind != "prelude" and region.directive is not None:
        region = source.region_at(region.directive.start)
    return region is not None and region.kind == "prelude"


def _own_diagnostics(front, selection: FileSelection, programs=()) -> tuple[list[Diagnostic], bool]:
    """The front end's findings and the selected rules' (``programs``: the
    linked programs the shader is part of, whose other stages the rules read)."""
    diagnostics = list(front.diagnostics)
    rules_ran = not front.has_errors and front.unit is not None
    if rules_ran:
        diagnostics += run_rules([rule for rule in all_rules() if selection.is_enabled(rule.code)], front, programs)
    return diagnostics, rules_ran


def check_file(path: str, data: bytes, stage: str | None, selection: Selection | FileSelection) -> FileReport:
    """Every diagnostic reported for one file, not linked, after selection and suppressions, sorted."""
    if isinstance(selection, Selection):
        selection = selection.for_path(path)
    front = front_end(path, data, stage)
    diagnostics, rules_ran = _own_diagnostics(front, selection)
    return _report(front, selection, diagnostics, rules_ran=rules_ran, linked=False, table=full_code_table())


#: the stage of an input that is a whole program in one file: this prefix and
#: the name of its :mod:`glslx.conventions` convention
CONVENTION_PREFIX = "convention:"


def _check_single_file(path: str, data: bytes, stage: str, selection: FileSelection, options, table) -> FileReport:
    """A single-file program: each build checked, the builds linked, the
    findings merged (:mod:`glslx.rules.single_file`)."""
    from .conventions import named
    from .rules.single_file import build_fronts, merge_findings

    convention = named(stage[len(CONVENTION_PREFIX):])
    program = Program.from_shaders(build_fronts(path, data, convention, options, front_end), name=path,
                                   options=options)
    fronts = program.shaders
    per_build = []
    rules_ran = True
    read_by: dict[str, set[str]] = {}
    _note_uniforms_read([str(i) for i in range(len(fronts))], fronts, read_by,
                        names=[str(i) for i in range(len(fronts))])
    for index, front in enumerate(fronts):
        found, ran = _own_diagnostics(front, selection, (program,))
        rules_ran = rules_ran and ran
        # a uniform one stage declares and the other reads is active (the builds share the file's path)
        per_build.append(_drop_uniforms_read_elsewhere(found, read_by.get(str(index), set())))
    linked = all(f.analysis is not None and not f.has_errors for f in fronts)
    link_found = list(program.link_diagnostics)
    per_build[0] = per_build[0] + link_found
    merged = merge_findings(fronts, convention, per_build)
    return _report(fronts[0], selection, merged, rules_ran=rules_ran, linked=linked, table=table)


def _read_partner(path: str) -> bytes | None:
    try:
        with open(path, "rb") as handle:
            return handle.read()
    except OSError:
        return None


def check_files(
    inputs: Sequence[tuple[str, bytes, str]],
    selection_for: Callable[[str], FileSelection],
    *,
    link: bool = True,
    one_program: bool = False,
    config_for: Callable[[str], object] | None = None,
    options_for: Callable[[str], object] | None = None,
    fronts_out: dict | None = None,
    groups_out: list | None = None,
) -> list[FileReport]:
    """Check and link ``inputs`` (``(path, data, stage)``): one report per
    given file, then one per partner file that a reported link diagnostic
    points into."""
    from .link.grouping import group_files

    table = full_code_table()
    programs: list[Program] = []  # for the fixes that span a program's stages

    def options(path: str):
        return options_for(path) if options_for is not None else None

    single = [item for item in inputs if item[2].startswith(CONVENTION_PREFIX)]
    if single:
        inputs = [item for item in inputs if not item[2].startswith(CONVENTION_PREFIX)]
    fronts = {path: front_end(path, data, stage, options(path)) for path, data, stage in inputs}
    link_found: dict[str, list[Diagnostic]] = {path: [] for path in fronts}
    partner_fronts: dict[str, object] = {}
    linked: set[str] = set()
    read_elsewhere: dict[str, set[str]] = {}
    programs_of: dict[str, int] = {}  # how many programs each file is linked in
    hits: dict[int, int] = {}  # in how many of them each link finding came up
    if link:
        groups = group_files([(path, stage) for path, _, stage in inputs], one_program=one_program,
                             config_for=config_for, defines_main=lambda path: defines_main(fronts[path]),
                             resolves=resolver(fronts))
        if groups_out is not None:  # the order of the partner reports (glslx.jobs)
            groups_out.extend(groups)
        for group in groups:
            shaders = [fronts[path] for path in group.given]
            for path, stage in group.partners:
                data = _read_partner(path) if stage else None
                if data is not None:
                    partner_fronts.setdefault(path, front_end(path, data, stage, options(path)))
                    shaders.append(partner_fronts[path])
            program = Program.from_shaders(shaders, name=group.name, options=options)
            for before, after in zip(shaders, program.shaders):
                if after is not before:
                    table_of = fronts if fronts.get(before.source.path) is before else partner_fronts
                    table_of[before.source.path] = after
            shaders = program.shaders
            programs.append(program)
            given_sources = {id(fronts[path].source) for path in group.given}
            path_of = {id(s.source): s.source.path for s in shaders}
            found = program.link_diagnostics
            _note_uniforms_read(group.given, shaders, read_elsewhere)
            if program.is_analysed and not any(s.has_errors for s in shaders):
                linked.update(group.given)
            for path in path_of.values():
                programs_of[path] = programs_of.get(path, 0) + 1
            for diagnostic in found:
                sources = {id(diagnostic.source)} | {id(l.source) for l in diagnostic.labels if l.source is not None}
                if sources & given_sources:
                    found_here = link_found.setdefault(path_of[id(diagnostic.source)], [])
                    same = next((d for d in found_here if _same_finding(diagnostic, d)), None)
                    if same is None:
                        found_here.append(diagnostic)
                    hits[id(same or diagnostic)] = hits.get(id(same or diagnostic), 0) + 1
        link_found = {path: _shared_warnings_in_every_program(found, programs_of.get(path, 1), hits)
                      for path, found in link_found.items()}
    if fronts_out is not None:
        fronts_out.update(fronts)
    programs_with: dict[int, list[Program]] = {}  # the programs each shader is linked in
    for program in programs:
        for shader in program.shaders:
            programs_with.setdefault(id(shader), []).append(program)
    reports = []
    for path, front in fronts.items():
        selection = selection_for(path)
        diagnostics, rules_ran = _own_diagnostics(front, selection, programs_with.get(id(front), ()))
        diagnostics = _drop_uniforms_read_elsewhere(diagnostics, read_elsewhere.get(path, set()))
        diagnostics += link_found.get(path, [])
        reports.append(_report(front, selection, diagnostics, rules_ran=rules_ran, linked=path in linked,
                               table=table))
    for path, data, stage in single:
        reports.append(_check_single_file(path, data, stage, selection_for(path), options(path), table))

    from .fix.program import attach_program_fixes

    attach_program_fixes(programs, reports)
    for path, front in partner_fronts.items():
        found = link_found.get(path, [])
        if found:
            report = _report(front, selection_for(path), found, rules_ran=False, linked=False, table=table)
            report.diagnostics = [d for d in report.diagnostics if d.code.startswith("L")]
            reports.append(report)
    return reports


def defines_main(front) -> bool:
    """Whether a shader defines ``main`` (True when it did not parse: then
    it is not taken for a library of functions)."""
    from .ast.nodes import FunctionDefinition

    if front.unit is None:
        return True
    return any(isinstance(d, FunctionDefinition) and d.prototype.name == "main" for d in front.unit.declarations)


def _shared_warnings_in_every_program(found: list[Diagnostic], programs: int, hits: dict[int, int]) -> list[Diagnostic]:
    """A shader shared by several programs (``a.vert`` of ``a.vert a.frag
    b.frag``) writes what any of its partners needs: a link warning on it
    (L004, an output no fragment shader reads) stands only when it came up
    in every program; errors stand when they come up in any."""
    from .diagnostics import Severity

    return [d for d in found if d.severity >= Severity.ERROR or hits.get(id(d), 1) >= programs]


def functions_of(front) -> tuple[set[str], set[str]]:
    """Names of the functions a shader defines, and of those it only declares."""
    from .ast.nodes import FunctionDefinition, FunctionPrototype

    if front.unit is None:
        return set(), set()
    defined = {d.prototype.name for d in front.unit.declarations if isinstance(d, FunctionDefinition)}
    declared = {d.name for d in front.unit.declarations if isinstance(d, FunctionPrototype)}
    return defined, declared - defined


def resolver(fronts: dict) -> Callable[[str, str], bool]:
    """``resolves(library, path)`` over front-end results by path: whether
    ``library`` defines a function that ``path`` declares without defining."""
    functions = {path: functions_of(front) for path, front in fronts.items()}
    return lambda library, path: bool(functions[library][0] & functions[path][1])


def _same_finding(a: Diagnostic, b: Diagnostic) -> bool:
    return (a.code, a.message, a.span.start, a.span.end, id(a.source)) == (
        b.code, b.message, b.span.start, b.span.end, id(b.source))


def _note_uniforms_read(given: Sequence[str], shaders: Sequence, read_elsewhere: dict[str, set[str]],
                        names: Sequence[str] | None = None) -> None:
    """For each given file of a program, the uniforms the program's other
    shaders read, in any of the programs it is linked in (a shared shader
    declares what any of its partners needs).  ``names``: what ``given``
    calls each shader, where not its path (the builds of a single-file
    program share one)."""
    from .rules.lecture.unused_uniform import uniforms_read

    keys = names if names is not None else [shader.source.path for shader in shaders]
    reads = [(key, uniforms_read(shader)) for key, shader in zip(keys, shaders)]
    for path in given:
        here = set().union(*(names for other, names in reads if other != path))
        read_elsewhere.setdefault(path, set()).update(here)


def _drop_uniforms_read_elsewhere(diagnostics: list[Diagnostic], names: set[str]) -> list[Diagnostic]:
    """W006 is judged per shader; in a linked program a uniform that another
    shader reads is active (GL 2.0 §2.15.3: active when "the uniform will
    actually be accessed when the executable code is executed"), so its
    W006 is dropped."""
    if not names:
        return diagnostics
    return [d for d in diagnostics
            if not (d.code == "W006" and d.source is not None
                    and d.source.text[d.span.start:d.span.end] in names)]


def check_variants(inputs, selection_for, variants, *, options_for=None, report_never_active=False,
                   cut=(), **kw) -> list[FileReport]:
    """:func:`check_files` once per :class:`~glslx.variants.Variant` (its
    macros added to each file's source options), the findings merged: one
    finding of several variants reported once, one of only some variants
    naming them.  ``report_never_active``: a note (P088) on the lines that
    no variant makes active; ``cut``: macros the bound left out (P087)."""
    from .diagnostics import Diagnostic, Severity
    from .source import Span
    from .source_options import SourceOptions
    from .variants import describe_cut, intersect

    per_variant = []
    fronts_per_variant = []
    for variant in variants:
        extra = SourceOptions(defines=variant.defines)

        def options(path, extra=extra):
            base = options_for(path) if options_for is not None else None
            return (base or SourceOptions()).merged(extra)

        fronts: dict = {}
        per_variant.append(check_files(inputs, selection_for, options_for=options, fronts_out=fronts, **kw))
        fronts_per_variant.append(fronts)
    names = [v.name for v in variants]
    order: list[str] = []
    found: dict[str, dict[tuple, tuple[Diagnostic, list[int]]]] = {}
    suppressed: dict[str, int] = {}
    for index, reports in enumerate(per_variant):
        for report in reports:
            if report.path not in found:
                order.append(report.path)
                found[report.path] = {}
            suppressed[report.path] = max(suppressed.get(report.path, 0), report.suppressed)
            table = found[report.path]
            for d in report.diagnostics:
                key = (d.code, d.source.path if d.source else "", d.span.start, d.span.end, d.message)
                table.setdefault(key, (d, []))[1].append(index)
    out = []
    for path in order:
        merged = []
        for diagnostic, where in found[path].values():
            if len(where) != len(variants):
                shown = ", ".join(names[i] for i in where[:4]) + (f", +{len(where) - 4} more" if len(where) > 4 else "")
                diagnostic = Diagnostic(diagnostic.code, diagnostic.severity, f"{diagnostic.message} [{shown}]",
                                        diagnostic.span, diagnostic.source, diagnostic.labels, diagnostic.help,
                                        diagnostic.fix)
            merged.append(diagnostic)
        fronts = [f[path] for f in fronts_per_variant if path in f]
        if fronts and cut and path == order[0]:
            merged.append(Diagnostic(
                "P087", Severity.WARNING,
                f"{len(variants)} configurations are checked; {describe_cut(cut)}",
                Span(0, 0), fronts[0].source,
                help="name the configurations that matter with --variant NAME=MACRO,... or `variants`"))
        if report_never_active and fronts and all(f.preprocessed is not None for f in fronts):
            source = fronts[0].source
            for start, end in intersect([f.preprocessed.skipped for f in fronts]):
                text = source.text[start:end] if end <= len(source.text) else ""
                if not text.strip() or _dialect_group(source.text, start):
                    continue
                first = start + (len(text) - len(text.lstrip()))
                line_end = source.text.find("\n", first)
                line_end = len(source.text) if line_end < 0 else line_end
                lines = text.strip().count("\n") + 1
                merged.append(Diagnostic(
                    "P088", Severity.NOTE,
                    f"no derived configuration makes {'this line' if lines == 1 else f'these {lines} lines'} "
                    "active (each macro the conditions test undefined, 1, or a value its #if comparisons turn on)",
                    Span(first, line_end), source,
                    help="if the engine defines a macro in a way glslx did not try, name it with "
                    "--variant NAME=MACRO=VALUE; otherwise no build reaches these lines: correct the condition "
                    "or remove the code"))
        out.append(FileReport(path, sorted(merged, key=sort_key), suppressed.get(path, 0)))
    return out


_DIRECTIVE_LINE = re.compile(r"^[ \t]*#[ \t]*(if|ifdef|ifndef|elif|else|endif)\b([^\n]*)", re.M)
_DIALECT_NAMES = re.compile(r"\b(?:GL_\w+|__VERSION__)\b")


def _dialect_group(text: str, start: int) -> bool:
    """Whether the group skipped from ``start`` is chosen by the dialect
    (``GL_ES``, ``__VERSION__``, an extension macro): a compatibility block
    for another dialect, not dead code."""
    lines = [m for m in _DIRECTIVE_LINE.finditer(text, 0, start)]
    depth = 0
    conditions = []
    for match in reversed(lines):
        kind = match.group(1)
        if kind == "endif":
            depth += 1
        elif kind in ("if", "ifdef", "ifndef"):
            if depth == 0:
                conditions.append(match.group(2))
                break
            depth -= 1
        elif depth == 0:
            conditions.append(match.group(2))
    return any(_DIALECT_NAMES.search(c) for c in conditions)
