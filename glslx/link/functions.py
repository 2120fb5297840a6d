"""Functions across the shaders of one stage.

GLSL 1.10 §2.1: shaders of one stage are linked into one executable, so a
function may be declared (prototyped) in one shader and defined in another
(piglit ``access-builtin-global-from-fn-unknown-to-main``).  GLSL 1.10 §6.1:
"All functions must be either declared with a prototype or defined with a
body before they are called" and "A shader must contain a function named
main" -- per stage, Mesa reports "vertex shader lacks `main'" at link time.
Mesa also rejects a function defined in two shaders of a stage ("function
... is multiply defined") and a call, reachable from ``main``, to a function
no shader defines ("unresolved reference to function").

GLSL 1.10 §6.1: "If a built-in function is redeclared in a shader (i.e. a
prototype is visible) before a call to it, then the linker will only
attempt to resolve that call within the set of shaders that are linked with
it" (piglit ``override-builtin-*``): such a call resolves to a user
function, which must then be defined in the stage.
"""

from __future__ import annotations

from ..diagnostics import Diagnostic
from ..frontend import FrontEnd
from ..source import Span
from .report import error, label, start_of
from .type_match import same_type

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:  # the program model imports the link checks
    from typing import Optional

    from ..program import Program


def check_functions(program: Program) -> list[Diagnostic]:
    found: list[Diagnostic] = []
    for stage in program.stages:
        shaders = program.shaders_of(stage)
        found += _main_present(stage, shaders)
        if len(shaders) > 1:
            found += _defined_twice(shaders)
        found += _unresolved(shaders)
    return found


def _main_present(stage: str, shaders: list[FrontEnd]) -> list[Diagnostic]:
    if any(s.analysis.main is not None for s in shaders):
        return []
    first = shaders[0]
    others = [label(s, Span(0, 0), f"another {stage} shader, no `main` either") for s in shaders[1:]]
    return [error(
        "L030", first, Span(0, 0),
        f"the {stage} stage has no `main` function",
        labels=others,
        help=f"define `void main()` in one of the {stage} shaders of the program",
    )]


def _definitions(shaders: list[FrontEnd]):
    for shader in shaders:
        for function in shader.analysis.functions:
            if function.definition is not None:
                yield shader, function


def _same_signature(a, b) -> bool:
    return a.name == b.name and len(a.parameters) == len(b.parameters) and all(
        same_type(x.type, y.type) for x, y in zip(a.parameters, b.parameters))


def _defined_twice(shaders: list[FrontEnd]) -> list[Diagnostic]:
    seen: list[tuple[FrontEnd, object]] = []
    found = []
    for shader, function in _definitions(shaders):
        earlier = next(((s, f) for s, f in seen if s is not shader and _same_signature(f, function)), None)
        if earlier is None:
            seen.append((shader, function))
            continue
        first_shader, first = earlier
        found.append(error(
            "L031", shader, function.definition.prototype.name_span,
            f"`{function.signature}` is defined in two shaders of the {shader.stage or 'fragment'} stage",
            labels=[label(first_shader, first.definition.prototype.name_span, "first definition")],
            help="keep one definition; the other shaders need only a prototype",
        ))
    return found


def _find_definition(shaders: list[FrontEnd], function) -> Optional[tuple[FrontEnd, object]]:
    return next(((s, f) for s, f in _definitions(shaders) if _same_signature(f, function)), None)


def _call_span(shader: FrontEnd, caller, callee) -> Optional[Span]:
    analysis = shader.analysis
    for call, target in analysis.callee_of.items():
        if target is callee and analysis.call_sites.get(call) is caller:
            return call.span
    return None


def _unresolved(shaders: list[FrontEnd]) -> list[Diagnostic]:
    """Calls reachable from ``main`` whose callee no shader of the stage defines."""
    roots = [(s, s.analysis.main) for s in shaders if s.analysis.main is not None]
    seen: set[int] = set()
    reported: set[tuple[int, int]] = set()
    found = []
    stack = list(roots)
    while stack:
        shader, function = stack.pop()
        if id(function) in seen:
            continue
        seen.add(id(function))
        for callee in function.calls:
            if callee.definition is not None:
                stack.append((shader, callee))
                continue
            target = _find_definition(shaders, callee)
            if target is not None:
                stack.append(target)
                continue
            key = (id(shader), id(callee))
            if key in reported:
                continue
            reported.add(key)
            span = _call_span(shader, function, callee) or start_of(shader)
            labels = [label(shader, p.name_span, "declared here, defined nowhere") for p in callee.prototypes[:1]]
            found.append(error(
                "L032", shader, span,
                f"`{callee.signature}` is called but no shader of the {shader.stage or 'fragment'} stage defines it",
                labels=labels,
                help=f"define `{callee.name}` in one of the stage's shaders, or add the shader that defines it "
                     "to the program",
            ))
    return found
