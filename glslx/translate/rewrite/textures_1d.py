"""1D textures as 2D textures of height 1.

GLSL ES 3.00 has no 1D textures (its §4.1 sampler types start at
``sampler2D``), and an application API may have no 1D texture object
(moderngl), so ``sampler1D`` becomes ``sampler2D`` and ``sampler1DShadow``
``sampler2DShadow`` (declarations, struct members, parameters) and each 1D
lookup calls a helper that samples the 2D texture in the middle of its one
row, t = 0.5:

* ``texture1D(s, x [, bias])`` -> ``texture(s, vec2(x, 0.5) [, bias])``;
  ``texture1DLod`` -> ``textureLod`` likewise;
* ``texture1DProj(s, p [, bias])`` with ``p`` a vec2 (s, q) or vec4
  (s, _, _, q): the projective forms divide the coordinate by its last
  component (GLSL 1.10 §8.7); the 2D lookup divides (s, t) by q, so t is
  0.5 q: ``textureProj(s, vec3(p.x, 0.5 * p.q, p.q))``;
* ``shadow1D(s, p)`` takes s from the 1st component and the reference
  depth from the 3rd (GLSL 1.10 §8.7), so ``texture(s, vec3(p.x, 0.5,
  p.z))``; ``shadow1DProj`` divides by the 4th:
  ``textureProj(s, vec4(p.x, 0.5 * p.w, p.z, p.w))``; the result stays the
  legacy ``vec4(r, r, r, 1)`` (see :mod:`.texture_calls`);
* the ``Grad`` forms give the 2D lookup the derivative (d, 0).

An application binds the 1D texture's texels as a width x 1 2D texture
(same filtering and wrap in s; with one row and t = 0.5 the wrap in t
never matters): the manifest marks each such sampler uniform with
``declared`` (the legacy type) and ``texture`` ("2D, height 1").
"""

from __future__ import annotations

import re

from ...ast import nodes as ast
from ...builtins.functions import lookup_functions
from ...builtins.signatures import FunctionSignature
from ...types import ArrayType, StructType
from ..context import ProgramContext, StageContext
from ..manifest import InterfaceEntry
from .texture_calls import LEGACY, modern_name

SAMPLERS = {"sampler1D": "sampler2D", "sampler1DShadow": "sampler2DShadow",
            # GL_EXT_gpu_shader4's integer 1D samplers, as the float one
            "isampler1D": "isampler2D", "usampler1D": "usampler2D"}
TEXTURE_NOTE = "2D, height 1"
_COMMENTS = re.compile(r"//[^\n]*|/\*.*?(?:\*/|$)", re.S)


def is_1d_lookup(name: str) -> bool:
    m = LEGACY.match(name)
    # GL_EXT_gpu_shader4's Offset forms take a 1D offset: no 2D helper (M004)
    return m is not None and m.group(2) == "1D" and m.group(5) is None


def _coordinate(shadow: bool, proj: bool, kind: str) -> str:
    """The 2D coordinate for legacy coordinate ``p1`` of type ``kind``."""
    if shadow:
        return "vec4(p1.x, 0.5 * p1.w, p1.z, p1.w)" if proj else "vec3(p1.x, 0.5, p1.z)"
    if not proj:
        return "vec2(p1, 0.5)"
    q = "p1.y" if kind == "vec2" else "p1.w"
    return f"vec3(p1.x, 0.5 * {q}, {q})"


def helper_text(signature: FunctionSignature, name: str) -> str:
    """The helper that does ``signature``'s 1D lookup on a 2D texture."""
    m = LEGACY.match(signature.name)
    shadow, proj, grad = m.group(1) == "shadow", bool(m.group(3)), m.group(4) == "Grad"
    types = [str(p.type) for p in signature.params]
    params = ", ".join(f"{SAMPLERS.get(t, t)} p{i}" for i, t in enumerate(types))
    args = ["p0", _coordinate(shadow, proj, types[1])]
    for i in range(2, len(types)):
        args.append(f"vec2(p{i}, 0.0)" if grad else f"p{i}")
    call = f"{modern_name(signature.name)}({', '.join(args)})"
    if shadow and str(signature.return_type) == "vec4":
        call = f"vec4(vec3({call}), 1.0)"
    return f"{signature.return_type} {name}({params})\n{{\n    return {call};\n}}\n"


def _helper(stage: StageContext, program: ProgramContext, signature: FunctionSignature) -> str:
    name = program.fresh("glx_" + re.sub(r"(ARB|EXT)$", "", signature.name))
    stage.helper(helper_text(signature, name))
    if signature.name.startswith("shadow"):
        program.note(f"{signature.name} returns vec4(r, r, r, 1): GL_DEPTH_TEXTURE_MODE GL_LUMINANCE (the default)")
    return name


def textures_1d(stage: StageContext, program: ProgramContext) -> None:
    if not program.textures_1d_as_2d:
        return
    found = False
    for spec in stage.nodes(ast.TypeSpecifier):
        new = SAMPLERS.get(spec.name)
        if new is None:
            continue
        found = True
        stage.replace(spec.span, stage.slice(spec.span).replace(spec.name, new, 1), token=spec.name)
        stage.token(spec.name, new)
        if new == "sampler2DShadow" and program.target.NEEDS_DEFAULT_PRECISION:
            # GLSL ES 3.00 §4.5.4: sampler2DShadow has no default precision
            stage.declare("precision highp sampler2DShadow;", "precision")
    called = set()
    for call in stage.nodes(ast.Call):
        signature = stage.analysis.callee_of.get(call)
        if not isinstance(signature, FunctionSignature) or not is_1d_lookup(signature.name):
            continue
        found = True
        name = _helper(stage, program, signature)
        called.add(signature.name)
        stage.replace(call.callee.span, name, token=signature.name)
        stage.token(signature.name, name)
    # names in text the preprocessor skipped or never expanded: every
    # overload, so that the branch is translated (see finalise)
    code = _COMMENTS.sub(" ", stage.text)
    for word in sorted(set(re.findall(r"[A-Za-z_][A-Za-z_0-9]*", code)) - called):
        if word in SAMPLERS:
            stage.token(word, SAMPLERS[word])
        elif is_1d_lookup(word):
            signatures = lookup_functions(word, stage.source_version, stage.stage,
                                          extensions=stage.analysis.extensions)
            for signature in signatures:
                stage.token(word, _helper(stage, program, signature))
    if found:
        _record_samplers(stage, program)
        program.note("1D textures are 2D textures of height 1: bind each sampler marked "
                     f"`texture: {TEXTURE_NOTE}` to the 1D texture's texels as a width x 1 2D texture "
                     "(lookups read t = 0.5)")


def _sampler_paths(t, path: str):
    """(path, type) of every 1D sampler in a value of type ``t``."""
    if isinstance(t, ArrayType):
        if isinstance(t.element, StructType):
            yield from _sampler_paths(t.element, f"{path}[i]")
        elif str(t.element) in SAMPLERS:
            yield path, t
        return
    if isinstance(t, StructType):
        for f in t.fields:
            yield from _sampler_paths(f.type, f"{path}.{f.name}")
        return
    if str(t) in SAMPLERS:
        yield path, t


def _record_samplers(stage: StageContext, program: ProgramContext) -> None:
    renamed = {e.old: e.new for e in program.renamed}
    for symbol in stage.analysis.user_globals("uniform"):
        for path, t in _sampler_paths(symbol.type, renamed.get(symbol.name, symbol.name)):
            declared = str(t)
            new = declared.replace("sampler1D", "sampler2D", 1)
            stage.add_interface("uniform", InterfaceEntry(name=path, kind="uniform", type=new, declared=declared,
                                            texture=TEXTURE_NOTE))
