"""``gl_FragColor`` / ``gl_FragData[n]`` -> declared fragment outputs.

GLSL 1.30 §7.2: gl_FragColor and gl_FragData are deprecated (gone from core
in 1.40; ES 3.00 has neither); GLSL 3.30 §4.3.8.2: "layout(location = 3)
out vec4 color;" binds an output to draw buffer 3.  So gl_FragColor becomes
``layout(location = 0) out vec4 glx_FragColor`` and ``gl_FragData[n]`` (a
constant n) ``layout(location = n) out vec4 glx_FragData<n>``; a dynamic
index or a use inside a macro keeps an array ``glx_FragData[N]``.  GLSL 1.10
§7.2: gl_FragColor is written to every draw buffer; the translation writes
draw buffer 0 only (noted in the manifest).  ES targets: GLSL ES 1.00 §7.2
declares "mediump vec4 gl_FragColor", which the output keeps (highp for a
desktop source).  ``gl_FragDepthEXT`` (GL_EXT_frag_depth) -> gl_FragDepth.
"""

from __future__ import annotations

from ...ast import nodes as ast
from ...builtins.constants import constant_value
from ..context import ProgramContext, StageContext
from ..manifest import InterfaceEntry


def _precision(stage: StageContext) -> str:
    if stage.target.FRAGMENT_OUTPUT_PRECISION is None:
        return ""
    if stage.language.DEFINES_GL_ES:
        return stage.target.FRAGMENT_OUTPUT_PRECISION + " "
    return "highp "


def frag_outputs(stage: StageContext, program: ProgramContext) -> None:
    if stage.stage != "fragment":
        return
    prec = _precision(stage)
    color = stage.builtin("gl_FragColor")
    data = stage.builtin("gl_FragData")
    if color is not None and data is not None:
        stage.error("M009", color.uses[0].span, "both gl_FragColor and gl_FragData are written")
    if color is not None:
        new = program.fresh("glx_FragColor")
        stage.declare(f"layout(location = 0) out {prec}vec4 {new};", "out")
        stage.token("gl_FragColor", new)
        for use in color.uses:
            stage.replace(use.span, new, token="gl_FragColor")
        entry = InterfaceEntry(name=new, kind="output", type="vec4", location=0, builtin="gl_FragColor",
                 legacy="color written to every draw buffer (now draw buffer 0)")
        stage.add_interface("output", entry)
        _add_output(program, entry)
    if data is not None:
        _frag_data(stage, program, data, prec)
    depth = stage.builtin("gl_FragDepthEXT")
    if depth is not None:
        for use in depth.uses:
            stage.replace(use.span, "gl_FragDepth", token="gl_FragDepthEXT")
        stage.token("gl_FragDepthEXT", "gl_FragDepth")


def _add_output(program: ProgramContext, entry: InterfaceEntry) -> None:
    if all(e.name != entry.name for e in program.fragment_outputs):
        program.fragment_outputs.append(entry)


def _frag_data(stage: StageContext, program: ProgramContext, data, prec: str) -> None:
    indexed = []
    for use in data.uses:
        parent = stage.parent(use.node)
        index = None
        if isinstance(parent, ast.Index) and parent.base is use.node and parent.span.expansion is None:
            index = stage.constant_int(parent.index)
        indexed.append((use, parent, index))
    if all(index is not None for _, _, index in indexed):
        for _use, parent, index in indexed:
            new = program.fresh(f"glx_FragData{index}")
            stage.declare(f"layout(location = {index}) out {prec}vec4 {new};", "out")
            stage.replace(parent.span, new)
            entry = InterfaceEntry(name=new, kind="output", type="vec4", location=index,
                     builtin=f"gl_FragData[{index}]", legacy=f"color of draw buffer {index}")
            stage.add_interface("output", entry)
            _add_output(program, entry)
        return
    if not stage.target.HAS_DYNAMIC_OUTPUT_INDEXING:
        dynamic = next((parent for _use, parent, index in indexed if isinstance(parent, ast.Index) and index is None),
                       None)
        where = dynamic.index.span if dynamic is not None else indexed[0][0].span
        stage.error("M055", where, f"gl_FragData is indexed with a variable, and the fragment outputs of {stage.target.name} "
                                   "take constant indices only",
                    help="index gl_FragData with constants (unroll the loop: `gl_FragData[0] = ...; "
                         "gl_FragData[1] = ...;`), or translate for 330 core")
        return
    size = constant_value("gl_MaxDrawBuffers", stage.target.version) or 8
    new = program.fresh("glx_FragData")
    stage.declare(f"layout(location = 0) out {prec}vec4 {new}[{size}];", "out")
    stage.token("gl_FragData", new)
    for use in data.uses:
        stage.replace(use.span, new, token="gl_FragData")
    entry = InterfaceEntry(name=new, kind="output", type=f"vec4[{size}]", location=0, builtin="gl_FragData",
             legacy="color of draw buffer i at location i")
    stage.add_interface("output", entry)
    _add_output(program, entry)
