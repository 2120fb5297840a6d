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

     "geometry": {"input": "triangles", "output": "triangle_strip", "vertices_out": 3,
                  "assumed": ["input", ...], "obligation": "..."}

``merged``: the shaders of a stage translated as one source (named like
the first); the stage's ``files`` lists the output.  ``clip_planes``: how
gl_ClipVertex clipping is expressed (:mod:`.rewrite.clip_vertex`).
``uniform_values``: initial values of uniforms whose initializer the ES target
cannot take, for the application to upload after linking
(:mod:`.rewrite.uniform_initializers`).  ``geometry``: the primitive types
and vertex count a GL_EXT_geometry_shader4 program took from
``glProgramParameteriEXT``, now written as the geometry shader's
``layout(...)`` lines; ``assumed`` lists those glslx assumed because they
were not given (``--geometry-input`` ...), which the application must match
(:mod:`.rewrite.geometry`).  A user
sampler whose texture target changed has ``declared`` (the legacy type)
and ``texture`` (what to bind) in the stage's ``uniforms``.

Each entry replacing a built-in has ``name``, ``kind`` (input, output or
uniform), ``type`` (GLSL), ``location`` where explicit, ``builtin`` (the
legacy name) and ``legacy`` (the GL state it stands for, from the built-in
tables: "light 0 GL_DIFFUSE").
"""

from __future__ import annotations

import json

from ..records import record

SCHEMA = "glslx-interface/1"


@record(eq=False)
class InterfaceEntry:
    """One input, output or uniform of a translated stage (also one of the
    ``fragment_outputs``); a field left ``None`` is left out of the JSON."""

    name: str
    #: ``input``, ``output`` or ``uniform``
    kind: str
    #: the GLSL type (``None``: unknown)
    type: str | None = None
    location: int | None = None
    #: the legacy built-in it replaces
    builtin: str | None = None
    #: the GL state it stands for ("light 0 GL_DIFFUSE")
    legacy: str | None = None
    #: a sampler whose texture target changed: the legacy type ...
    declared: str | None = None
    #: ... and what to bind
    texture: str | None = None

    def to_json(self) -> dict:
        entry = {"name": self.name, "kind": self.kind, "type": self.type, "location": self.location,
                 "builtin": self.builtin, "legacy": self.legacy, "declared": self.declared, "texture": self.texture}
        return {key: value for key, value in entry.items() if value is not None}


@record(eq=False)
class Renamed:
    """A user identifier the translation renames (``renamed``)."""

    old: str
    new: str
    #: what the name is (``uniform``, ``function``, ...)
    kind: str
    stages: list[str]

    def to_json(self) -> dict:
        return {"from": self.old, "to": self.new, "kind": self.kind, "stages": self.stages}


@record(eq=False)
class Merged:
    """The shaders of a stage translated as one source (``merged``)."""

    stage: str
    output: str
    inputs: list[str]

    def to_json(self) -> dict:
        return {"stage": self.stage, "output": self.output, "inputs": list(self.inputs)}


def build(program) -> dict:
    stages: dict[str, dict] = {}
    for stage in program.stages:
        entry = stages.setdefault(stage.stage, {"files": [], "generated": False,
                                                "inputs": [], "outputs": [], "uniforms": []})
        entry["files"].append(stage.name)
        entry["generated"] = entry["generated"] or stage.generated
        for key, items in (("inputs", stage.inputs), ("outputs", stage.outputs), ("uniforms", stage.uniforms)):
            for item in items:
                if all(e["name"] != item.name for e in entry[key]):
                    entry[key].append(item.to_json())
    manifest = {
        "schema": SCHEMA,
        "target": program.target.name,
        "stages": stages,
        "renamed": [entry.to_json() for entry in program.renamed],
        "fragment_outputs": [entry.to_json() for entry in program.fragment_outputs],
    }
    if program.merged:
        manifest["merged"] = [entry.to_json() for entry in program.merged]
    if program.plan.clip is not None:
        manifest["clip_planes"] = program.plan.clip.to_json()
    if program.plan.uniform_values:
        manifest["uniform_values"] = [value.to_json() for value in program.plan.uniform_values]
    if program.plan.geometry is not None:
        layout = program.plan.geometry
        manifest["geometry"] = {
            "input": layout.input, "output": layout.output, "vertices_out": layout.vertices_out,
            "assumed": list(layout.assumed),
            "obligation": f"draw {layout.input} (the shader's layout({layout.input}) in); the "
                          "GL_GEOMETRY_INPUT_TYPE/OUTPUT_TYPE/VERTICES_OUT program parameters are now in the "
                          "shader and glProgramParameteriEXT is not called",
        }
    manifest["notes"] = program.notes
    return manifest


def dumps(manifest: dict) -> str:
    return json.dumps(manifest, indent=2, sort_keys=False) + "\n"
