"""Analytic shapes, their tessellations and the benchmark's scenes.

A bench scene is a verify :class:`~glslx.verify.scene.Scene` (camera,
light, material, size) whose objects are *shapes*: the lecture's square in
the x,y-plane with normal <0,0,1>, ``glutSolidSphere``, ``glutSolidTorus``
and ``glutSolidTeapot``, each known exactly (for :mod:`.reference`) and
tessellated at a *level* for the methods.  One level number drives every
shape, so a point of the chart is "the whole scene at level N":

================  ==========================================
shape             tessellation at level N
================  ==========================================
sphere            N slices, N/2 stacks (16/32/64/128 by default)
torus             N/2 sides, N rings
teapot            each Bézier patch on an (N/8) x (N/8) grid
square            an (N/8) x (N/8) grid of cells
================  ==========================================
"""

from __future__ import annotations

import numpy as np

from ..records import field, record, replace
from ..verify import meshes
from ..verify.scene import Camera, Light, Scene, SceneError, SceneObject, default_scene

DEFAULT_LEVELS = (16, 32, 64, 128)
QUICK_LEVELS = (16, 64)


@record
class Shape:
    kind: str  # square, sphere, torus, teapot
    params: dict
    model: np.ndarray = field(default_factory=lambda: np.eye(4))
    color: tuple = (1.0, 1.0, 1.0, 1.0)
    #: Object-space positions are given with this offset added (the
    #: float32 case: a sphere "at 1e5 units" whose vertex data is large).
    offset: tuple = (0.0, 0.0, 0.0)

    def mesh(self, level: int) -> meshes.Mesh:
        p = self.params
        if self.kind == "sphere":
            m = meshes.sphere(max(3, level), max(2, level // 2), p.get("radius", 1.0))
        elif self.kind == "torus":
            m = meshes.torus(p.get("inner", 0.25), p.get("outer", 0.75), max(3, level // 2), max(3, level))
        elif self.kind == "teapot":
            m = meshes.teapot(p.get("size", 1.0), max(1, level // 8))
        elif self.kind == "square":
            m = grid_square(p.get("size", 2.0), max(1, level // 8))
        else:
            raise SceneError(f"bench has no analytic {self.kind!r}; use square, sphere, torus or teapot")
        if any(self.offset):
            m = replace(m, positions=m.positions + np.asarray(self.offset, float))
        return m


def grid_square(size: float = 2.0, cells: int = 1) -> meshes.Mesh:
    """The lecture's square (x,y-plane, normal <0,0,1>) as cells x cells quads."""
    if cells <= 1:
        return meshes.square(size)
    h = size / 2
    t = np.linspace(-h, h, cells + 1)
    x, y = np.meshgrid(t, t)
    positions = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    tris = []
    for i in range(cells):
        for j in range(cells):
            a = i * (cells + 1) + j
            b, c, d = a + 1, a + cells + 1, a + cells + 2
            tris += [(a, b, d), (a, d, c)]
    tex = (positions[:, :2] + h) / size
    return meshes.Mesh(f"square({cells}x{cells})", positions, np.tile([0.0, 0.0, 1.0], (x.size, 1)), tex,
                       np.array(tris, np.int64))


@record
class BenchScene:
    """Camera, light, size and background of ``base``; the objects are ``shapes``."""

    base: Scene
    shapes: list
    name: str = "bench"

    @property
    def width(self) -> int:
        return self.base.width

    @property
    def height(self) -> int:
        return self.base.height

    def resized(self, width: int, height: int) -> "BenchScene":
        return BenchScene(replace(self.base, width=width, height=height), self.shapes, self.name)

    def at_level(self, level: int) -> Scene:
        """The verify scene with every shape tessellated at ``level``."""
        objects = [SceneObject(s.mesh(level), s.model, s.color) for s in self.shapes]
        return replace(self.base, objects=objects)


def default_bench_scene(size: int = 256) -> BenchScene:
    """The lecture's four objects, as :func:`glslx.verify.scene.default_scene`
    places them (square 1.6, sphere scaled 0.8, torus (0.25, 0.55), teapot 0.7)."""
    base = default_scene(size, size)
    params = [("square", {"size": 1.6}), ("sphere", {"radius": 1.0}),
              ("torus", {"inner": 0.25, "outer": 0.55}), ("teapot", {"size": 0.7})]
    shapes = [Shape(kind, p, obj.model.copy(), tuple(obj.color)) for (kind, p), obj in zip(params, base.objects)]
    return BenchScene(replace(base, objects=[]), shapes, "lecture")


def single_shape_scene(shape: Shape, size: int = 128, camera: Camera | None = None,
                       light: Light | None = None, name: str = "shape") -> BenchScene:
    """One shape seen from the default camera (or ``camera``), lecture light."""
    base = Scene([], size, size, camera=camera or Camera(eye=(0.0, 0.0, 3.4), fovy=45.0),
                 light=light or Light(), name=name)
    return BenchScene(base, [shape], name)


_MESH_PARAMS = {"square": ("size",), "sphere": ("radius",), "torus": ("inner", "outer"), "teapot": ("size",)}


def load_bench_scene(path) -> BenchScene:
    """A verify scene TOML whose objects are built-in meshes (square, sphere,
    torus, teapot); tessellation keys (slices, grid ...) are ignored: the
    bench sets them per level."""
    from pathlib import Path

    from ..verify.scene import load_scene, load_toml

    path = Path(path)
    scene = load_scene(path)
    raw = load_toml(path)
    tables = raw.get("objects")
    if tables is None:
        default = default_bench_scene(scene.width)
        return BenchScene(replace(default.base, width=scene.width, height=scene.height, camera=scene.camera,
                                  light=scene.light, background=scene.background), default.shapes, scene.name)
    shapes = []
    for i, (table, obj) in enumerate(zip(tables, scene.objects)):
        kind = table.get("mesh")
        if kind not in _MESH_PARAMS:
            raise SceneError(f"[[objects]] #{i + 1}: bench needs an analytic shape (square, sphere, torus, "
                             f"teapot), not {kind!r}")
        params = {k: float(table[k]) for k in _MESH_PARAMS[kind] if k in table}
        color = obj.color if obj.color is not None else scene.material.color
        shapes.append(Shape(kind, params, obj.model.copy(), tuple(color)))
    return BenchScene(replace(scene, objects=[]), shapes, scene.name)
