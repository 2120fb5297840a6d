"""Verify scenes: meshes, transforms, light, material, camera, size,
uniforms and textures, loaded from TOML.

The default scene (:func:`default_scene`) is the lecture's four objects —
the lit square in the x,y-plane with normal <0,0,1>, a sphere, GLUT's torus
and teapot — in a 2x2 layout seen by a camera on the +z axis, lit by a
light at (-1, 2, 3) in camera coordinates ("Light position, cam coords").

A scene file::

    size = [512, 512]               # width, height in pixels
    background = [0, 0, 0, 1]
    [camera]                        # gluLookAt + gluPerspective
    eye = [0, 0, 6]
    center = [0, 0, 0]
    up = [0, 1, 0]
    fovy = 40.0                     # degrees
    near = 1.0
    far = 20.0
    [light]                         # light 0; position in camera coordinates
    position = [-1, 2, 3]           # w = 1 unless 4 numbers are given
    ambient = [0, 0, 0, 1]
    diffuse = [1, 1, 1, 1]
    specular = [1, 1, 1, 1]
    [material]                      # front and back material, and glColor
    color = [1, 1, 1, 1]
    ambient = [0.2, 0.2, 0.2, 1]
    diffuse = [0.8, 0.8, 0.8, 1]
    specular = [0, 0, 0, 1]
    shininess = 0.0
    [uniforms]                      # the program's own uniforms
    exposure = 1.0
    tint = [1, 0.5, 0.5]
    [[objects]]
    mesh = "sphere"                 # square, sphere, torus, teapot, or an .obj path
    slices = 32
    stacks = 16
    translate = [0, 0, 0]
    rotate = [30, 1, 0, 0]          # degrees about an axis
    scale = 1.0                     # or [sx, sy, sz]
    color = [1, 0.5, 0.2, 1]        # this object's glColor
    [[textures]]
    unit = 0
    image = "checkerboard"          # or a PNG path (relative to the scene file)
    filter = "linear"               # or "nearest"
    [attributes]                    # a user attribute -> a mesh stream
    position = "position"           # position, normal, texcoord, tangent, bitangent (missing
                                    # components 0, 0, 0, 1; the tangent's w: the frame's
                                    # handedness) or color (the object's color at every vertex)
    [engine_uniforms]               # a user uniform -> an object's matrix
    modelViewMatrix = "modelview"   # modelview, projection, normal (mat3), model, view,
                                    # modelviewprojection, or camera (vec3: the
                                    # camera's position in world space)

Attributes and matrix uniforms the tables leave out follow the names
engines use (three.js's ``position``/``normal``/``uv`` and
``modelViewMatrix``/``projectionMatrix``/``normalMatrix`` ...;
:mod:`.engine` lists them).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from ..records import field, record
from . import meshes
from .engine import KINDS, STREAMS
from .errors import SceneError

LECTURE_LIGHT = (-1.0, 2.0, 3.0)


@record
class Camera:
    eye: tuple = (0.0, 0.0, 6.0)
    center: tuple = (0.0, 0.0, 0.0)
    up: tuple = (0.0, 1.0, 0.0)
    fovy: float = 40.0
    near: float = 1.0
    far: float = 20.0

    def view_matrix(self) -> np.ndarray:
        """gluLookAt."""
        eye, center, up = (np.asarray(v, float) for v in (self.eye, self.center, self.up))
        f = center - eye
        f /= np.linalg.norm(f)
        s = np.cross(f, up / np.linalg.norm(up))
        s /= np.linalg.norm(s)
        u = np.cross(s, f)
        m = np.eye(4)
        m[0, :3], m[1, :3], m[2, :3] = s, u, -f
        m[:3, 3] = -m[:3, :3] @ eye
        return m

    def projection_matrix(self, aspect: float) -> np.ndarray:
        """gluPerspective(fovy, aspect, near, far)."""
        f = 1 / math.tan(math.radians(self.fovy) / 2)
        n, fa = self.near, self.far
        m = np.zeros((4, 4))
        m[0, 0], m[1, 1] = f / aspect, f
        m[2, 2], m[2, 3] = (fa + n) / (n - fa), 2 * fa * n / (n - fa)
        m[3, 2] = -1
        return m


@record
class Light:
    position: tuple = LECTURE_LIGHT + (1.0,)
    ambient: tuple = (0.0, 0.0, 0.0, 1.0)
    diffuse: tuple = (1.0, 1.0, 1.0, 1.0)
    specular: tuple = (1.0, 1.0, 1.0, 1.0)


@record
class Material:
    color: tuple = (1.0, 1.0, 1.0, 1.0)
    ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    diffuse: tuple = (0.8, 0.8, 0.8, 1.0)
    specular: tuple = (0.0, 0.0, 0.0, 1.0)
    shininess: float = 0.0


@record
class SceneObject:
    mesh: meshes.Mesh
    model: np.ndarray = field(default_factory=lambda: np.eye(4))
    color: tuple | None = None


@record
class TextureSpec:
    unit: int
    #: (h, w, 4) floats, row 0 at the bottom; "1D": (1, w, 4); "3D": (d, h, w, 4);
    #: "Cube": (6, h, w, 4), the faces +X, -X, +Y, -Y, +Z, -Z
    image: np.ndarray
    filter: str = "linear"
    target: str = "2D"  # "1D", "2D", "3D" or "Cube" (seeded textures only: a scene's are 2D)


@record
class Scene:
    objects: list
    width: int = 512
    height: int = 512
    background: tuple = (0.0, 0.0, 0.0, 1.0)
    camera: Camera = field(default_factory=Camera)
    light: Light = field(default_factory=Light)
    material: Material = field(default_factory=Material)
    uniforms: dict = field(default_factory=dict)
    textures: list = field(default_factory=list)
    name: str = "scene"
    #: ``[attributes]``: user attribute -> mesh stream (:mod:`.engine`)
    attributes: dict = field(default_factory=dict)
    #: ``[engine_uniforms]``: user uniform -> fixed-function matrix (:mod:`.engine`)
    engine_uniforms: dict = field(default_factory=dict)
    #: what a program's attributes and engine uniforms read, once :func:`.engine.bind` bound them
    bound_attributes: dict | None = None
    bound_uniforms: dict | None = None
    #: the components of each bound engine vector uniform (a vec2 or vec3 ``iResolution``), once bound
    bound_sizes: dict | None = None
    #: the attributes the program reads that no stream feeds (they read (0, 0, 0, 1)), once bound
    unbound_attributes: list | None = None

    def object_attributes(self, obj: SceneObject) -> dict:
        """The vertex data drawing ``obj``: the legacy attributes of
        :meth:`~.meshes.Mesh.unindexed` and every bound user attribute's stream."""
        attrs = obj.mesh.unindexed()
        if self.bound_attributes:
            from .engine import stream_data

            color = obj.color if obj.color is not None else self.material.color
            streams = stream_data(obj.mesh, obj.mesh.triangles.reshape(-1), color,
                                  set(self.bound_attributes.values()))
            attrs.update({name: streams[stream] for name, stream in self.bound_attributes.items()})
        return attrs

    def object_uniforms(self, obj: SceneObject, state) -> dict:
        """The engine uniforms (path -> numbers) drawing ``obj`` under ``state``."""
        from .engine import uniform_values

        return uniform_values(self.bound_uniforms or {}, state, obj.model, self.camera.view_matrix(),
                              (self.width, self.height), self.bound_sizes)

    def fixed_function_state(self, obj: SceneObject):
        """The legacy GL state drawing ``obj``: model-view = view * model,
        projection, light 0 and the front and back materials."""
        from ..render.state import FixedFunctionState

        state = FixedFunctionState()
        state.modelview = self.camera.view_matrix() @ obj.model
        state.projection = self.camera.projection_matrix(self.width / self.height)
        light = state.lights[0]
        for key in ("position", "ambient", "diffuse", "specular"):
            light[key] = np.asarray(getattr(self.light, key), float)
        for mat in (state.front_material, state.back_material):
            for key in ("ambient", "diffuse", "specular"):
                mat[key] = np.asarray(getattr(self.material, key), float)
            mat["shininess"] = float(self.material.shininess)
        state.current_color = np.asarray(obj.color if obj.color is not None else self.material.color, float)
        state.depth_test = True
        return state


def translation(x, y, z) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def rotation(angle_degrees, x, y, z) -> np.ndarray:
    """glRotate (OpenGL 2.1 §2.11.2)."""
    axis = np.asarray([x, y, z], float)
    axis /= np.linalg.norm(axis)
    c, s = math.cos(math.radians(angle_degrees)), math.sin(math.radians(angle_degrees))
    x, y, z = axis
    r = np.array([[x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                  [y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s],
                  [x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c]])
    m = np.eye(4)
    m[:3, :3] = r
    return m


def scaling(sx, sy, sz) -> np.ndarray:
    return np.diag([sx, sy, sz, 1.0])


def default_scene(width: int = 512, height: int = 512) -> Scene:
    """The lecture's square, sphere, torus and teapot, 2x2."""
    objects = [
        SceneObject(meshes.square(1.6), translation(-1.1, 1.1, 0), (0.9, 0.9, 0.9, 1.0)),
        SceneObject(meshes.sphere(32, 16), translation(1.1, 1.1, 0) @ scaling(0.8, 0.8, 0.8), (1.0, 0.6, 0.2, 1.0)),
        SceneObject(meshes.torus(0.25, 0.55, 16, 32), translation(-1.1, -1.1, 0) @ rotation(-40, 1, 0, 0),
                    (0.3, 0.8, 0.4, 1.0)),
        SceneObject(meshes.teapot(0.7), translation(1.1, -1.1, 0) @ rotation(20, 1, 0, 0), (0.4, 0.6, 1.0, 1.0)),
    ]
    return Scene(objects, width, height, name="lecture")


def sphere_scene(width: int = 512, height: int = 512, slices: int = 32, stacks: int = 16) -> Scene:
    """One sphere filling most of the window (the benchmark scene)."""
    camera = Camera(eye=(0.0, 0.0, 3.2), fovy=45.0)
    return Scene([SceneObject(meshes.sphere(slices, stacks), np.eye(4), (1.0, 0.8, 0.6, 1.0))],
                 width, height, camera=camera, name="sphere")


# -- loading ------------------------------------------------------------------

_TOP_KEYS = {"size", "background", "camera", "light", "material", "uniforms", "objects", "textures", "name",
             "attributes", "engine_uniforms"}
_MESH_KEYS = {"square": {"size"}, "sphere": {"slices", "stacks", "radius"},
              "torus": {"inner", "outer", "sides", "rings"}, "teapot": {"size", "grid"}}
_OBJECT_KEYS = {"mesh", "translate", "rotate", "scale", "color"}


def load_toml(path: Path) -> dict:
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover - Python 3.10
        import tomli as tomllib
    try:
        with open(path, "rb") as handle:
            return tomllib.load(handle)
    except OSError as error:
        raise SceneError(f"{path}: cannot read the scene ({error.strerror})") from None
    except tomllib.TOMLDecodeError as error:
        raise SceneError(f"{path}: not valid TOML: {error}") from None


def _numbers(where: str, value, sizes: tuple[int, ...]) -> tuple:
    if isinstance(value, (int, float)) and not isinstance(value, bool) and 1 in sizes:
        return (float(value),)
    if (not isinstance(value, list) or len(value) not in sizes
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)):
        want = " or ".join(str(s) for s in sizes)
        raise SceneError(f"{where} must be a list of {want} numbers, not {value!r}")
    return tuple(float(v) for v in value)


def _number(where: str, value, minimum=None) -> float:
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        raise SceneError(f"{where} must be a number, not {value!r}")
    if minimum is not None and value < minimum:
        raise SceneError(f"{where} must be at least {minimum}, not {value}")
    return float(value)


def _check_keys(where: str, table, allowed: set) -> dict:
    if not isinstance(table, dict):
        raise SceneError(f"{where} must be a table")
    unknown = sorted(set(table) - allowed)
    if unknown:
        raise SceneError(f"{where} has no key {unknown[0]!r}; use one of {', '.join(sorted(allowed))}")
    return table


def _colour(where: str, value) -> tuple:
    c = _numbers(where, value, (3, 4))
    return c + (1.0,) if len(c) == 3 else c


def _mesh(where: str, table: dict, base: Path) -> meshes.Mesh:
    kind = table.get("mesh")
    if not isinstance(kind, str):
        raise SceneError(f"{where}.mesh must name a mesh: square, sphere, torus, teapot or an .obj file")
    if kind in _MESH_KEYS:
        _check_keys(where, table, _OBJECT_KEYS | _MESH_KEYS[kind])
        args = {k: table[k] for k in _MESH_KEYS[kind] if k in table}
        for key, value in args.items():
            if key in ("slices", "stacks", "sides", "rings", "grid"):
                if not isinstance(value, int) or isinstance(value, bool) or value < 2:
                    raise SceneError(f"{where}.{key} must be an integer of at least 2, not {value!r}")
            else:
                args[key] = _number(f"{where}.{key}", value, 0)
        try:
            return getattr(meshes, kind)(**args)
        except ValueError as error:
            raise SceneError(f"{where}: {error}") from None
    _check_keys(where, table, _OBJECT_KEYS)
    path = Path(kind) if Path(kind).is_absolute() else base / kind
    if path.suffix.lower() != ".obj":
        raise SceneError(f"{where}.mesh {kind!r} is neither a built-in mesh "
                         f"({', '.join(_MESH_KEYS)}) nor an .obj file")
    if not path.exists():
        raise SceneError(f"{where}.mesh: {path} does not exist")
    try:
        return meshes.load_obj(path)
    except ValueError as error:
        raise SceneError(str(error)) from None


def _object(where: str, table: dict, base: Path) -> SceneObject:
    mesh = _mesh(where, table, base)
    model = np.eye(4)
    if "translate" in table:
        model = model @ translation(*_numbers(f"{where}.translate", table["translate"], (3,)))
    if "rotate" in table:
        angle, *axis = _numbers(f"{where}.rotate", table["rotate"], (4,))
        if not any(axis):
            raise SceneError(f"{where}.rotate needs a non-zero axis: [angle, x, y, z]")
        model = model @ rotation(angle, *axis)
    if "scale" in table:
        s = _numbers(f"{where}.scale", table["scale"], (1, 3))
        model = model @ scaling(*(s * 3 if len(s) == 1 else s))
    color = _colour(f"{where}.color", table["color"]) if "color" in table else None
    return SceneObject(mesh, model, color)


def _texture(where: str, table: dict, base: Path) -> TextureSpec:
    _check_keys(where, table, {"unit", "image", "filter"})
    unit = table.get("unit", 0)
    if not isinstance(unit, int) or isinstance(unit, bool) or not 0 <= unit < 16:
        raise SceneError(f"{where}.unit must be an integer texture unit 0..15, not {unit!r}")
    image = table.get("image", "checkerboard")
    flt = table.get("filter", "linear")
    if flt not in ("linear", "nearest"):
        raise SceneError(f"{where}.filter must be \"linear\" or \"nearest\", not {flt!r}")
    if image == "checkerboard":
        ys, xs = np.mgrid[0:64, 0:64]
        odd = ((xs // 8) ^ (ys // 8)) & 1
        data = np.where(odd[..., None].astype(bool), [1.0, 1.0, 1.0, 1.0], [0.2, 0.2, 0.2, 1.0])
        return TextureSpec(unit, data, flt)
    if not isinstance(image, str):
        raise SceneError(f"{where}.image must be \"checkerboard\" or a PNG path")
    path = Path(image) if Path(image).is_absolute() else base / image
    try:
        from PIL import Image

        with Image.open(path) as im:
            data = np.asarray(im.convert("RGBA"), float)[::-1] / 255.0
    except OSError as error:
        raise SceneError(f"{where}.image: cannot read {path} ({error})") from None
    return TextureSpec(unit, np.ascontiguousarray(data), flt)


def scene_from_dict(data: dict, base: Path = Path("."), where: str = "scene") -> Scene:
    """A scene from parsed TOML; :class:`SceneError` says what to fix."""
    _check_keys(where, data, _TOP_KEYS)
    scene = default_scene() if "objects" not in data else Scene([])
    scene.name = str(data.get("name", where))
    if "size" in data:
        w, h = _numbers(f"{where}: size", data["size"], (2,))
        if w < 1 or h < 1 or w != int(w) or h != int(h) or w > 8192 or h > 8192:
            raise SceneError(f"{where}: size must be two whole numbers of pixels in 1..8192, not {data['size']!r}")
        scene.width, scene.height = int(w), int(h)
    if "background" in data:
        scene.background = _colour(f"{where}: background", data["background"])
    if "camera" in data:
        table = _check_keys("[camera]", data["camera"], {"eye", "center", "up", "fovy", "near", "far"})
        cam = Camera()
        for key in ("eye", "center", "up"):
            if key in table:
                setattr(cam, key, _numbers(f"[camera] {key}", table[key], (3,)))
        for key in ("fovy", "near", "far"):
            if key in table:
                setattr(cam, key, _number(f"[camera] {key}", table[key], 0))
        if not 0 < cam.fovy < 180:
            raise SceneError(f"[camera] fovy must be between 0 and 180 degrees, not {cam.fovy}")
        if not 0 < cam.near < cam.far:
            raise SceneError(f"[camera] needs 0 < near < far (near = {cam.near}, far = {cam.far})")
        if np.allclose(cam.eye, cam.center):
            raise SceneError("[camera] eye and center must differ")
        scene.camera = cam
    if "light" in data:
        table = _check_keys("[light]", data["light"], {"position", "ambient", "diffuse", "specular"})
        light = Light()
        if "position" in table:
            p = _numbers("[light] position", table["position"], (3, 4))
            light.position = p + (1.0,) if len(p) == 3 else p
        for key in ("ambient", "diffuse", "specular"):
            if key in table:
                setattr(light, key, _colour(f"[light] {key}", table[key]))
        scene.light = light
    if "material" in data:
        table = _check_keys("[material]", data["material"],
                            {"color", "ambient", "diffuse", "specular", "shininess"})
        mat = Material()
        for key in ("color", "ambient", "diffuse", "specular"):
            if key in table:
                setattr(mat, key, _colour(f"[material] {key}", table[key]))
        if "shininess" in table:
            mat.shininess = _number("[material] shininess", table["shininess"], 0)
        scene.material = mat
    if "uniforms" in data:
        table = _check_keys("[uniforms]", data["uniforms"], set(data["uniforms"]) if isinstance(
            data["uniforms"], dict) else set())
        scene.uniforms = {name: list(_numbers(f"[uniforms] {name}", _as_number(v), tuple(range(1, 17))))
                          for name, v in table.items()}
    if "attributes" in data:
        scene.attributes = _names("[attributes]", data["attributes"], STREAMS)
    if "engine_uniforms" in data:
        scene.engine_uniforms = _names("[engine_uniforms]", data["engine_uniforms"], KINDS)
    if "objects" in data:
        if not isinstance(data["objects"], list) or not data["objects"]:
            raise SceneError(f"{where}: objects must be one or more [[objects]] tables")
        scene.objects = [_object(f"[[objects]] #{i + 1}", t if isinstance(t, dict) else {}, base)
                         for i, t in enumerate(data["objects"])]
    if "textures" in data:
        if not isinstance(data["textures"], list):
            raise SceneError(f"{where}: textures must be [[textures]] tables")
        scene.textures = [_texture(f"[[textures]] #{i + 1}", t, base) for i, t in enumerate(data["textures"])]
    return scene


def _names(where: str, table, allowed: tuple) -> dict:
    """A table of program name -> one of ``allowed``."""
    if not isinstance(table, dict):
        raise SceneError(f"{where} must be a table of name = \"{allowed[0]}\" entries")
    for name, value in table.items():
        if value not in allowed:
            raise SceneError(f"{where} {name} = {value!r}: use one of {', '.join(allowed)}")
    return dict(table)


def _as_number(value):
    if isinstance(value, bool):
        return float(value)
    return value


def load_scene(path) -> Scene:
    """A scene from a TOML file (see the module docstring for the keys)."""
    path = Path(path)
    return scene_from_dict(load_toml(path), path.parent, path.name)
