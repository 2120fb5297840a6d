"""Legacy texture lookups -> the overloaded modern functions.

GLSL 1.30 §8.7: "The texture lookup functions ... texture1D, texture2D ...
are deprecated" in favour of ``texture textureProj textureLod
textureProjLod textureGrad textureProjGrad``, which take the same arguments
in the same order (bias included, GLSL 1.30 §8.7 "[, float bias]").  So
``texture2DProjLod`` -> ``textureProjLod`` and so on, a rename of the callee.

``shadow1D/2D*`` return ``vec4`` in GLSL 1.10 §8.7, the depth comparison
result expanded by GL_DEPTH_TEXTURE_MODE, whose default GL_LUMINANCE gives
(r, r, r, 1) (GL 2.1 §3.8.14, table 3.20); the modern shadow lookups return
the float r.  The translation calls a helper ``vec4 glx_shadow2D(...)`` that
returns ``vec4(vec3(r), 1.0)``, the default mode (the manifest says so).
The ES ``shadow2DEXT`` returns float already and is only renamed.  1D
lookups on 2D textures of height 1 are :mod:`.textures_1d`'s.

Extensions map the same way: ARB_texture_rectangle's ``texture2DRect*`` and
``shadow2DRect*`` become ``texture*`` on the core ``sampler2DRect`` types
(GLSL 1.40 §8.7), ARB_shader_texture_lod's ``*GradARB`` and
EXT_shader_texture_lod's ``*LodEXT`` / ``*GradEXT`` the core ``*Lod`` /
``*Grad`` forms, EXT_texture_array's ``texture1DArray*``,
``texture2DArray*``, ``shadow1DArray*``, ``shadow2DArray`` the overloaded
lookups on the core array samplers (GLSL 1.30 §4.1.7 "sampler1DArray ...
sampler2DArrayShadow").  GL_EXT_gpu_shader4's names map the same way:
``texture2DOffset`` -> ``textureOffset``, ``texture2DProjGradOffset`` ->
``textureProjGradOffset``, ``shadow2DLodOffset`` -> ``textureLodOffset``
(GLSL 1.30 §8.7 has every ``...Offset`` form, the offset before a bias as in
the extension), ``texelFetch2D[Offset]`` -> ``texelFetch[Offset]`` and
``textureSize2D`` -> ``textureSize`` ("ivec2 textureSize(sampler2D sampler,
int lod)"); the integer-sampler overloads are the core ``gsampler`` ones.
A target without the texture kind (ES 3.00: no rectangle, 1D array or
buffer textures) gets M004.
"""

from __future__ import annotations

import re

from ...ast import nodes as ast
from ...builtins.functions import lookup_functions
from ...builtins.signatures import FunctionSignature
from ...source import Span
from ..context import ProgramContext, StageContext

LEGACY = re.compile(r"^(texture|shadow)(1DArray|2DArray|1D|2D|3D|Cube|2DRect)(Proj)?(Lod|Grad)?(Offset)?(ARB|EXT)?$")
#: GL_EXT_gpu_shader4's texel fetches and size queries, named by dimension.
FETCH = re.compile(r"^(texelFetch|textureSize)(1DArray|2DArray|1D|2D|3D|Cube|2DRect|Buffer)(Offset)?$")


def _match(name: str):
    """(family, dimension, modern name) of a legacy lookup name, or None."""
    m = LEGACY.match(name)
    if m is not None:
        return m.group(1), m.group(2), "texture" + "".join(m.group(i) or "" for i in (3, 4, 5))
    m = FETCH.match(name)
    if m is not None:
        return m.group(1), m.group(2), m.group(1) + (m.group(3) or "")
    return None


def modern_name(name: str) -> str | None:
    found = _match(name)
    return None if found is None else found[2]


def texture_calls(stage: StageContext, program: ProgramContext) -> None:
    target = program.target
    for call in stage.nodes(ast.Call):
        signature = stage.analysis.callee_of.get(call)
        if not isinstance(signature, FunctionSignature):
            continue
        found = _match(signature.name)
        if found is None:
            continue
        family, dim, modern = found
        if dim == "1D" and program.textures_1d_as_2d:
            if family in ("texture", "shadow") and "Offset" not in signature.name:
                continue  # see textures_1d
            stage.error("M004", call.callee.span, f"`{signature.name}`: no 2D form of this 1D lookup")
            continue
        if dim == "1D" and not target.HAS_TEXTURE_1D:
            stage.error("M004", call.callee.span, f"`{signature.name}`: {target.name} has no 1D textures")
            continue
        if dim == "2DRect" and not target.HAS_TEXTURE_RECT:
            stage.error("M004", call.callee.span, f"`{signature.name}`: {target.name} has no rectangle textures")
            continue
        if dim == "1DArray" and not target.HAS_TEXTURE_1D_ARRAY:
            stage.error("M004", call.callee.span, f"`{signature.name}`: {target.name} has no 1D array textures")
            continue
        if dim == "Buffer" and not target.HAS_TEXTURE_BUFFER:
            stage.error("M004", call.callee.span, f"`{signature.name}`: {target.name} has no buffer textures")
            continue
        if not _target_has(stage, target, modern, signature):
            args = ", ".join(str(p.type) for p in signature.params)
            stage.error("M004", call.callee.span, f"`{signature.name}`: {target.name} has no `{modern}({args})`",
                        help="translate for a later target, or rewrite the lookup")
            continue
        if family == "shadow" and str(signature.return_type) == "vec4":
            if "Offset" in signature.name and call.span.expansion is None:
                # the offset must stay a constant expression (GLSL 1.30 §8.7),
                # so no helper can take it as a parameter: widen in place
                stage.replace(call.callee.span, f"vec4(vec3({modern}", token=signature.name)
                stage.replace(Span(call.span.end, call.span.end), "), 1.0)")
                program.note(f"{signature.name} returns vec4(r, r, r, 1): GL_DEPTH_TEXTURE_MODE GL_LUMINANCE "
                             "(the default)")
                continue
            modern = _shadow_helper(stage, program, signature, modern)
        stage.replace(call.callee.span, modern, token=signature.name)
        stage.token(signature.name, modern)


def _target_has(stage: StageContext, target, modern: str, signature: FunctionSignature) -> bool:
    """Whether the target has the core overload a lookup becomes (GLSL 1.30
    lacks some of GL_EXT_gpu_shader4's, such as ``textureOffset`` on
    ``sampler2DArrayShadow``, which GLSL 4.30 adds)."""
    wanted = signature.param_types
    extensions = [target.EXTERNAL_IMAGE_EXTENSION] if target.EXTERNAL_IMAGE_EXTENSION else []
    return any(s.param_types == wanted for s in lookup_functions(modern, target.version, stage.stage, extensions))


def _shadow_helper(stage: StageContext, program: ProgramContext, signature: FunctionSignature, modern: str) -> str:
    name = program.fresh("glx_" + re.sub(r"(ARB|EXT)$", "", signature.name))
    params = ", ".join(f"{p.type} p{i}" for i, p in enumerate(signature.params))
    args = ", ".join(f"p{i}" for i in range(len(signature.params)))
    stage.helper(f"vec4 {name}({params})\n{{\n    return vec4(vec3({modern}({args})), 1.0);\n}}\n")
    program.note(f"{signature.name} returns vec4(r, r, r, 1): GL_DEPTH_TEXTURE_MODE GL_LUMINANCE (the default)")
    return name


def register_renames(stage: StageContext, program: ProgramContext) -> None:
    """Legacy lookup names that need no declaration are spelled in the target
    wherever they appear (macro bodies, inactive branches)."""
    for kind in ("1D", "2D", "3D", "Cube", "2DRect", "1DArray", "2DArray"):
        if kind == "1D" and (program.textures_1d_as_2d or not program.target.HAS_TEXTURE_1D) \
                or kind == "2DRect" and not program.target.HAS_TEXTURE_RECT \
                or kind == "1DArray" and not program.target.HAS_TEXTURE_1D_ARRAY:
            continue
        for proj in ("", "Proj"):
            for lod in ("", "Lod", "Grad"):
                for ext in ("", "ARB", "EXT"):
                    legacy = f"texture{kind}{proj}{lod}{ext}"
                    stage.token(legacy, modern_name(legacy))
                if "GL_EXT_gpu_shader4" in stage.analysis.extensions:
                    legacy = f"texture{kind}{proj}{lod}Offset"
                    stage.token(legacy, modern_name(legacy))
        if "GL_EXT_gpu_shader4" in stage.analysis.extensions:
            for family in ("texelFetch", "textureSize"):
                stage.token(f"{family}{kind}", family)
            stage.token(f"texelFetch{kind}Offset", "texelFetchOffset")
