"""ES 1.00 invariance of the built-in special variables across the stages.

GLSL ES 1.00 §4.6.4 ("Invariance and linkage"): "For the built-in special
variables, gl_FragCoord can only be declared invariant if and only if
gl_Position is declared invariant. Similarly gl_PointCoord can only be
declared invariant if and only if gl_PointSize is declared invariant."

Mesa (and piglit ``glsl-es-1.00/linker/glsl-fcoord-invariant``,
``glsl-pcoord-invariant``) rejects the fragment side made invariant without
the vertex side, and accepts the vertex side alone (``invariant gl_Position``
is the common way to make multi-pass rendering match, and a fragment shader
need not mention gl_FragCoord).  glslx follows that reading: L008 when the
fragment variable is invariant and its vertex source is not.  Desktop GLSL
has no such rule (1.20 §4.6.1 speaks only of varyings).
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..diagnostics import Diagnostic
from ..frontend import FrontEnd
from ..source import Span
from .report import error, label, start_of

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:  # the program model imports the link checks
    from typing import Optional

    from ..program import Program

#: Fragment built-in -> the vertex built-in whose invariance it needs.
PAIRS = (("gl_FragCoord", "gl_Position"), ("gl_PointCoord", "gl_PointSize"))


def check_builtin_invariance(program: Program) -> list[Diagnostic]:
    if not program.is_es:
        return []
    vertex, fragment = program.shaders_of("vertex"), program.shaders_of("fragment")
    if not vertex or not fragment:
        return []
    found: list[Diagnostic] = []
    for frag_name, vert_name in PAIRS:
        frag_decl = _invariant_declaration(fragment, frag_name)
        if frag_decl is None or _invariant_declaration(vertex, vert_name) is not None:
            continue
        shader, span = frag_decl
        found.append(error(
            "L008", shader, span,
            f"`{frag_name}` is declared invariant in the fragment shader but `{vert_name}` is not invariant "
            "in the vertex shader",
            labels=[label(vertex[0], start_of(vertex[0]), f"vertex shader without `invariant {vert_name};`")],
            help=f"add `invariant {vert_name};` to the vertex shader, or drop `invariant {frag_name};` "
                 "(GLSL ES 1.00 §4.6.4)",
        ))
    return found


def _invariant_declaration(shaders: list[FrontEnd], name: str) -> Optional[tuple[FrontEnd, Span]]:
    """Where one of ``shaders`` declares the built-in ``name`` invariant
    (``invariant gl_Position;``), or ``None``.  ``#pragma STDGL invariant(all)``
    makes every output invariant (ES 1.00 §4.6.1) and counts for the vertex
    side."""
    for shader in shaders:
        if shader.unit is None:
            continue
        for declaration in shader.unit.declarations:
            if not isinstance(declaration, ast.QualifierDeclaration):
                continue
            words = [getattr(q, "word", None) for q in declaration.qualifiers]
            if "invariant" not in words:
                continue
            for ident in declaration.names:
                if ident.name == name:
                    return shader, ident.span
        if name in ("gl_Position", "gl_PointSize") and _invariant_all(shader):
            return shader, Span(0, 0)
    return None


def _invariant_all(shader: FrontEnd) -> bool:
    pragmas = shader.preprocessed.pragmas if shader.preprocessed is not None else ()
    return any("".join(p.text.split()) == "STDGLinvariant(all)" for p in pragmas)
