"""What the rewrites share: one :class:`StageContext` per shader and one
:class:`ProgramContext` for the whole program.

A rewrite reads the tree and its Analysis and records:

* edits on the original text (:meth:`StageContext.replace`), routed to the
  macro definition and invocation when the text came from a macro (the
  span of an expanded token is the invocation's, so a direct edit there
  would clobber the invocation);
* the spelling of each legacy name in the target (:meth:`StageContext.token`),
  used to rewrite ``#define`` bodies and macro arguments token by token;
* declarations for the header inserted after ``#version``
  (:meth:`StageContext.declare`), helper functions, statements that run
  first in the user's ``main`` (:meth:`StageContext.prologue`) and after it
  (:meth:`StageContext.epilogue`);
* interface entries for the manifest.
"""

from __future__ import annotations

import re
from typing import Optional

from ..ast import nodes as ast
from ..ast.visit import iter_children, walk
from ..diagnostics import Diagnostic, Edit, Severity
from ..records import field, record
from ..source import SourceFile, Span
from .codes import CODES
from .manifest import InterfaceEntry, Merged, Renamed
from .plan import TranslationPlan
from .target import SourceLanguage, Target

#: Order of the generated header: precision, constants, structs, uniforms,
#: inputs, outputs, private globals.
RANKS = {"precision": 0, "const": 1, "struct": 2, "uniform": 3, "in": 4, "out": 5, "global": 6,
         # a geometry shader's `layout(triangles) in;` / `layout(...) out;`
         "layout": 3.5}


@record(eq=False)
class StageContext:
    name: str
    stage: str
    text: str
    front: object  # glslx.frontend.FrontEnd
    program: "ProgramContext"
    generated: bool = False
    edits: list[Edit] = field(default_factory=list)
    #: (rank, line): rank orders the header (see :data:`RANKS`)
    header: list[tuple[int, str]] = field(default_factory=list)
    #: where the header goes, and text before it (an inserted ``#version``)
    header_at: int = 0
    prefix: str = ""
    helpers: list[str] = field(default_factory=list)
    #: statements that run before the user's ``main`` body / after it
    prologue_lines: list[str] = field(default_factory=list)
    epilogue_lines: list[str] = field(default_factory=list)
    tokens: dict[str, str] = field(default_factory=dict)
    regions: set[tuple[int, int]] = field(default_factory=set)
    inputs: list[InterfaceEntry] = field(default_factory=list)
    outputs: list[InterfaceEntry] = field(default_factory=list)
    uniforms: list[InterfaceEntry] = field(default_factory=list)
    #: built-in names a rewrite needs declared although the source does not
    #: name them (``ftransform()`` needs gl_Vertex and the MVP matrix).
    wanted: set[str] = field(default_factory=set)
    #: the edits :func:`~glslx.translate.finalise.finish` applied, the header
    #: insertion left out (read when configurations are merged)
    body_edits: list[Edit] = field(default_factory=list)
    #: prelude name -> (its SourceFile, the edits in its own text) (:mod:`.preludes`)
    prelude_edits: dict = field(default_factory=dict)
    _parents: Optional[dict] = None

    # -- what the front end found ------------------------------------
    @property
    def unit(self) -> ast.TranslationUnit:
        return self.front.unit

    @property
    def analysis(self):
        return self.front.analysis

    @property
    def pp(self):
        return self.front.preprocessed

    @property
    def source_version(self):
        return self.front.version

    @property
    def language(self) -> SourceLanguage:
        """The flags of the legacy language the shader is written in."""
        return SourceLanguage.of(self.front.version)

    @property
    def target(self) -> Target:
        return self.program.target

    @property
    def source(self) -> SourceFile:
        return self.front.source

    def parent(self, node: ast.Node) -> Optional[ast.Node]:
        if self._parents is None:
            parents: dict = {}
            for n in walk(self.unit):
                for child in iter_children(n):
                    parents[child] = n
            self._parents = parents
        return self._parents.get(node)

    def nodes(self, cls) -> list:
        return [n for n in walk(self.unit) if isinstance(n, cls)]

    def builtin(self, name: str):
        for s in self.analysis.builtin_symbols:
            if s.name == name and s.uses:
                return s
        return None

    def uses(self, name: str) -> bool:
        return self.builtin(name) is not None or name in self.wanted

    # -- recording edits -------------------------------------------------
    def replace(self, span: Span, text: str, *, token: Optional[str] = None) -> None:
        """Replace ``span`` with ``text``.  A span from a macro expansion is
        handled by rewriting the macro's tokens instead: ``token`` (the
        legacy name) must then be mapped with :meth:`token`."""
        if span.expansion is not None:
            outer = span.expansion.chain()[-1]
            self.regions.add((outer.invocation.start, outer.invocation.end))
            return
        self.edits.append(Edit(span, text))

    def token(self, name: str, text: str) -> None:
        """Spell legacy name ``name`` as ``text`` wherever it appears in a
        macro body or argument."""
        self.tokens.setdefault(name, text)

    def declare(self, line: str, kind: str = "uniform") -> None:
        entry = (RANKS[kind], line)
        if entry not in self.header:
            self.header.append(entry)

    def helper(self, text: str) -> None:
        if text not in self.helpers:
            self.helpers.append(text)

    def epilogue(self, line: str) -> None:
        if line not in self.epilogue_lines:
            self.epilogue_lines.append(line)

    def prologue(self, line: str) -> None:
        """A statement inserted at the start of the user's ``main`` body."""
        self.prologue_lines.append(line)

    def error(self, code: str, span: Span, message: str, help: str | None = None) -> None:
        self.program.diagnostics.append(
            Diagnostic(code, Severity.ERROR, message or CODES[code][1], span, self.source, help=help))

    def warn(self, code: str, span: Span, message: str, help: str | None = None) -> None:
        self.program.diagnostics.append(
            Diagnostic(code, Severity.WARNING, message or CODES[code][1], span, self.source, help=help))

    def add_interface(self, kind: str, entry: InterfaceEntry) -> None:
        table = {"input": self.inputs, "output": self.outputs, "uniform": self.uniforms}[kind]
        if all(e.name != entry.name for e in table):
            table.append(entry)

    # -- helpers -----------------------------------------------------------
    def constant_int(self, node: ast.Expr) -> Optional[int]:
        value = self.analysis.constants.get(node)
        if isinstance(value, bool):
            return None
        if isinstance(value, int):
            return value
        if isinstance(node, ast.IntLiteral):
            return node.value
        return None

    def precision(self, word: str = "highp") -> str:
        """``highp `` for ES targets, else nothing."""
        return f"{word} " if self.target.WRITES_PRECISION else ""

    def slice(self, span: Span) -> str:
        return self.text[span.start:span.end]


@record(eq=False)
class ProgramContext:
    target: Target
    stages: list[StageContext] = field(default_factory=list)
    diagnostics: list[Diagnostic] = field(default_factory=list)
    renamed: list[Renamed] = field(default_factory=list)
    fragment_outputs: list[InterfaceEntry] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    #: what one rewrite computes for the whole program and others read
    plan: TranslationPlan = field(default_factory=TranslationPlan)
    clamp_colors: bool = True
    #: 1D samplers and lookups become 2D textures of height 1
    textures_1d_as_2d: bool = False
    #: manifest entries of the stages whose shaders were merged
    merged: list[Merged] = field(default_factory=list)
    #: the geometry stage's primitive types and vertex count
    #: (:class:`~glslx.geometry_layout.GeometryLayout`; None: assumed)
    geometry_layout: object = None
    _taken: Optional[set[str]] = None

    def of(self, stage: str) -> list[StageContext]:
        return [s for s in self.stages if s.stage == stage]

    def note(self, text: str) -> None:
        if text not in self.notes:
            self.notes.append(text)

    @property
    def taken(self) -> set[str]:
        """Every identifier the user's sources spell (generated names avoid them)."""
        if self._taken is None:
            names: set[str] = set()
            for s in self.stages:
                names.update(_IDENT.findall(s.text))
            self._taken = names
        return self._taken

    def fresh(self, wanted: str) -> str:
        """``wanted`` (a ``glx_`` name), or with a numeric suffix when the
        user's code already spells it; the same answer every time."""
        cache = self.plan.fresh
        if wanted in cache:
            return cache[wanted]
        name, n = wanted, 1
        while name in self.taken or name in cache.values():
            name = f"{wanted}_{n}"
            n += 1
        cache[wanted] = name
        return name


_IDENT = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")
