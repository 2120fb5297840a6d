"""Fixed-function varyings the fragment shader reads and the vertex shader never writes.

GLSL 1.10 §7.6: "The following built-in varying variables are available to
write to in a vertex shader.  A particular one should be written to if any
functionality in a corresponding fragment shader or fixed pipeline uses it
or state derived from it.  Otherwise, behavior is undefined."  And: "The
values in gl_Color and gl_SecondaryColor will be derived automatically by
the GL from gl_FrontColor, gl_BackColor, gl_FrontSecondaryColor, and
gl_BackSecondaryColor based on which face is visible."

Fixed-function vertex processing fills ``gl_TexCoord[i]``, ``gl_Color``,
``gl_SecondaryColor`` and ``gl_FogFragCoord``; once a program has a vertex
shader, that shader must write them itself.  The finding (L007, a warning)
points into the vertex shader, where the fix belongs, with the fragment
read as a label, so a program checked through either file reports it.  A
fragment-only program is fed by fixed function and is not checked.
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..ast.visit import walk
from ..diagnostics import Diagnostic
from .report import label, stage_word, start_of, warning

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:  # the program model imports the link checks
    from typing import Optional

    from ..program import Program

#: Fragment input -> the vertex outputs it is derived from (GLSL 1.10 §7.6).
SOURCES = {
    "gl_TexCoord": ("gl_TexCoord",),
    "gl_Color": ("gl_FrontColor", "gl_BackColor"),
    "gl_SecondaryColor": ("gl_FrontSecondaryColor", "gl_BackSecondaryColor"),
    "gl_FogFragCoord": ("gl_FogFragCoord",),
}
ANY = None  # a write with an index that is not a constant: any element


def _index_of(shader, node: ast.Index) -> Optional[int]:
    value = shader.analysis.constants.get(node.index)
    try:
        return int(value.scalar()) if value is not None else ANY
    except (TypeError, ValueError, AttributeError):
        return ANY


def accesses(shader, names) -> list[tuple[str, object, ast.Identifier, bool, bool]]:
    """``(name, element, identifier, read, written)`` of every use of the
    built-ins ``names``; ``element`` is the constant index of
    ``gl_TexCoord[i]``, ``ANY`` for another index, ``"all"`` for the whole array."""
    uses = {}
    for symbol in shader.analysis.builtin_symbols:
        if symbol.name in names:
            for use in symbol.uses:
                uses[id(use.node)] = use
    if not uses:  # the uses are the analysis's: without one, the tree holds none
        return []
    # One walk: the used identifiers in tree order, and the constant index
    # of each that is the base of an ``Index``.
    indexed = {}
    identifiers = []
    for node in walk(shader.unit):
        if isinstance(node, ast.Index):
            base = node.base
            if isinstance(base, ast.Identifier) and id(base) in uses:
                indexed[id(base)] = _index_of(shader, node)
        elif isinstance(node, ast.Identifier) and id(node) in uses:
            identifiers.append(node)
    found = []
    for node in identifiers:
        use = uses[id(node)]
        element = indexed.get(id(node), "all") if node.name == "gl_TexCoord" else "all"
        found.append((node.name, element, node, use.is_read, use.is_write))
    return found


def _shown(name: str, element) -> str:
    return f"{name}[{element}]" if name == "gl_TexCoord" and isinstance(element, int) else name


def check_builtin_varyings(program: Program) -> list[Diagnostic]:
    vertex, fragment = program.shaders_of("vertex"), program.shaders_of("fragment")
    geometry = program.shaders_of("geometry")
    if geometry:
        # GL_EXT_geometry_shader4: the geometry shader's "varying out vec4
        # gl_FrontColor; ..." feed the fragment stage instead.
        vertex = geometry
    if not vertex or not fragment or program.is_es:
        return []
    written: dict[str, set] = {}
    for shader in vertex:
        outputs = {n for sources in SOURCES.values() for n in sources}
        for name, element, _, _, is_write in accesses(shader, outputs):
            if is_write:
                written.setdefault(name, set()).add(element)
    found: list[Diagnostic] = []
    reported: set = set()
    target = next((s for s in vertex if s.analysis.main is not None), vertex[0])
    for shader in fragment:
        for name, element, node, is_read, _ in accesses(shader, SOURCES):
            if not is_read:
                continue
            elements = set().union(*(written.get(source, set()) for source in SOURCES[name]))
            if elements & {"all", ANY} or element in elements or (element in ("all", ANY) and elements):
                continue
            key = (name, element)
            if key in reported:
                continue
            reported.add(key)
            shown = _shown(name, element)
            sources = " or ".join(f"`{s}`" for s in SOURCES[name])
            write = _shown(SOURCES[name][0], element)
            src = stage_word(target)
            found.append(warning(
                "L007", target, start_of(target),
                f"the fragment shader reads `{shown}`, which the {src} shader never writes "
                f"({sources}): fixed function filled it, a {src} shader does not",
                labels=[label(shader, node.span, "read in the fragment shader")],
                help=f"write `{write} = ...;` in the {src} shader's main() (GLSL 1.10 §7.6: without it "
                     "the value is undefined)",
            ))
    return found
