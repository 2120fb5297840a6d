"""The interface manifest: what the application must now feed.

Schema ``glslx-interface/1``::

    {"schema": "glslx-interface/1", "target": "330 core",
     "stages": {"vertex": {"file": ..., "generated": false,
                           "inputs": [...], "outputs": [...], "uniforms": [...]}, ...},
     "renamed": [{"from": "texture", "to": "glx_texture", "kind": "uniform", "stages": [...]}],
     "fragment_outputs": [{"name": "glx_FragColor", "location": 0, ...}],
     "notes": [...]}

Only when they apply::

     "merged": [{"stage": "fragment", "output": "a.frag", "inputs": ["a.frag", "b.frag"]}],
     "clip_planes": {"uniform": "glx_ClipPlane", "count": 8, "method": "gl_ClipDistance" | "emulated", ...}
     "uniform_values": [{"stage": "fragment", "name": "m", "type": "mat2", "value": [...]}]

``merged``: the shaders of a stage translated as one source (named like
the first); the stage's ``files`` lists the output.  ``clip_planes``: how
gl_ClipVertex clipping is expressed (:mod:`.rewrite.clip_vertex`).
``uniform_values``: initial values of uniforms whose initializer the ES target
cannot take, for the application to upload after linking
(:mod:`.rewrite.uniform_initializers`).  A user
sampler whose texture target changed has ``declared`` (the legacy type)
and ``texture`` (what to bind) in the stage's ``uniforms``.

Each entry replacing a built-in has ``name``, ``kind`` (input, output or
uniform), ``type`` (GLSL), ``location`` where explicit, ``builtin`` (the
legacy name) and ``legacy`` (the GL state it stands for, from the built-in
tables: "light 0 GL_DIFFUSE").
"""

from __future__ import annotations

import json

SCHEMA = "glslx-interface/1"


def build(program) -> dict:
    stages: dict[str, dict] = {}
    for stage in program.stages:
        entry = stages.setdefault(stage.stage, {"files": [], "generated": False,
                                                "inputs": [], "outputs": [], "uniforms": []})
        entry["files"].append(stage.name)
        entry["generated"] = entry["generated"] or stage.generated
        for key, items in (("inputs", stage.inputs), ("outputs", stage.outputs), ("uniforms", stage.uniforms)):
            for item in items:
                if all(e.get("name") != item.get("name") for e in entry[key]):
                    entry[key].append({k: v for k, v in item.items() if v is not None})
    manifest = {
        "schema": SCHEMA,
        "target": program.target.name,
        "stages": stages,
        "renamed": program.renamed,
        "fragment_outputs": program.fragment_outputs,
    }
    if program.merged:
        manifest["merged"] = program.merged
    if program.plan.clip is not None:
        manifest["clip_planes"] = program.plan.clip.to_json()
    if program.plan.uniform_values:
        manifest["uniform_values"] = [value.to_json() for value in program.plan.uniform_values]
    manifest["notes"] = program.notes
    return manifest


def dumps(manifest: dict) -> str:
    return json.dumps(manifest, indent=2, sort_keys=False) + "\n"
