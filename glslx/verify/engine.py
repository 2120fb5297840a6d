"""What an engine feeds a program that declares its own vertex inputs and
matrices (WebGL 1, three.js): which mesh stream each user attribute reads
and which fixed-function matrix each engine uniform holds.

A scene names them itself (``[attributes]``: attribute -> ``position``,
``normal``, ``texcoord``, ``color``, ``tangent`` or ``bitangent``
(:meth:`~.meshes.Mesh.tangents`); ``[engine_uniforms]``: uniform -> ``modelview``,
``projection``, ``normal``, ``model``, ``view`` or ``modelviewprojection``);
the attributes and uniforms the program declares and the scene does not
name follow the convention of the names engines use, found after an
``a``/``a_``/``in_`` (attributes) or ``u``/``u_`` (uniforms) prefix and a
``Matrix`` suffix, case aside:

* attributes: ``position``/``vertex``/``pos``/``vertexCoord`` -> position,
  ``normal`` -> normal, ``color``/``colour``/``vertexColor`` -> color (the
  object's colour, its glColor, at every vertex), ``uv``/``texcoord``/``texcoord0``/``st`` -> texcoord,
  ``tangent``/``vertexTangent`` -> tangent, ``bitangent``/``binormal`` -> bitangent
  (three.js: ``position``, ``normal``, ``uv``; tutorials: ``aPosition``,
  ``a_normal``, ``aTexCoord`` ...; libretro: ``VertexCoord``, ``TexCoord``);
* uniforms: ``modelView`` (mat4), ``projection``, ``model``, ``view``,
  ``modelViewProjection``/``mvp`` (mat4) and ``normal`` (mat3): three.js's
  ``modelViewMatrix``, ``projectionMatrix``, ``normalMatrix``,
  ``modelMatrix``, ``viewMatrix``; ``uModelView``, ``u_projection``, libretro's ``MVPMatrix`` ...;
  and ``cameraPosition``/``eyePosition``/``viewPos`` (vec3): ``camera``, the
  camera's position in world space (three.js's ``cameraPosition``: the
  translation of the inverse of the view matrix);
  ``resolution``/``screenSize``/``screenResolution``/``viewportSize`` and
  Shadertoy's ``iResolution`` (vec2: width, height; vec3: width, height,
  1.0, as Shadertoy's "viewport resolution (in pixels)" with its pixel
  aspect ratio) -> ``viewport``, the framebuffer's size in pixels; and
  ``texelSize``/``inverseResolution``/``invResolution`` (vec2) ->
  ``texel``, one pixel's size in [0, 1] coordinates (1 / width,
  1 / height).  Post-processing shaders step ``1.0 / resolution`` to the
  next pixel: a value below one pixel, as a seeded value would be, jumps
  whole texture repeats and tells nothing about a translation.

Streams are the mesh's, padded as GL pads a vertex attribute (OpenGL 2.1
§2.7: "the first component is x, the second y ... missing components
from (0, 0, 0, 1)").  An attribute the program reads that no stream feeds
takes GL's current attribute value, (0, 0, 0, 1) (§2.7); :func:`bind`
lists them, and verify names them.  The matrices are the object's fixed-function ones
(GLSL 1.10 §7.5: "gl_NormalMatrix ... the transpose of the inverse of the
upper leftmost 3x3 of gl_ModelViewMatrix"), handed over column-major as
``glUniformMatrix*fv`` with ``transpose`` false takes them.
"""

from __future__ import annotations

import copy
import re

import numpy as np

from .errors import SceneError

STREAMS = ("position", "normal", "texcoord", "color", "tangent", "bitangent")
MATRICES = {"modelview": 4, "projection": 4, "model": 4, "view": 4, "modelviewprojection": 4, "normal": 3}
#: the engine uniforms that are vectors: kind -> size
VECTORS = {"camera": 3, "viewport": 2, "texel": 2}
#: engine vectors a vec3 may take too: kind -> the component added (``iResolution.z``, 1.0)
_VEC3_TOO = {"viewport": 1.0}
#: every kind an ``[engine_uniforms]`` entry may name
KINDS = (*MATRICES, *VECTORS)

_ATTRIBUTE_NAMES = {"position": "position", "vertex": "position", "pos": "position", "vertexposition": "position",
                    "vertexcoord": "position",
                    "normal": "normal", "vertexnormal": "normal",
                    "color": "color", "colour": "color", "vertexcolor": "color",
                    "uv": "texcoord", "uv0": "texcoord", "texcoord": "texcoord", "texcoord0": "texcoord",
                    "texcoords": "texcoord", "st": "texcoord",
                    "tangent": "tangent", "vertextangent": "tangent",
                    "bitangent": "bitangent", "binormal": "bitangent", "vertexbitangent": "bitangent",
                    "vertexbinormal": "bitangent"}
_UNIFORM_NAMES = {"modelview": "modelview", "projection": "projection", "proj": "projection",
                  "model": "model", "world": "model", "view": "view", "normal": "normal",
                  "modelviewprojection": "modelviewprojection", "mvp": "modelviewprojection",
                  "cameraposition": "camera", "camerapos": "camera", "eyeposition": "camera", "eyepos": "camera",
                  "viewposition": "camera", "viewpos": "camera",
                  "resolution": "viewport", "iresolution": "viewport", "screensize": "viewport",
                  "screenresolution": "viewport", "viewportsize": "viewport",
                  "texelsize": "texel", "inverseresolution": "texel", "invresolution": "texel"}


def _stem(name: str, prefixes: tuple[str, ...]) -> str:
    """``aTexCoord`` -> ``texcoord``; ``u_modelViewMatrix`` -> ``modelview``."""
    for prefix in prefixes:
        if name.startswith(prefix + "_"):
            name = name[len(prefix) + 1:]
            break
        if re.match(rf"{prefix}[A-Z]", name):
            name = name[len(prefix):]
            break
    name = name.lower()
    return name[:-len("matrix")] if name.endswith("matrix") and len(name) > len("matrix") else name


def _matrix_size(t) -> int | None:
    if getattr(t, "is_matrix", False) and t.col_count == t.row_count:
        return t.col_count
    return None


def _fits(kind: str, t) -> bool:
    """Whether a uniform of type ``t`` takes the engine value ``kind``."""
    if kind in VECTORS:
        sizes = (VECTORS[kind], 3) if kind in _VEC3_TOO else (VECTORS[kind],)
        return bool(getattr(t, "is_vector", False)) and t.size in sizes and str(t).startswith("vec")
    return _matrix_size(t) == MATRICES[kind]


def _type_name(kind: str) -> str:
    if kind in _VEC3_TOO:
        return f"vec{VECTORS[kind]} or vec3"
    return f"vec{VECTORS[kind]}" if kind in VECTORS else f"mat{MATRICES[kind]}"


def declared(program) -> tuple[dict, dict]:
    """(attribute name -> type, user uniform name -> type) a
    :class:`glslx.program.Program` declares."""
    attributes, uniforms = {}, {}
    for fe in program.shaders:
        if fe.analysis is None:
            continue
        if fe.stage == "vertex":
            for sym in fe.analysis.attributes:
                attributes.setdefault(sym.name, sym.type)
        for sym in fe.analysis.uniforms:
            uniforms.setdefault(sym.name, sym.type)
    return attributes, uniforms


def read_attributes(program) -> list[str]:
    """The user attributes the vertex shaders of ``program`` read, in
    declaration order."""
    names: dict = {}
    for fe in program.shaders:
        if fe.stage == "vertex" and fe.analysis is not None:
            for sym in fe.analysis.attributes:
                if sym.is_read:
                    names.setdefault(sym.name, None)
    return list(names)


def bind(scene, program):
    """``scene`` with ``bound_attributes`` (attribute -> stream) and
    ``bound_uniforms`` (uniform -> matrix) for ``program``, and
    ``unbound_attributes``: the attributes the program reads that no stream
    feeds (each reads GL's current attribute value, (0, 0, 0, 1)).
    :class:`~glslx.verify.scene.SceneError` when the scene's own tables
    name what the program does not declare."""
    attributes, uniforms = declared(program)
    bound_attributes = {}
    for name, stream in (scene.attributes or {}).items():
        if name not in attributes:
            have = ", ".join(sorted(attributes)) or "none"
            raise SceneError(f"[attributes] {name}: the program declares no attribute {name!r} "
                             f"(its attributes: {have}); remove the key or fix its name")
        bound_attributes[name] = stream
    for name in attributes:
        if name not in bound_attributes and _stem(name, ("a", "in")) in _ATTRIBUTE_NAMES:
            bound_attributes[name] = _ATTRIBUTE_NAMES[_stem(name, ("a", "in"))]
    bound_uniforms, sizes = {}, {}
    given = {n.split("[", 1)[0].split(".", 1)[0] for n in scene.uniforms}
    _check_sampler_units(scene.uniforms, uniforms)
    for name, kind in (scene.engine_uniforms or {}).items():
        if name in given:
            raise SceneError(f"[engine_uniforms] {name}: [uniforms] sets {name} too; keep one of the two")
        if name not in uniforms:
            have = ", ".join(sorted(uniforms)) or "none"
            raise SceneError(f"[engine_uniforms] {name}: the program declares no uniform {name!r} "
                             f"(its uniforms: {have}); remove the key or fix its name")
        if not _fits(kind, uniforms[name]):
            raise SceneError(f"[engine_uniforms] {name}: {kind} is a {_type_name(kind)}, "
                             f"but the program declares {name} as {uniforms[name]}")
        bound_uniforms[name] = kind
        sizes[name] = uniforms[name].size if kind in VECTORS else None
    for name, t in uniforms.items():
        kind = _UNIFORM_NAMES.get(_stem(name, ("u",)))
        if name in bound_uniforms or name in given or kind is None:
            continue
        if _fits(kind, t):
            bound_uniforms[name] = kind
            sizes[name] = t.size if kind in VECTORS else None
    bound = copy.copy(scene)  # the scene as given, with what it binds for this program
    bound.bound_attributes, bound.bound_uniforms = bound_attributes, bound_uniforms
    bound.bound_sizes = {name: size for name, size in sizes.items() if size}
    bound.unbound_attributes = [name for name in read_attributes(program) if name not in bound_attributes]
    return bound


def _sampler_kind(t):
    while getattr(t, "element", None) is not None and not getattr(t, "is_sampler", False):
        t = t.element
    return t if getattr(t, "is_sampler", False) else None


def _check_sampler_units(values: dict, uniforms: dict) -> None:
    """:class:`SceneError` when ``[uniforms]`` puts samplers of different
    kinds on one texture unit (GL 2.1 §2.15.3: "It is not allowed to have
    variables of different sampler types pointing to the same texture
    image unit within a program object"; GL fails the draw)."""
    on_unit: dict = {}
    for path, numbers in values.items():
        kind = _sampler_kind(uniforms.get(path.split("[", 1)[0].split(".", 1)[0]))
        if kind is None:
            continue
        for unit in numbers:
            other = on_unit.setdefault(int(unit), (path, kind))
            if str(other[1]) != str(kind):
                raise SceneError(f"[uniforms] {other[0]} ({other[1]}) and {path} ({kind}) are both on texture "
                                 f"unit {int(unit)}; GL forbids samplers of different kinds on one unit: "
                                 f"give {path} a unit of its own")


def stream_data(mesh, index: np.ndarray, color, streams=STREAMS) -> dict:
    """Per-corner (n, 4) data of each of ``streams``, padded with (0, 0, 0, 1);
    ``color``: the object's colour (its glColor), the same at every vertex."""
    def padded(a):
        full = np.tile(np.array([0, 0, 0, 1.0]), (index.size, 1))
        full[:, :a.shape[1]] = a[index]
        return full

    data = {"position": lambda: padded(mesh.positions), "normal": lambda: padded(mesh.normals),
            "texcoord": lambda: padded(mesh.texcoords), "tangent": lambda: padded(mesh.tangents()),
            "bitangent": lambda: padded(mesh.bitangents()),
            "color": lambda: np.tile(np.asarray(color, float), (index.size, 1))}
    return {name: data[name]() for name in streams}


def matrices(state, model: np.ndarray, view: np.ndarray, size=(1, 1)) -> dict:
    """The matrices (GL's (row, column) form) of an object drawn under
    ``state`` (whose model-view is ``view @ model``), and the vectors, of a
    framebuffer of ``size`` (width, height) pixels."""
    width, height = size
    modelview = state.modelview
    return {"modelview": modelview, "projection": state.projection, "model": model, "view": view,
            "modelviewprojection": state.projection @ modelview,
            "normal": np.linalg.inv(modelview[:3, :3]).T,
            "camera": np.linalg.inv(view)[:3, 3],
            "viewport": np.array([width, height], float), "texel": np.array([1.0 / width, 1.0 / height])}


def uniform_values(bound: dict, state, model: np.ndarray, view: np.ndarray, size=(1, 1),
                   sizes: dict | None = None) -> dict:
    """Uniform -> numbers (matrices column-major) of the engine uniforms
    ``bound``; ``size``: the framebuffer's (width, height); ``sizes``: the
    components of each vector uniform (a vec3 ``iResolution`` gets 1.0 as
    its third)."""
    if not bound:
        return {}
    all_matrices = matrices(state, model, view, size)
    values = {}
    for name, kind in bound.items():
        numbers = [float(x) for x in np.asarray(all_matrices[kind]).T.reshape(-1)]
        if kind in _VEC3_TOO and (sizes or {}).get(name) == 3:
            numbers.append(_VEC3_TOO[kind])
        values[name] = numbers
    return values
