"""Default precision for ES targets.

GLSL ES 3.00 §4.5.4: "The fragment language has no default precision
qualifier for floating point types."  and "The vertex and fragment languages
have no default precision for sampler3D, samplerCubeShadow, sampler2DShadow,
sampler2DArray, sampler2DArrayShadow" and the integer sampler types.  A
desktop shader has no precision statements, so the header gets them (the
user's own ``precision`` statements, later in the text, still win).
"""

from __future__ import annotations

import re

from ..context import ProgramContext, StageContext

_NO_DEFAULT = ("sampler3D", "samplerCubeShadow", "sampler2DShadow", "sampler2DArray", "sampler2DArrayShadow",
               "isampler2D", "isampler3D", "isamplerCube", "isampler2DArray",
               "usampler2D", "usampler3D", "usamplerCube", "usampler2DArray")


def precision_defaults(stage: StageContext, program: ProgramContext) -> None:
    if not program.target.NEEDS_DEFAULT_PRECISION:
        return
    if stage.language.MODERN_ES:
        return  # already a modern ES shader: its precision is its own
    if stage.stage == "fragment":
        stage.declare("precision highp float;", "precision")
        # the vertex default is highp int: uniforms shared by both stages
        # must agree (GLSL ES 3.00 §4.5.3)
        stage.declare("precision highp int;", "precision")
    words = set(re.findall(r"\w+", stage.text))
    if program.textures_1d_as_2d:  # a 1D sampler becomes its 2D one (textures_1d)
        from .textures_1d import SAMPLERS
        words |= {SAMPLERS[w] for w in words & set(SAMPLERS)}
    for sampler in _NO_DEFAULT:
        if sampler in words:
            stage.declare(f"precision highp {sampler};", "precision")
