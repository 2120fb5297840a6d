"""Every translation is checked by glslx itself before it is written.

The translated sources are compiled by glslx's own front end in the target
version (the ``#version`` the translation declares must be the target's)
and linked as one program; an error in either is an ``M`` error, so
``glslx translate`` exits 1 and writes nothing.  GLSL 3.30 §2.1 ("The
OpenGL Shading Language"): "a program ... must be linked" before it can
be used, and a program whose stages do not compile or whose interfaces do
not match fails to link, so a translation that would fail there is not a
translation.  Examples caught here: an empty fragment shader (no ``main``:
GLSL 3.30 §7: "each shader ... must have a main"), and an already-modern
fragment shader whose ``in`` variables the generated vertex stage cannot
write (GLSL 3.30 §4.3.4).

The diagnostics point into the translated text (its path ends in
``(translation)``), quote the underlying code and message, and say that
nothing was written.
"""

from __future__ import annotations

from ..diagnostics import Diagnostic, Severity
from ..source import SourceFile, Span
from .target import SourceLanguage

HELP = ("nothing was written; a fragment shader's inputs need the program's own vertex shader (give both "
        "stages), and `glslx check` on the input shows what else it lacks")


def self_check(outputs: list[tuple[str, str, str]], target, options_of=None) -> list[Diagnostic]:
    """M014/M015 errors for the translation ``outputs`` ((name, text, stage)
    of each translated source) in ``target`` (a :class:`~.target.Target`),
    read as the input was (``options_of(name)``: the ``-D`` macros, include
    directories and preludes the engine hands the driver with it)."""
    from ..program import Program

    found: list[Diagnostic] = []
    input_of = {f"{name} (translation)": name for name, _, _ in outputs}
    program = Program.from_sources(
        [(f"{name} (translation)", text, stage) for name, text, stage in outputs],
        options=(lambda path: options_of(input_of[path])) if options_of is not None else None, align=False)
    for (name, _text, _stage), front in zip(outputs, program.shaders):
        source = front.source
        if front.version != target.version:
            found.append(Diagnostic(
                "M014", Severity.ERROR, f"the translation of {name} declares GLSL {front.version or 110}, "
                f"not {target.version}", Span(0, 0), source, help=HELP))
            continue
        errors = [d for d in front.diagnostics if d.is_error]
        if errors:
            first = errors[0]
            found.append(Diagnostic(
                "M014", Severity.ERROR, f"the {target.version} translation of {name} does not compile: "
                f"{first.code} {first.message}", first.span, first.source or source, help=HELP))
    if found:
        return found
    for diagnostic in program.link_diagnostics:
        if diagnostic.is_error:
            found.append(Diagnostic(
                "M015", Severity.ERROR, f"the {target.version} translation does not link: "
                f"{diagnostic.code} {diagnostic.message}", diagnostic.span, diagnostic.source,
                labels=list(diagnostic.labels), help=HELP))
    return found


def already_modern(name: str, version, source: SourceFile) -> Diagnostic | None:
    """A note for an input that already declares a modern version (GLSL
    1.30 or later, ES 3.00 or later): nothing in it is legacy."""
    if version is None or not SourceLanguage.of(version).MODERN:
        return None
    return Diagnostic("M016", Severity.NOTE, f"{name} is already GLSL {version}: nothing to translate",
                      Span(0, 0), source, help="a missing stage is still generated; the program is checked as linked")
