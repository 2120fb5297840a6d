"""Several shaders of one stage -> one source, before translation.

Desktop GL links every shader object attached to a program (OpenGL 2.1
§2.15.2: several shader objects of one type may be attached to a program
object), and an unqualified global declared in several shaders of one
stage is one variable of the program (GLSL 1.10 §4.3).  OpenGL ES
(glAttachShader) takes one shader object per type, and an application API
such as moderngl takes one source string per stage, so the shaders of a
stage are merged into one legacy source, which is then translated as one
shader:

* one ``#version`` (the highest of the parts: desktop GLSL links shaders
  of different versions); the later parts' ``#version`` lines go, and
  their ``#extension`` lines move up under it (GLSL ES 3.00 §3.4 wants
  extension directives before any other token);
* a global declaration that an earlier part already made (the same
  uniform, varying, global, struct or prototype, compared token by token)
  is left out, so the merged shader declares it once; a declaration that
  lists several names keeps the names not declared before;
* every function definition is kept;
* a macro a part defines is ``#undef``-ed after it (each shader had its
  own preprocessor);
* a user function that overrides a built-in (GLSL 1.10 §6.1: the
  user-defined function hides the built-in in the shader that declares
  it, not in the others) is renamed ``glx_<name>`` in the parts that
  declare it when another part calls the built-in.

The merged text remembers where each of its pieces came from, so that a
diagnostic about it points at the input file and line it came from
(:meth:`MergedStage.remap`).
"""

from __future__ import annotations

import bisect
import re

from ..ast import nodes as ast
from ..ast.visit import walk
from ..builtins.functions import builtin_function_names
from ..diagnostics import Diagnostic, Label, Severity
from ..records import field, record
from ..source import SourceFile, Span
from .manifest import Merged, Renamed
from .rewrite.version import leading_comments_end

_TOKENS = re.compile(r"//[^\n]*|/\*.*?(?:\*/|$)|[A-Za-z_][A-Za-z_0-9]*|\d[\w.]*|\S", re.S)
_DEFINE = re.compile(r"^[ \t]*#[ \t]*define[ \t]+([A-Za-z_][A-Za-z_0-9]*)", re.M)
_CONDITIONAL = re.compile(r"^[ \t]*#[ \t]*if", re.M)
_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")


def declaration_key(text: str) -> str:
    """``text`` as its tokens, comments and layout left out: two
    declarations are the same when their keys are."""
    return " ".join(t for t in _TOKENS.findall(text) if not t.startswith(("//", "/*")))


@record
class _Segment:
    merged_start: int
    part: int
    #: offset in the part's text where the segment starts (an inserted
    #: segment: where it was inserted)
    orig_start: int
    copied: bool


@record
class MergedStage:
    """The merged source of one stage and where its pieces came from."""

    stage: str
    #: the output's name: the first input's
    name: str
    inputs: list[str]
    text: str
    sources: list[SourceFile]
    segments: list[_Segment] = field(default_factory=list)
    #: ``renamed`` entries for the manifest (built-in overrides)
    renamed: list[Renamed] = field(default_factory=list)

    def manifest_entry(self) -> Merged:
        return Merged(self.stage, self.name, list(self.inputs))

    def locate(self, offset: int) -> tuple[SourceFile, int]:
        """The input and offset that merged ``offset`` came from."""
        starts = [s.merged_start for s in self.segments]
        index = max(bisect.bisect_right(starts, offset) - 1, 0)
        segment = self.segments[index]
        at = segment.orig_start + (offset - segment.merged_start if segment.copied else 0)
        return self.sources[segment.part], min(at, len(self.sources[segment.part].text))

    def _span(self, span: Span) -> tuple[SourceFile, Span]:
        source, start = self.locate(span.start)
        end_source, end = self.locate(max(span.end - 1, span.start))
        end = end + 1 if span.end > span.start else end
        if end_source is not source or end < start:
            end = start
        return source, Span(start, min(end, len(source.text)))

    def is_merged(self, source: SourceFile | None) -> bool:
        return source is not None and source.path == self.name and source.text == self.text

    def remap(self, diagnostic: Diagnostic) -> Diagnostic:
        """``diagnostic`` with its spans moved from the merged text to the inputs."""
        if not self.is_merged(diagnostic.source):
            return diagnostic
        source, span = self._span(diagnostic.span)
        labels = []
        for label in diagnostic.labels:
            if self.is_merged(label.source) or (label.source is None):
                label_source, label_span = self._span(label.span)
                labels.append(Label(label_span, label.message, label_source))
            else:
                labels.append(label)
        message = diagnostic.message
        if diagnostic.code == "M001":
            message = f"{', '.join(self.inputs)} do not compile as one {self.stage} shader; not translated"
        return Diagnostic(diagnostic.code, diagnostic.severity, message, span, source,
                          labels=labels, help=diagnostic.help)


class MergeError(Exception):
    """The shaders cannot be merged (the message says why)."""

    def __init__(self, message: str, span: Span, source: SourceFile):
        super().__init__(message)
        self.span, self.source = span, source


def _statement_end(text: str, span: Span) -> int:
    if text[span.end - 1:span.end] == ";":
        return span.end
    semicolon = text.find(";", span.end)
    return span.end if semicolon < 0 else semicolon + 1


def _whole_lines(text: str, start: int, end: int) -> tuple[int, int]:
    """``[start, end)`` grown to whole lines when nothing else is on them;
    a comment after it on its line stays, at the start of the line."""
    line_start = text.rfind("\n", 0, start) + 1
    line_end = text.find("\n", end)
    line_end = len(text) if line_end < 0 else line_end + 1
    if text[line_start:start].strip() != "":
        return start, end
    rest = text[end:line_end]
    if rest.strip() == "":
        return line_start, line_end
    if rest.lstrip().startswith(("//", "/*")):
        return line_start, end + len(rest) - len(rest.lstrip())
    return start, end


class _Part:
    """One input shader: its text, syntax tree and the edits merging makes."""

    def __init__(self, index: int, name: str, text: str, front):
        self.index, self.name, self.text, self.front = index, name, text, front
        self.source = SourceFile(name, text)
        self.edits: list[tuple[int, int, str]] = []

    @property
    def pp(self):
        return self.front.preprocessed

    @property
    def declarations(self) -> list:
        return self.front.unit.declarations

    def delete(self, start: int, end: int) -> None:
        """Leave ``[start, end)`` out (and the edits inside it)."""
        start, end = _whole_lines(self.text, start, end)
        self.edits = [e for e in self.edits if not (start <= e[0] and e[1] <= end)]
        self.edits.append((start, end, ""))

    def has_edits_in(self, start: int, end: int) -> bool:
        return any(start <= e[0] and e[1] <= end for e in self.edits)

    def replace(self, start: int, end: int, text: str) -> None:
        self.edits.append((start, end, text))

    def function_names(self) -> set[str]:
        names = set()
        for decl in self.declarations:
            proto = decl.prototype if isinstance(decl, ast.FunctionDefinition) else decl
            if isinstance(proto, ast.FunctionPrototype):
                names.add(proto.name)
        return names

    def called_names(self) -> set[str]:
        return {c.callee.name for c in walk(self.front.unit)
                if isinstance(c, ast.Call) and isinstance(c.callee, ast.Identifier)}


def merge_stage(stage: str, parts: list[tuple[str, str]], read_shader,
                taken: set[str] | None = None) -> MergedStage | None:
    """The shaders ``parts`` ((name, text), in link order) of ``stage`` as
    one source; None when a part does not parse (its errors are reported
    when it is translated).  ``taken``: identifiers a new name must avoid
    (every stage's).  Raises :class:`MergeError`."""
    loaded = []
    for index, (name, text) in enumerate(parts):
        front = read_shader(SourceFile(name, text), stage, semantic=False)
        if front.has_errors or front.unit is None:
            return None
        loaded.append(_Part(index, name, text, front))
    first = loaded[0]
    profiles = {p.pp.version.is_es for p in loaded}
    if len(profiles) > 1:
        other = next(p for p in loaded if p.pp.version.is_es != first.pp.version.is_es)
        raise MergeError(f"{other.name} is GLSL {other.pp.version}, {first.name} GLSL {first.pp.version}: "
                         "desktop and ES shaders do not link together", Span(0, 0), other.source)
    merged = MergedStage(stage, first.name, [p.name for p in loaded], "", [p.source for p in loaded])
    _set_version(loaded)
    _hoist_extensions(loaded)
    _rename_overrides(loaded, merged, set(taken or ()))
    _drop_repeats(loaded)
    _isolate_macros(loaded)
    _build(loaded, merged)
    return merged


def _set_version(parts: list[_Part]) -> None:
    """The highest ``#version`` of the parts on the first; the others' go."""
    top = max((p.pp.version for p in parts), key=lambda v: v.number)
    first = parts[0]
    for part in parts[1:]:
        if part.pp.version_span is not None:
            span = part.pp.version_span
            part.replace(span.start, span.end, "")
    if first.pp.version.number == top.number:
        return
    line = version_line(top)
    if first.pp.version_span is not None:
        span = first.pp.version_span
        first.replace(span.start, span.end, line)
    else:
        at = leading_comments_end(first.text)
        head = "" if at == 0 or first.text[at - 1] == "\n" else "\n"
        first.replace(at, at, f"{head}{line}\n")


def version_line(version) -> str:
    """The ``#version`` directive of ``version`` (ES 1.00: ``#version 100``)."""
    profile = version.profile if version.profile in ("core", "compatibility") or \
        (version.is_es and version.number >= 300) else ""
    return f"#version {version.number} {profile}".rstrip()


def _hoist_extensions(parts: list[_Part]) -> None:
    first = parts[0]
    seen = {(e.name, e.behavior) for e in first.pp.extensions}
    lines = []
    for part in parts[1:]:
        for directive in part.pp.extensions:
            start = part.text.rfind("\n", 0, directive.span.start) + 1
            if _CONDITIONAL.search(part.text, 0, start):
                continue  # inside (or after) a conditional: its meaning depends on where it is
            end = part.text.find("\n", directive.span.start)
            end = len(part.text) if end < 0 else end + 1
            if (directive.name, directive.behavior) not in seen:
                seen.add((directive.name, directive.behavior))
                lines.append(part.text[start:end].rstrip("\r\n") + "\n")
            part.replace(start, end, "")
    if not lines:
        return
    if first.pp.version_span is not None:
        end = first.text.find("\n", first.pp.version_span.end)
        at = len(first.text) if end < 0 else end + 1
        head = "\n" if end < 0 else ""
    else:
        at = leading_comments_end(first.text)
        head = "" if at == 0 or first.text[at - 1] == "\n" else "\n"
    first.replace(at, at, head + "".join(lines))


def _rename_overrides(parts: list[_Part], merged: MergedStage, taken: set[str]) -> None:
    """A built-in a part overrides keeps its built-in meaning in the parts
    that do not declare it: the override is renamed where it is declared."""
    top = max((p.pp.version for p in parts), key=lambda v: v.number)
    builtins = builtin_function_names(top, include_extensions=True)
    declared = {p.index: p.function_names() & builtins for p in parts}
    called = {p.index: p.called_names() for p in parts}
    for part in parts:
        taken.update(_IDENTIFIER.findall(part.text))
    for name in sorted(set().union(*declared.values())):
        users = [p for p in parts if name in called[p.index] and name not in declared[p.index]]
        if not users:
            continue
        new, n = f"glx_{name}", 1
        while new in taken:
            new, n = f"glx_{name}_{n}", n + 1
        taken.add(new)
        for part in parts:
            if name not in declared[part.index]:
                continue
            for node in walk(part.front.unit):
                if isinstance(node, ast.FunctionPrototype) and node.name == name:
                    span = node.name_span
                elif isinstance(node, ast.Call) and isinstance(node.callee, ast.Identifier) \
                        and node.callee.name == name:
                    span = node.callee.span
                else:
                    continue
                if span.expansion is not None:
                    raise MergeError(f"`{name}` overrides a built-in inside a macro: cannot rename it apart "
                                     f"from the built-in {users[0].name} calls", span, part.source)
                part.replace(span.start, span.end, new)
        merged.renamed.append(Renamed(name, new, "function", [merged.stage]))


def _drop_repeats(parts: list[_Part]) -> None:
    """Leave out the declarations an earlier part made (a part's own
    repeats, legal for prototypes, stay as written)."""
    seen: set = set()
    for part in parts:
        own: set = set()
        for decl in part.declarations:
            if isinstance(decl, ast.FunctionDefinition) or decl.span.expansion is not None:
                continue
            end = _statement_end(part.text, decl.span)
            text = part.text[decl.span.start:end]
            if "#" in text:
                continue  # a directive inside the declaration: left as written
            if isinstance(decl, ast.VariableDeclaration) and decl.declarators \
                    and decl.type.specifier.struct is None:
                own.update(_drop_repeated_declarators(part, decl, end, seen))
                continue
            key = declaration_key(text)
            if key in seen:
                part.delete(decl.span.start, end)
            own.add(key)
        seen |= own


def _drop_repeated_declarators(part: _Part, decl: ast.VariableDeclaration, end: int, seen: set) -> list:
    """Per declared name: ``uniform vec4 a, b;`` after ``uniform vec4 a;``
    keeps ``uniform vec4 b;``.  Returns the keys of the declaration."""
    kind = declaration_key(part.text[decl.type.span.start:decl.type.span.end])
    keys = [(kind, declaration_key(part.text[d.span.start:d.span.end])) for d in decl.declarators]
    kept = [d for d, key in zip(decl.declarators, keys) if key not in seen]
    if len(kept) == len(keys):
        return keys
    if not kept:
        part.delete(decl.span.start, end)
        return keys
    if any(d.span.expansion is not None for d in decl.declarators) or part.has_edits_in(decl.span.start, end):
        return keys  # left whole: the front end reports the redeclaration
    names = ", ".join(part.text[d.span.start:d.span.end] for d in kept)
    part.replace(decl.span.start, end, f"{part.text[decl.type.span.start:decl.type.span.end]} {names};")
    return keys


def _isolate_macros(parts: list[_Part]) -> None:
    for part in parts[:-1]:
        names = list(dict.fromkeys(_DEFINE.findall(part.text)))
        if names:
            head = "" if part.text.endswith("\n") else "\n"
            part.replace(len(part.text), len(part.text), head + "".join(f"#undef {n}\n" for n in names))


def _build(parts: list[_Part], merged: MergedStage) -> None:
    out: list[str] = []
    length = 0

    def emit(text: str, part: int, orig: int, copied: bool) -> None:
        nonlocal length
        if not text:
            return
        merged.segments.append(_Segment(length, part, orig, copied))
        out.append(text)
        length += len(text)

    for part in parts:
        if part.index > 0:
            if out and not out[-1].endswith("\n"):
                emit("\n", part.index, 0, False)
            emit(f"\n// merged from {part.name}\n", part.index, 0, False)
        position = 0
        for start, end, text in sorted(part.edits, key=lambda e: (e[0], e[1] > e[0])):
            if start < position:
                raise AssertionError(f"merge edits overlap in {part.name} at {start}")
            emit(part.text[position:start], part.index, position, True)
            emit(text, part.index, start, False)
            position = end
        emit(part.text[position:], part.index, position, True)
    merged.text = "".join(out)


def merge_items(items: list[tuple[str, str, str | None]], read_shader,
                diagnostics: list[Diagnostic]) -> tuple[list[tuple[str, str, str | None]], list[MergedStage]]:
    """``items`` with the shaders of each stage that has several replaced by
    one merged item (where the first of them was); a stage that cannot be
    merged is reported (M012) and left as it was."""
    by_stage: dict[str, list[int]] = {}
    for index, (_, _, stage) in enumerate(items):
        if stage is not None:
            by_stage.setdefault(stage, []).append(index)
    replaced: dict[int, tuple[str, str, str] | None] = {}
    merges = []
    taken = {word for _, text, _ in items for word in _IDENTIFIER.findall(text)}
    for stage, indices in by_stage.items():
        if len(indices) < 2:
            continue
        try:
            merged = merge_stage(stage, [(items[i][0], items[i][1]) for i in indices], read_shader, taken)
        except MergeError as error:
            diagnostics.append(Diagnostic("M012", Severity.ERROR, f"cannot merge the {stage} shaders: {error}",
                                          error.span, error.source,
                                          help="merge the shaders of this stage into one source by hand"))
            continue
        if merged is None:
            continue
        merges.append(merged)
        replaced[indices[0]] = (merged.name, merged.text, stage)
        for i in indices[1:]:
            replaced[i] = None
    out = []
    for index, item in enumerate(items):
        if index not in replaced:
            out.append(item)
        elif replaced[index] is not None:
            out.append(replaced[index])
    return out, merges
