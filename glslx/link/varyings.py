"""The vertex -> fragment interface: user-declared varyings.

GLSL 1.10 §4.3.6 ("Varying"): "varying variables provide the interface
between the vertex shader, the fragment shader, and the fixed functionality
between them ... The vertex shader computes values per vertex (such as color,
texture coordinates, etc.) and writes them to variables declared with the
varying qualifier. ... A fragment shader ... reads the interpolated values.
Only those varying variables used (i.e. read) in the fragment shader must be
declared in the vertex shader; declaring superfluous varying variables in the
vertex shader is permissible."  And: "varying variables ... must have the
same type" in both stages (GLSL 1.20 §4.3.6: "The type and presence of the
invariant qualifiers of varying variables with the same name declared in
linked vertex and fragments shaders must match, otherwise the link command
will fail").

Built-in varyings (``gl_TexCoord``, ``gl_Color`` ...) are not compared: GLSL
1.10 §7.6 lets ``gl_TexCoord`` be redeclared with a different size in each
stage (piglit ``glsl-link-varying-TexCoord``, ``glsl-link-varyings-2``).

From GLSL 1.30 the interface is declared with ``out`` in the vertex
shader and ``in`` in the fragment shader (GLSL 1.30 §4.3.4: "Fragment
shader inputs get per-fragment values, typically interpolated from a
previous stage's outputs"; §4.3.6: the vertex shader's outputs "must match
the input variables" of the fragment shader by name), and the same checks
apply to them; a translation to 330 core is linked this way before it is
written.

The checks run only when the program has both a vertex and a fragment
stage: a fragment-only program is fed by fixed-function vertex processing.
With a geometry stage (GL_EXT_geometry_shader4) the fragment inputs come
from the geometry shader's ``varying out`` variables instead ("varying out
... the geometry shader's outputs ... are interpolated ... and read by the
fragment shader"), and the messages name the geometry shader;
:mod:`.geometry` checks the vertex -> geometry side.
"""

from __future__ import annotations

from ..diagnostics import Diagnostic, Severity
from ..types import ArrayType
from .program import first_write, globals_by_name, paired_inputs, read_but_not_written
from .report import diagnostic, error, label, stage_word, start_of, warning
from .type_match import describe_pair, same_type

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:  # the program model imports the link checks
    from ..program import Program


def check_varyings(program: Program) -> list[Diagnostic]:
    vertex, fragment = program.shaders_of("vertex"), program.shaders_of("fragment")
    geometry = program.shaders_of("geometry")
    if geometry:
        vertex = geometry  # the fragment stage's inputs are the geometry stage's outputs
    if not vertex or not fragment:
        return []
    outputs = _interface(vertex, "out")
    inputs = _interface(fragment, "in")
    found: list[Diagnostic] = []
    for name, frag, writers, declarations, used in paired_inputs(inputs, outputs):
        if writers is None:
            if used:
                found.append(_not_declared(name, frag, vertex))
            continue
        vert = writers[0]
        if not same_type(vert.type, frag.type) and not _sized_by_the_other_stage(vert, frag):
            found.append(_type_mismatch(name, vert, frag))
            continue
        found += _qualifier_mismatches(program, name, vert, frag)
        read = read_but_not_written(declarations, writers)
        if read is not None:
            found.append(_not_written(program, name, vert, *read))
    for name, declarations in outputs.items():
        write = first_write(declarations)
        if write is None:
            continue
        if not any(d.symbol.uses for d in inputs.get(name, [])):
            found.append(_not_read(name, write, inputs.get(name, [None])[0]))
    return found


def _sized_by_the_other_stage(vert, frag) -> bool:
    """A varying array declared without a size in one stage (GLSL 1.10
    §4.1.9: "If an array is indexed with an expression that is not an
    integral constant expression ... then its size must be declared"; one
    indexed only with constants is sized by them) matches the other stage's
    sized array of the same element type when its largest index is within
    that size, as glslang links them ("Implicit size of unsized array
    doesn't match" only past it)."""
    a, b = vert.type, frag.type
    if not (isinstance(a, ArrayType) and isinstance(b, ArrayType)) or (a.size is None) == (b.size is None):
        return False
    if not same_type(a.element, b.element):
        return False
    unsized, size = (vert, b.size) if a.size is None else (frag, a.size)
    largest = unsized.shader.analysis.max_index.get(unsized.symbol)
    return largest is None or largest[0] < size


def _interface(shaders, modern: str) -> dict:
    """The varyings of one side: ``varying`` and, from GLSL 1.30, ``out``
    (vertex) or ``in`` (fragment) globals, by name."""
    table = globals_by_name(shaders, "varying")
    if modern == "out":  # a geometry shader's `varying in` inputs are no outputs
        table = {name: kept for name, declared in table.items()
                 if (kept := [d for d in declared if "in" not in d.qualifiers])}
    for name, declarations in globals_by_name(shaders, modern).items():
        table.setdefault(name, []).extend(declarations)
    return table


def _not_declared(name, frag, vertex) -> Diagnostic:
    """The fix belongs in the vertex shader, so a label points into it (at
    ``main``): a program checked through the vertex file alone reports it."""
    use = frag.symbol.uses[0]
    shader = next((s for s in vertex if s.analysis.main is not None), vertex[0])
    src = stage_word(shader)
    qualifier = "varying out" if src == "geometry" else ('out' if frag.symbol.storage == 'in' else 'varying')
    return error(
        "L001", frag.shader, use.span,
        f"varying `{name}` is read by the fragment shader but not declared in the {src} shader",
        labels=[label(frag.shader, frag.span, "fragment declaration"),
                label(shader, start_of(shader), f"declare and write `{name}` in this {src} shader")],
        help=f"declare `{qualifier} {frag.type} {name};` in the {src} "
             "shader and assign it there "
             f"(GLSL 1.10 §4.3.6: varyings read in the fragment shader must be declared in the {src} shader)",
    )


def _type_mismatch(name, vert, frag) -> Diagnostic:
    vert_type, frag_type = describe_pair(vert.type, frag.type)
    src = stage_word(vert.shader)
    return error(
        "L002", frag.shader, frag.span,
        f"varying `{name}` is {vert_type} in the {src} shader, {frag_type} in the fragment shader",
        labels=[label(vert.shader, vert.span, f"{src} declaration ({vert_type})")],
        help="declare the varying with the same type and array size in both stages",
    )


def _qualifier_mismatches(program, name, vert, frag) -> list[Diagnostic]:
    """GLSL 1.20 §4.6.1: "For variables leaving one shader and coming into
    another shader, the invariant keyword has to be used in both shaders, or
    a link error will result." (ES 1.00 §4.6.1 says the same.)  ``centroid``
    (GLSL 1.20 §4.3.6) must match as well: a varying is sampled either at
    the pixel centre or inside the primitive, not both.

    From GLSL ES 3.00 and GLSL 4.30 on "only outputs can be declared as
    invariant, an invariant output from one shader stage will still match an
    input of a subsequent stage without the input being declared as
    invariant" (ES 3.00 §4.6.1, 4.30 §4.6.1): ``invariant`` need not match."""
    found = []
    version = program.version
    outputs_only = version is not None and (version.is_es and version.number >= 300
                                            or version.is_desktop and version.number >= 430)
    for word, code in (("invariant", "L005"), ("centroid", "L006")):
        in_vert, in_frag = word in vert.qualifiers, word in frag.qualifiers
        if in_vert == in_frag or (word == "invariant" and outputs_only):
            continue
        src = stage_word(vert.shader)
        where, missing = (src, "fragment") if in_vert else ("fragment", src)
        found.append(error(
            code, frag.shader, frag.span,
            f"varying `{name}` is `{word}` in the {where} shader but not in the {missing} shader",
            labels=[label(vert.shader, vert.span, f"{src} declaration" + (f" (`{word}`)" if in_vert else f" (not `{word}`)"))],
            help=f"use `{word}` on both declarations of `{name}`, or on neither",
        ))
    return found


def _not_written(program, name, vert, frag, use) -> Diagnostic:
    """GLSL 1.20 §4.3.6: "Only those varying variables used (i.e. read) in
    the fragment shader executable must be written to by the vertex shader
    executable."  Mesa makes reading an unwritten varying a link error for
    GLSL 1.10/1.20 (piglit ``varying-read-but-not-written``); in ES 1.00 the
    value is only undefined, so it is a warning there, and so it is from
    GLSL 1.30 on (``in``/``out``), where Mesa and glslangValidator link such
    a program and the input's value is undefined."""
    version = program.version
    modern = version is not None and version.is_desktop and version.number >= 130
    severity = Severity.WARNING if program.is_es or modern else Severity.ERROR
    src = stage_word(vert.shader)
    return diagnostic(
        "L003", severity, frag.shader, use.span,
        f"varying `{name}` is read by the fragment shader but never written by the {src} shader",
        labels=[label(vert.shader, vert.span, f"{src} declaration, never assigned")],
        help=f"assign `{name}` in the {src} shader's `main` (its value is undefined otherwise)",
    )


def _not_read(name, write, frag) -> Diagnostic:
    vert, use = write
    labels = [label(frag.shader, frag.span, "fragment declaration, never read")] if frag is not None else []
    where = "declares but never reads it" if frag is not None else "does not declare it"
    return warning(
        "L004", vert.shader, use.span,
        f"varying `{name}` is written by the {stage_word(vert.shader)} shader but the fragment shader {where}",
        labels=labels,
        help="remove the varying, or read it in the fragment shader; an unused varying still takes "
             "interpolator slots (gl_MaxVaryingFloats)",
    )
