"""Translating every configuration of a program and merging the edits.

Real sources are configured by the preprocessor (``#ifdef USE_FOG``, the
``VERTEX``/``FRAGMENT`` halves of a one-file program); the developer ships
every branch, so the translation must too.  The edits of a translation are
made on the original text, so each configuration is translated on its own
(:func:`glslx.translate.translate` with the configuration's macros) and the
edits are merged on the one original text:

* an edit a configuration makes in text its preprocessor skipped is
  dropped (the configurations that make the text active translate it);
* identical edits of several configurations are one edit; the vertex
  inputs get one location each over every configuration (the built-ins
  keep theirs), so an application binds them once whatever the
  configuration, when they fit in the 16 every core context has;
* an edit that every configuration in which its text is active makes goes
  in as it is; otherwise (an edit only some of them make, or two that
  differ, such as the locations ``layout(location = N)`` given in each) the
  whole lines it lies on are written once per different translation, each
  under an ``#if`` guard made from the configurations' macros
  (:mod:`glslx.translate.guards`), the original lines in the ``#else``;
  lines that cannot be guarded (a directive, a ``#define`` continuation, a
  comment that goes on past them) make the two edits an error, M050, that
  names both spans;
* the declarations a configuration needs (new ``in``/``out`` variables,
  uniforms, outputs, helpers) go in the header; those that only some
  configurations need are under the guard of those configurations;
* legacy code that no configuration makes active is still M002: the
  exception now, not the rule.

A configuration that does not compile before translation (the other
stage's branch of a one-file program reached with a macro that makes no
sense for this stage, a combination of features the author never
built) is a note, M051, and the text only it makes active is left as it
is.  The merged output is then compiled and linked by glslx under every
configuration that compiled before (M014/M015 name the configuration): a
configuration that compiles before translation compiles after it.

The configurations are the given variants, or (``"all"``/``"auto"``) every
combination of the macros the sources test and never define
(:func:`glslx.variants.derive`); a one-file program
(:mod:`glslx.conventions`) is each of them once per stage build.
"""

from __future__ import annotations

import re

from ..diagnostics import Diagnostic, Edit, Label, Severity
from ..records import field, record
from ..source import SourceFile, Span
from ..stages import stage_from_filename
from .codes import CONFIGURATION_CODES
from .edits import OverlappingEdits, apply_edits, normalise
from .guards import condition

#: M050-M052, declared in :mod:`glslx.translate.codes` (gathering every code
#: for ``glslx check`` then does not import this module).
CODES: dict[str, tuple[str, str]] = CONFIGURATION_CODES

_DIRECTIVE_LINE = re.compile(r"^[ \t]*#", re.M)
_VERSION_LINE = re.compile(r"^[ \t]*#[ \t]*version\b[^\n]*\n", re.M)


@record
class _Config:
    """One configuration of the program: its name and macros."""

    name: str
    defines: dict[str, str]
    #: (macro, value) -> the #if expression of the values it stands for
    #: (:func:`glslx.variants.value_ranges`; derived configurations only)
    ranges: dict = field(default_factory=dict)
    #: macro sets no configuration has, each with the one whose text it
    #: has (:func:`glslx.variants.equivalents`)
    equivalents: list = field(default_factory=list)


@record
class _FileEntry:
    """One file translated under one configuration (a one-file program's
    file is translated once per stage build and configuration)."""

    config: _Config
    stage: object  # StageContext


@record
class _File:
    name: str
    text: str
    entries: list[_FileEntry] = field(default_factory=list)


def _items(sources):
    from .translation import source_items as items

    return items(sources)


def translate_configurations(sources, target, configurations, *, translate_one, options=None, format=False,
                             keywords=None):
    """:func:`glslx.translate.translate` of every configuration, merged
    (see the module).  ``configurations``: ``"all"``, ``"auto"`` (all, when
    the sources test macros they never define; else one plain
    translation) or a list of :class:`~glslx.variants.Variant`."""
    from ..conventions import convention_for
    from ..source_options import SourceOptions
    from ..variants import Variant, derive, describe_cut, equivalents, tested_macros, value_ranges
    from .preludes import merge_preludes, prelude_edits
    from .target import Target
    from .translation import Translation

    keywords = dict(keywords or {})
    items = _items(sources)
    options_of = options if callable(options) else (lambda name: options)
    convention = None
    if len(items) == 1 and items[0][2] is None:
        convention = convention_for(items[0][0], items[0][1])
    builds = list(convention.builds) if convention is not None else [None]
    given = {name for name, _, _ in items for name, _ in (options_of(name) or SourceOptions()).defines}
    given |= {name for build in builds if build is not None for name, _ in build.defines}
    cut: list[str] = []
    ranges: dict = {}
    same_as: list = []
    if configurations in ("all", "auto"):
        texts = [text for _, text, _ in items]
        variants, cut = derive(texts, given)
        ranges = value_ranges(texts, tested_macros(texts, given))
        same_as = equivalents(texts, given)
        if configurations == "auto" and len(variants) == 1 and convention is None:
            return translate_one(sources, target, format=format, options=options, **keywords)
    else:
        variants = list(configurations) or [Variant("default", ())]
    tgt = Target.named(target) if isinstance(target, str) else target
    files: dict[str, _File] = {}
    per_config: list[tuple[_Config, list[Diagnostic], bool]] = []
    generated: dict[str, dict[str, str]] = {}
    manifests: list[tuple[_Config, dict]] = []
    preludes: list[tuple[str, dict]] = []  # (configuration, its translated preludes)
    names_of: dict[str, str] = {}  # a build's name -> the file's
    mismatched: list[tuple[str, str]] = []  # (file, configuration) whose text to edit differs
    failed_active: dict[str, list] = {}  # file -> skipped ranges of each configuration that does not compile

    def translate_each(facts):
        for table in (files, per_config, generated, manifests, mismatched, failed_active, preludes):
            table.clear()
        locations = []
        for variant in variants:
            extra = SourceOptions(defines=variant.defines)
            if convention is None:
                program = list(items)
                build_of = {name: None for name, _, _ in items}
            else:
                path, text, _ = items[0]
                program, build_of = [], {}
                for build in builds:
                    name = f"{path} [{build.label}]"
                    program.append((name, text, build.stage))
                    build_of[name] = build
                    names_of[name] = path

            def options_for(name, extra=extra, build_of=build_of):
                base = (options_of(names_of.get(name, name)) or SourceOptions()).merged(extra)
                build = build_of.get(name)
                return base.merged(SourceOptions(defines=build.defines)) if build is not None else base

            contexts: list = []
            result = translate_one(program, tgt, options=options_for, _contexts=contexts, _locations=facts, **keywords)
            compiled = bool(contexts) and not any(d.code in ("M001", "M012") for d in result.diagnostics)
            label = variant.name
            config = _Config(label, dict(variant.defines), ranges, same_as)
            per_config.append((config, result.diagnostics, compiled))
            if not compiled:
                _active_in_failed(program, options_for, names_of, failed_active)
                continue
            manifests.append((config, result.manifest))
            preludes.append((label, prelude_edits(contexts[0])))
            locations.append(_locations(contexts[0]))
            for stage in contexts[0].stages:
                real = names_of.get(stage.name, stage.name)
                build = build_of.get(stage.name)
                stage_config = config if build is None else _Config(
                    f"{build.label}" + ("" if variant.name == "default" else f"+{variant.name}"),
                    {**dict(build.defines), **config.defines}, ranges, same_as)
                if stage.generated:
                    generated.setdefault(stage.name, {})[label] = result.sources.get(stage.name, "")
                    continue
                file = files.setdefault(real, _File(real, stage.text))
                if stage.text != file.text:  # the shaders of a stage merged differently (merge_stages)
                    mismatched.append((real, label))
                    continue
                file.entries.append(_FileEntry(stage_config, stage))
        return locations

    locations = translate_each(None)
    shared = _shared_locations(locations)
    if shared is not None and any(table != shared for table, _ in locations):
        translate_each(shared)  # once more, every configuration with the same locations
    diagnostics = _merged_diagnostics(per_config, names_of, items, files, failed_active)
    if cut:
        diagnostics.append(Diagnostic(
            "P087", Severity.WARNING, f"{len(variants)} configurations are translated; "
            f"{describe_cut(cut)}", Span(0, 0), SourceFile(items[0][0], items[0][1]),
            help="name the configurations that matter with --variant NAME=MACRO,..."))
    for name, label in mismatched:
        diagnostics.append(Diagnostic(
            "M050", Severity.ERROR, f"the shaders merged into {name} merge into a different text in configuration "
            f"{label}, so its edits cannot be merged with the others'", Span(0, 0),
            SourceFile(name, files[name].text), help="translate the configurations one at a time "
            "(--variant NAME=MACRO,...), or give the stage as one shader"))
    if not any(compiled for _, _, compiled in per_config):
        return Translation({}, {}, diagnostics)
    out: dict[str, str] = {}
    for file in files.values():
        text, found = merge_file(file, failed_active.get(file.name))
        diagnostics += found
        out[file.name] = _line_ends_like(file.text, text)
    defines_of = {config.name: config.defines for config, _, ok in per_config if ok}
    for name, texts in generated.items():
        text, error = _generated(name, texts, defines_of, ranges, same_as)
        if error is not None:
            diagnostics.append(error)
        out[name] = text
    translated_preludes = merge_preludes(preludes, diagnostics)
    if not any(d.is_error for d in diagnostics):
        diagnostics += _check_every_configuration(
            out, items, convention, variants, per_config,
            lambda name: (options_of(name) or SourceOptions()).with_preludes(translated_preludes), tgt)
    if format:
        diagnostics.append(Diagnostic(
            "M052", Severity.NOTE, "--format normalises the text of one configuration; the merge of "
            f"{len(variants) * len(builds)} keeps the original layout", Span(0, 0),
            SourceFile(items[0][0], items[0][1]),
            help="add --one-configuration (with -D for the configuration) to print one normalised"))
    ok = not any(d.is_error for d in diagnostics)
    manifest = _manifest(manifests)
    stages = {names_of.get(n, n) for n, _, _ in items}
    return Translation(out if ok else {}, manifest, diagnostics, [n for n in out if n not in stages and n in generated],
                       preludes=translated_preludes if ok else {})


def _generated(name: str, texts: dict[str, str], defines_of: dict[str, dict],
               ranges: dict | None = None, same_as: list | None = None) -> tuple[str, Diagnostic | None]:
    """A generated stage (:mod:`glslx.translate.synthesize`) of every
    configuration: one text, or each configuration's under its guard after
    the one ``#version`` line."""
    distinct: dict[str, list[str]] = {}
    for label, text in texts.items():
        distinct.setdefault(text, []).append(label)
    if len(distinct) == 1:
        return next(iter(distinct)), None
    def split(text: str) -> tuple[str, str]:
        match = _VERSION_LINE.search(text)
        return (text[:match.end()], text[match.end():]) if match else ("", text)

    heads = {split(text)[0] for text in distinct}
    if len(heads) != 1 or not next(iter(heads)):
        return next(iter(distinct)), Diagnostic(
            "M050", Severity.ERROR, f"the generated stage {name} differs between configurations "
            f"({', '.join(texts)}) in its #version; give that stage's shader", Span(0, 0), SourceFile(name, ""))
    out = [next(iter(heads))]
    groups = list(distinct.items())
    for number, (text, labels) in enumerate(groups):
        body = split(text)[1]
        body = body if body.endswith("\n") else body + "\n"
        if number == len(groups) - 1 and number > 0:
            out.append(f"#else\n{body}")
            continue
        inside = [defines_of[label] for label in labels]
        outside = [defines_of[label] for t, others in groups if t != text for label in others]
        out.append(f"{'#if' if number == 0 else '#elif'} {condition(inside, outside, ranges, same_as)}\n{body}")
    out.append("#endif\n")
    return "".join(out), None


def _locations(program) -> tuple[dict[str, int], dict[str, int]]:
    """The vertex input locations one configuration chose (by legacy name)
    and how many slots each input takes."""
    from .rewrite.attributes import SLOTS, _attribute_declarations, _slots

    table = dict(program.plan.locations or {})
    widths = {name: 1 for name in table if name in SLOTS}
    for stage in program.of("vertex"):
        for decl in _attribute_declarations(stage):
            for declarator in decl.declarators:
                symbol = stage.analysis.symbol_of.get(declarator)
                widths[declarator.name] = _slots(symbol.type) if symbol is not None else 1
    return table, widths


#: GL 3.3 core: GL_MAX_VERTEX_ATTRIBS is at least 16
_MAX_LOCATIONS = 16


def _shared_locations(per_config: list) -> dict[str, int] | None:
    """One location per vertex input over every configuration, so that the
    application binds an input at the same location whatever the
    configuration (the built-ins keep theirs; a user input keeps the first
    configuration's slot when it is free); None when they do not fit in
    the slots every core context has or one input's width differs."""
    shared: dict[str, int] = {}
    width_of: dict[str, int] = {}
    used: set[int] = set()
    for _table, widths in per_config:
        for name, width in widths.items():
            if width_of.setdefault(name, width) != width:
                return None
    for table, _ in per_config:  # the fixed slots first
        for name, slot in table.items():
            if name.startswith("gl_") and name not in shared:
                shared[name] = slot
                used.update(range(slot, slot + width_of.get(name, 1)))
    for table, _ in per_config:
        for name, slot in sorted(table.items(), key=lambda item: item[1]):
            if name in shared:
                continue
            width = width_of.get(name, 1)
            if any(s in used for s in range(slot, slot + width)):
                slot = 0
                while any(s in used for s in range(slot, slot + width)):
                    slot += 1
            shared[name] = slot
            used.update(range(slot, slot + width))
    if used and max(used) >= _MAX_LOCATIONS:
        return None
    return shared


def _manifest(manifests: list) -> dict:
    """The interface of the configuration the options give (else the first
    that compiles), and every configuration's."""
    if not manifests:
        return {}
    # the configuration the options give (no derived macro) first: the one an engine runs without -D
    manifests = sorted(manifests, key=lambda m: m[0].name != "default")
    first = dict(manifests[0][1])
    if len(manifests) > 1:
        first["configurations"] = [{"name": config.name, "defines": dict(config.defines), "interface": manifest}
                                   for config, manifest in manifests]
    return first


def _line_ends_like(original: str, text: str) -> str:
    from .translation import line_ends_like as like

    return like(original, text)


def _relabel(diagnostic: Diagnostic, names_of: dict, items) -> Diagnostic:
    """A diagnostic about one build of a one-file program, about the file."""
    source = diagnostic.source
    if source is None or source.path not in names_of:
        return diagnostic
    path = names_of[source.path]
    text = dict((n, t) for n, t, _ in items)[path]
    message = diagnostic.message.replace(source.path, path)
    return Diagnostic(diagnostic.code, diagnostic.severity, message, diagnostic.span, SourceFile(path, text),
                      diagnostic.labels, diagnostic.help, diagnostic.fix)


def _active_in_failed(program, options_for, names_of, failed_active) -> None:
    """The text each file of a configuration that does not compile makes
    active (its skipped ranges): legacy code there is that configuration's,
    left as it is under note M051, not M002."""
    from ..program import Program

    read = Program.from_sources(list(program), options=options_for, semantic=False, align=False)
    for (name, _, _), shader in zip(program, read.shaders):
        pp = shader.preprocessed
        failed_active.setdefault(names_of.get(name, name), []).append(pp.skipped if pp is not None else [])


def _merged_diagnostics(per_config, names_of, items, files, failed_active=None) -> list[Diagnostic]:
    """Each configuration's findings once, naming the configurations when
    only some have them; M002/M003 only where every build of the file in
    every compiled configuration reports them (no configuration makes the
    text active, none expands the macro); one M051 note per configuration
    that does not compile."""
    compiled = [(config, found) for config, found, ok in per_config if ok]
    out: list[Diagnostic] = []
    table: dict[tuple, tuple[Diagnostic, list[str]]] = {}
    builds: dict[tuple, set] = {}
    for config, found in compiled:
        for diagnostic in found:
            build = diagnostic.source.path if diagnostic.source else ""
            diagnostic = _relabel(diagnostic, names_of, items)
            key = (diagnostic.code, diagnostic.source.path if diagnostic.source else "", diagnostic.span.start,
                   diagnostic.span.end, "" if diagnostic.code in ("M002", "M003") else diagnostic.message)
            entry = table.setdefault(key, (diagnostic, []))
            builds.setdefault(key, set()).add((config.name, build))
            if config.name not in entry[1]:
                entry[1].append(config.name)
    for key, (diagnostic, where) in table.items():
        code, path = key[0], key[1]
        if code in ("M002", "M003") and len(builds[key]) != len(files[path].entries if path in files else ()):
            continue  # another configuration makes the text active and translates it
        if code in ("M002", "M003") and any(not _inside(skipped, diagnostic.span.start)
                                            for skipped in (failed_active or {}).get(path, ())):
            continue  # active only in a configuration that does not compile: M051 says so
        if len(where) != len(compiled) and code not in ("M002", "M003"):
            shown = ", ".join(where[:4]) + (f", +{len(where) - 4} more" if len(where) > 4 else "")
            diagnostic = Diagnostic(diagnostic.code, diagnostic.severity, f"{diagnostic.message} [{shown}]",
                                    diagnostic.span, diagnostic.source, diagnostic.labels, diagnostic.help,
                                    diagnostic.fix)
        out.append(diagnostic)
    notes: dict[tuple, tuple[Diagnostic | None, list[str]]] = {}
    for config, found, ok in per_config:
        if ok:
            continue
        if not compiled:  # no configuration compiles: every one's errors, once
            for diagnostic in (_relabel(d, names_of, items) for d in found):
                key = (diagnostic.code, diagnostic.source.path if diagnostic.source else "", diagnostic.span.start,
                       diagnostic.message)
                if key not in table:
                    table[key] = (diagnostic, [])
                    out.append(diagnostic)
            continue
        first = next((_relabel(d, names_of, items) for d in found if d.is_error and d.code != "M001"), None)
        where = first if first is not None else _relabel(found[0], names_of, items) if found else None
        key = (where.source.path if where is not None and where.source else "",
               where.span.start if where is not None else 0, first.message if first is not None else "")
        notes.setdefault(key, (first, []))[1].append(config.name)
        notes[key] = (where, notes[key][1]) if first is None else (first, notes[key][1])
    for (_, _, _), (where, names) in notes.items():
        detail = f": {where.code} {where.message}" if where is not None and where.is_error else ""
        shown = ", ".join(names[:4]) + (f", +{len(names) - 4} more" if len(names) > 4 else "")
        what = f"configuration {shown} does" if len(names) == 1 else f"configurations {shown} do"
        out.append(Diagnostic(
            "M051", Severity.NOTE, f"{what} not compile before translation{detail}; "
            "the text only they make active is left as it is",
            where.span if where is not None else Span(0, 0), where.source if where is not None else None,
            help="check it with `glslx check --all-configurations`; name the configurations that matter "
                 "with --variant NAME=MACRO,..."))
    return out


# -- merging one file's edits ------------------------------------------------

def _skipped(entry: _FileEntry, limit: int) -> list[tuple[int, int]]:
    return [(s, min(e, limit)) for s, e in entry.stage.pp.skipped if s < limit]


def _inside(ranges, offset: int) -> bool:
    return any(s <= offset < e for s, e in ranges)


def _line_start(text: str, offset: int) -> int:
    return text.rfind("\n", 0, offset) + 1


def _line_end(text: str, offset: int) -> int:
    end = text.find("\n", offset)
    return len(text) if end < 0 else end + 1


def _key(edit: Edit) -> tuple[int, int, str]:
    return edit.span.start, edit.span.end, edit.replacement


def _overlap(a: tuple[int, int, str], b: tuple[int, int, str]) -> bool:
    if a[0] == a[1] and b[0] == b[1]:
        return a[0] == b[0]
    if a[0] == a[1]:
        return b[0] < a[0] < b[1]
    if b[0] == b[1]:
        return a[0] < b[0] < a[1]
    return a[0] < b[1] and b[0] < a[1]


def merge_file(file: _File, failed_skipped: list | None = None) -> tuple[str, list[Diagnostic]]:
    """The text of ``file`` with every configuration's edits (see the module).
    ``failed_skipped``: the skipped ranges of each configuration that does
    not compile; text one of them makes active is left as it is."""
    from ..variants import intersect

    text, entries = file.text, file.entries
    limit = len(text)
    skipped = [_skipped(e, limit) for e in entries]
    never = intersect(skipped)
    found: list[Diagnostic] = []
    owners: dict[tuple, set[int]] = {}
    per_entry: list[list[tuple]] = []
    for index, entry in enumerate(entries):
        kept = []
        for edit in normalise([e for e in entry.stage.body_edits if e.span.end <= limit]):
            at = edit.span.start
            if _inside(never, at):
                if index != 0 or any(not _inside(skipped_there, at) for skipped_there in failed_skipped or ()):
                    continue  # no configuration that compiles makes it active: the first one's respelling,
                    # unless a configuration that does not compile makes it active (left as it is)
                kept.append(_key(edit))
                owners.setdefault(_key(edit), set()).update(range(len(entries)))
                continue
            elif _inside(skipped[index], at):
                continue
            kept.append(_key(edit))
            owners.setdefault(_key(edit), set()).add(index)
        per_entry.append(kept)
    everyone = set(range(len(entries)))

    def active(key) -> set[int]:
        if _inside(never, key[0]):
            return everyone
        return {i for i in everyone if not _inside(skipped[i], key[0])}

    keys = sorted(owners)
    unclean = {k for k in keys if owners[k] != active(k)}
    for i, a in enumerate(keys):
        for b in keys[i + 1:]:
            if b[0] > max(a[1], a[0]):
                break
            if _overlap(a, b):
                unclean |= {a, b}
    clusters = _clusters(text, keys, unclean)
    merged: list[Edit] = []
    in_cluster = set()
    for start, end, members in clusters:
        in_cluster |= members
        replacement, error = _guarded(text, start, end, members, entries, per_entry, owners)
        if error is not None:
            found.append(error)
            continue
        merged.append(Edit(Span(start, end), replacement))
    merged += [Edit(Span(k[0], k[1]), k[2]) for k in keys if k not in in_cluster]
    header, error = _header(entries)
    if error is not None:
        found.append(error)
    elif header:
        at = entries[0].stage.header_at
        merged.insert(0, Edit(Span(at, at), header))
    try:
        return apply_edits(text, merged), found
    except OverlappingEdits as overlap:
        found.append(_conflict(SourceFile(file.name, text), overlap.first.span, overlap.second.span,
                               "the header and a guarded block", ""))
        return text, found


def _clusters(text: str, keys: list, unclean: set) -> list[tuple[int, int, set]]:
    """Whole-line ranges around the unclean edits (with every edit they
    touch), merged where they meet."""
    ranges = []
    for key in sorted(unclean):
        start = _line_start(text, key[0])
        end = _line_end(text, max(key[1] - 1, key[0])) if key[1] > key[0] else _line_end(text, key[0])
        if key[0] == len(text):
            start = end = len(text)
        ranges.append([start, end])
    ranges.sort()
    merged: list[list] = []
    for start, end in ranges:
        if merged and start < merged[-1][1]:
            merged[-1][1] = max(merged[-1][1], end)
        else:
            merged.append([start, end])
    changed = True
    while changed:
        changed = False
        for r in merged:
            for k in keys:
                touches = (r[0] <= k[0] < r[1] or r[0] < k[1] <= r[1]) if r[1] > r[0] else k[0] == r[0]
                if touches and (k[0] < r[0] or k[1] > r[1]):
                    r[0] = min(r[0], _line_start(text, k[0]))
                    r[1] = max(r[1], _line_end(text, max(k[1] - 1, k[0])))
                    changed = True
        merged.sort()
        again: list[list] = []
        for start, end in merged:
            if again and start < again[-1][1]:
                again[-1][1] = max(again[-1][1], end)
            else:
                again.append([start, end])
        merged = again
    out = []
    for start, end in merged:
        members = {k for k in keys if (start <= k[0] and k[1] <= end and (k[0] < end or k[0] == start))}
        out.append((start, end, members))
    return out


def _comment_open_at(text: str, offset: int) -> bool:
    """Whether ``offset`` lies inside a ``/* */`` comment."""
    inside = False
    for match in re.finditer(r"/\*|\*/|//[^\n]*", text[:offset]):
        token = match.group()
        if token.startswith("//"):
            continue
        if token == "/*" and not inside:
            inside = True
        elif token == "*/" and inside:
            inside = False
    return inside


def _conflict(source: SourceFile, first: Span, second: Span, first_what: str, second_what: str) -> Diagnostic:
    return Diagnostic(
        "M050", Severity.ERROR, f"configurations translate this text differently ({first_what}) and the lines "
        "cannot be put under #if guards", first, source,
        labels=[Label(second, f"and this differently{(' (' + second_what + ')') if second_what else ''}")],
        help="move the differing code out of the directive or comment it shares lines with, or translate "
             "the configurations one at a time (--variant NAME=MACRO,...)")


def _guarded(text: str, start: int, end: int, members: set, entries, per_entry, owners):
    """The lines ``[start, end)`` once per differing translation, each under
    its configurations' guard; or an M050 error."""
    ordered = sorted(members)
    source = SourceFile(entries[0].stage.name, text)
    if start < end:
        block = text[start:end]
        bad = (_DIRECTIVE_LINE.search(block) is not None or _comment_open_at(text, start)
               or _comment_open_at(text, end) or text[max(start - 2, 0):start].rstrip("\r\n").endswith("\\"))
        if bad:
            first, second = ordered[0], ordered[-1]
            what = lambda k: ", ".join(entries[i].config.name for i in sorted(owners[k]))  # noqa: E731
            return None, _conflict(source, Span(first[0], first[1]), Span(second[0], second[1]), what(first),
                                   what(second))
    original = text[start:end]
    versions: dict[str, list[int]] = {}
    for index, entry in enumerate(entries):
        if start < end and _inside(_skipped(entry, len(text)), start):
            continue  # the lines are not active here: the #else keeps them as written
        mine = [k for k in per_entry[index] if k in members]
        version = apply_edits(original, [Edit(Span(k[0] - start, k[1] - start), k[2]) for k in mine])
        versions.setdefault(version, []).append(index)
    if not versions:
        return original, None  # active in no configuration translated: left as it is
    if len(versions) == 1 and len(next(iter(versions.values()))) == len(entries):
        return next(iter(versions)), None
    groups = [(v, g) for v, g in versions.items() if v != original]
    covered = {i for _, g in groups for i in g}
    live = {i for g in versions.values() for i in g}  # where the lines are inactive, any guard will do
    head = "" if start == 0 or text[start - 1] == "\n" else "\n"
    out = [head]
    for number, (version, indices) in enumerate(groups):
        if not version.endswith("\n"):
            version += "\n"
        if number == len(groups) - 1 and number > 0 and covered == live:
            out.append(f"#else\n{version}")
            continue
        inside = [entries[i].config.defines for i in indices]
        outside = [entries[i].config.defines for i in sorted(live - set(indices))]
        config = entries[0].config
        out.append(f"{'#if' if number == 0 else '#elif'} {condition(inside, outside, config.ranges, config.equivalents)}\n"
                   f"{version}")
    if covered != live and original:
        out.append("#else\n" + (original if original.endswith("\n") else original + "\n"))
    out.append("#endif\n")
    return "".join(out), None


def _header(entries) -> tuple[str, Diagnostic | None]:
    """Every configuration's header declarations and helpers; those only
    some configurations need under their guard."""
    stages = [e.stage for e in entries]
    first = stages[0]
    if any(s.header_at != first.header_at or s.prefix != first.prefix for s in stages):
        return "", Diagnostic("M050", Severity.ERROR, "configurations put the translation's header in different "
                              "places (a #version under a conditional?)", Span(first.header_at, first.header_at),
                              SourceFile(first.name, first.text))
    order: list[tuple[int, str]] = []
    owners: dict[tuple[int, str], set[int]] = {}
    for index, stage in enumerate(stages):
        lines = [(rank, line + "\n") for rank, line in sorted(stage.header, key=lambda e: e[0])]
        lines += [(99, helper) for helper in stage.helpers]
        for entry in lines:
            if entry not in owners:
                order.append(entry)
            owners.setdefault(entry, set()).add(index)
    order.sort(key=lambda e: e[0])  # stable: first appearance within a rank
    everyone = set(range(len(stages)))
    out: list[str] = []
    current: set[int] | None = None
    opened: set[int] | None = None  # the set the open #if selects (None: an #else is open)
    for entry in order:
        who = owners[entry]
        if who != current:
            if opened is not None and who == everyone - opened:
                out.append("#else\n")  # the other configurations: one guard of two branches
                current, opened = who, None
                out.append(entry[1])
                continue
            if current is not None and current != everyone:
                out.append("#endif\n")
            opened = who if who != everyone else None
            if who != everyone:
                inside = [entries[i].config.defines for i in sorted(who)]
                outside = [entries[i].config.defines for i in sorted(everyone - who)]
                config = entries[0].config
                out.append(f"#if {condition(inside, outside, config.ranges, config.equivalents)}\n")
            current = who
        out.append(entry[1])
    if current is not None and current != everyone:
        out.append("#endif\n")
    text = "".join(out)
    if text and first.header_at < len(first.text) and first.text[first.header_at] not in "\r\n":
        text += "\n"
    return first.prefix + text, None


# -- the check of the merged output ------------------------------------------

def _check_every_configuration(out, items, convention, variants, per_config, options_of, tgt) -> list[Diagnostic]:
    """glslx's own compile and link of the merged translation under every
    configuration that compiled before translation."""
    from ..source_options import SourceOptions
    from .selfcheck import self_check

    found: list[Diagnostic] = []
    seen: set = set()
    compiled = {config.name for config, _, ok in per_config if ok}
    for variant in variants:
        if variant.name not in compiled:
            continue
        extra = SourceOptions(defines=variant.defines)
        if convention is None:
            outputs = [(name, out[name], stage or stage_from_filename(name)) for name, _, stage in items
                       if name in out]
            outputs += [(name, text, stage_from_filename(name)) for name, text in out.items()
                        if name not in {n for n, _, _ in items}]
            build_of: dict = {}
        else:
            path = items[0][0]
            outputs, build_of = [], {}
            for build in convention.builds:
                name = f"{path} [{build.label}]"
                outputs.append((name, out[path], build.stage))
                build_of[name] = build

        def options_for(name, extra=extra, build_of=build_of):
            real = name.split(" [", 1)[0] if name in build_of else name
            base = (options_of(real) or SourceOptions()).merged(extra)
            build = build_of.get(name)
            return base.merged(SourceOptions(defines=build.defines)) if build is not None else base

        for diagnostic in self_check(outputs, tgt, options_for):
            key = (diagnostic.code, diagnostic.message)
            if key in seen:
                continue
            seen.add(key)
            found.append(Diagnostic(diagnostic.code, diagnostic.severity,
                                    f"{diagnostic.message} [configuration {variant.name}]", diagnostic.span,
                                    diagnostic.source, diagnostic.labels, diagnostic.help))
    return found


__all__ = ["CODES", "merge_file", "translate_configurations"]
