"""The rewrites share a typed plan, and its manifest parts serialise as the
manifest documents them."""

from __future__ import annotations

import glslx
from glslx.translate.context import ProgramContext
from glslx.translate.plan import ClipPlan, TranslationPlan, UniformValue
from glslx.translate.target import Target

CLIP_VS = """#version 120
void main() { gl_Position = ftransform(); gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex; }
"""
FS = "#version 120\nvoid main() { gl_FragColor = vec4(1.0); }\n"


def test_program_context_holds_a_typed_plan_not_a_dict_of_facts():
    program = ProgramContext(Target.named("330 core"))
    assert isinstance(program.plan, TranslationPlan)
    assert not hasattr(program, "facts")
    assert program.fresh("glx_x") == "glx_x" and program.plan.fresh == {"glx_x": "glx_x"}


def test_clip_plan_json_keeps_the_documented_key_order():
    plan = ClipPlan("glx_ClipPlane", 8, "emulated", enable="e", outputs="glx_ClipDistance", discard="d")
    assert list(plan.to_json()) == ["uniform", "count", "method", "outputs", "enable", "discard"]
    assert list(ClipPlan("p", 8, "gl_ClipDistance", enable="e").to_json()) == ["uniform", "count", "method", "enable"]


def test_uniform_value_json():
    assert UniformValue("fragment", "m", "float", [1.0]).to_json() == {
        "stage": "fragment", "name": "m", "type": "float", "value": [1.0]}


def test_translated_manifest_carries_the_clip_plan_as_json():
    result = glslx.translate({"a.vert": CLIP_VS, "a.frag": FS}, target="300 es")
    clip = result.manifest["clip_planes"]
    assert clip["method"] == "emulated" and clip["count"] == 8
    assert list(clip) == ["uniform", "count", "method", "outputs", "enable", "discard"]


def test_interface_entries_serialise_without_the_fields_left_none_in_the_documented_order():
    from glslx.translate.manifest import InterfaceEntry, Merged, Renamed

    entry = InterfaceEntry(name="glx_Vertex", kind="input", type="vec4", location=0, builtin="gl_Vertex",
                           legacy="vertex position")
    assert list(entry.to_json()) == ["name", "kind", "type", "location", "builtin", "legacy"]
    assert InterfaceEntry(name="v", kind="output").to_json() == {"name": "v", "kind": "output"}
    assert Renamed("texture", "glx_texture", "uniform", ["fragment"]).to_json() == {
        "from": "texture", "to": "glx_texture", "kind": "uniform", "stages": ["fragment"]}
    assert Merged("fragment", "a.frag", ["a.frag", "b.frag"]).to_json() == {
        "stage": "fragment", "output": "a.frag", "inputs": ["a.frag", "b.frag"]}


def test_manifest_of_a_translation_is_plain_json():
    import json

    result = glslx.translate({"a.vert": CLIP_VS, "a.frag": FS}, target="330 core")
    assert json.loads(json.dumps(result.manifest)) == result.manifest
