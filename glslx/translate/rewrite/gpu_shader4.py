"""GL_EXT_gpu_shader4's spellings -> the core language (GLSL 1.30+, ES 3.00).

GLSL 1.30 made the extension's integer support core under other names:

* "unsigned int" is ``uint`` (GLSL 1.30 §4.1.3 "uint"; ``unsigned`` stays
  reserved there), every type specifier of it, constructors included;
* ``truncate`` is ``trunc`` (GLSL 1.30 §8.3 "genType trunc (genType x)");
* a fragment shader's ``varying out`` is a plain ``out`` (GLSL 1.30 §4.3.6:
  "Fragment outputs ... are declared with the out storage qualifier"),
  bound to a draw buffer as before with glBindFragDataLocation (the core
  name of glBindFragDataLocationEXT), so the manifest lists each as a
  fragment output without a location; ES 3.00 §4.3.6 has no such API and
  wants "layout(location)" on each of several outputs (M004 there);
* ``flat``/``noperspective varying`` follow :mod:`.varyings` (``flat out`` /
  ``flat in``), an interpolation qualifier moved before ``centroid`` (GLSL
  1.30 §4.7 orders "interpolation" before "storage"); the lookups are
  :mod:`.texture_calls`'.

ES 3.00 lacks ``noperspective`` (§3.7 reserves it) and the fragment input
``gl_PrimitiveID``: M004.
"""

from __future__ import annotations

import re

from ...ast import nodes as ast
from ...source import Span
from ..context import ProgramContext, StageContext
from ..manifest import InterfaceEntry

EXTENSION = "GL_EXT_gpu_shader4"
_UNSIGNED_INT = re.compile(r"unsigned(?:\s|/\*.*?\*/|//[^\n]*\n)*int\b", re.S)


def is_varying_out(decl: ast.Declaration, stage: str) -> bool:
    """A fragment ``varying out`` declaration (only GL_EXT_gpu_shader4 allows it)."""
    return (stage == "fragment" and isinstance(decl, ast.VariableDeclaration)
            and "varying" in decl.type.words and "out" in decl.type.words)


def gpu_shader4(stage: StageContext, program: ProgramContext) -> None:
    if EXTENSION not in stage.analysis.extensions:
        return
    _unsigned_int(stage)
    _truncate(stage)
    if stage.stage == "fragment":
        _varying_outs(stage, program)
        primitive = stage.builtin("gl_PrimitiveID")
        if primitive is not None and not program.target.HAS_FRAGMENT_PRIMITIVE_ID:
            stage.error("M004", primitive.uses[0].span, f"`gl_PrimitiveID`: {program.target.name} has no "
                        "primitive index in fragment shaders")
    _interpolation_first(stage)
    if not program.target.HAS_NOPERSPECTIVE:
        for q in stage.nodes(ast.Qualifier):
            if q.word == "noperspective":
                stage.error("M004", q.span, f"`noperspective`: {program.target.name} interpolates every "
                            "varying with perspective correction",
                            help="translate for a desktop target, or divide by w in the shaders")


def _interpolation_first(stage: StageContext) -> None:
    """``centroid flat varying`` -> ``flat centroid ...``: the extension takes
    the qualifiers in either order, GLSL 1.30-4.10 §4.7 want "interpolation
    qualifier" before "storage qualifier" (``centroid in`` is one)."""
    for decl in stage.unit.declarations:
        if not isinstance(decl, ast.VariableDeclaration):
            continue
        words = [q for q in decl.type.qualifiers if isinstance(q, ast.Qualifier)]
        centroid = next((q for q in words if q.word == "centroid"), None)
        interp = next((q for q in words if q.word in ("flat", "noperspective")), None)
        if centroid is None or interp is None or interp.span.start < centroid.span.start:
            continue
        if centroid.span.expansion is None and interp.span.expansion is None:
            stage.replace(centroid.span, interp.word)
            stage.replace(interp.span, "centroid")


def _unsigned_int(stage: StageContext) -> None:
    text = stage.text
    # :mod:`.attributes` rewrites `attribute unsigned int a, b;` whole (one
    # declaration per name), spelling the type `uint` itself.
    split = {id(d.type.specifier) for d in stage.unit.declarations
             if isinstance(d, ast.VariableDeclaration) and "attribute" in d.type.words and len(d.declarators) > 1}
    for spec in stage.nodes(ast.TypeSpecifier):
        if spec.name != "unsigned int" or spec.span.expansion is not None or id(spec) in split:
            continue
        m = _UNSIGNED_INT.match(text, spec.span.start)
        if m is not None:
            stage.replace(Span(m.start(), m.end()), "uint")


def _truncate(stage: StageContext) -> None:
    for call in stage.nodes(ast.Call):
        signature = stage.analysis.callee_of.get(call)
        if getattr(signature, "name", None) == "truncate" and getattr(signature.row, "extension", None) == EXTENSION:
            stage.replace(call.callee.span, "trunc", token="truncate")
    stage.token("truncate", "trunc")


def _plain_out(decl: ast.Declaration) -> bool:
    """A global ``out`` of a legacy fragment shader, which the checker takes
    as ``varying out`` under the extension (as Mesa does)."""
    return isinstance(decl, ast.VariableDeclaration) and "out" in decl.type.words \
        and "varying" not in decl.type.words


def _varying_outs(stage: StageContext, program: ProgramContext) -> None:
    declarations = [d for d in stage.unit.declarations
                    if is_varying_out(d, stage.stage) or (not stage.language.MODERN and _plain_out(d))]
    names = [declarator for d in declarations for declarator in d.declarators]
    if len(names) > 1 and not program.target.BINDS_FRAG_DATA_LOCATION:
        stage.error("M004", declarations[0].span, f"{len(names)} `varying out` outputs: {program.target.name} "
                    "needs a layout(location) for each and has no glBindFragDataLocation",
                    help="translate for a desktop target, or give each output a location by hand")
        return
    renamed = {e.old: e.new for e in program.renamed}
    for decl in declarations:
        for q in decl.type.qualifiers:
            if isinstance(q, ast.Qualifier) and q.word == "varying":
                end = q.span.end
                while end < len(stage.text) and stage.text[end] in " \t":
                    end += 1
                stage.replace(Span(q.span.start, end) if q.span.expansion is None else q.span, "")
        for declarator in decl.declarators:
            symbol = stage.analysis.symbol_of.get(declarator)
            entry = InterfaceEntry(name=renamed.get(declarator.name, declarator.name), kind="output",
                                   type=str(symbol.type) if symbol else None,
                                   legacy="fragment output (GL_EXT_gpu_shader4 `varying out`): bind its draw "
                                          "buffer with glBindFragDataLocation, as with glBindFragDataLocationEXT")
            stage.add_interface("output", entry)
            if all(e.name != entry.name for e in program.fragment_outputs):
                program.fragment_outputs.append(entry)
