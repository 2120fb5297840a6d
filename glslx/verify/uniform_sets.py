"""Values for the uniforms and textures a scene does not set.

A uniform the application never sets is 0 in GL (GL 2.1 §2.15.3: "all
active uniforms are initialized to zero" when a program links), and a
program computing with all zeros often computes nothing -- or the
undefined (``log2(0.0)``, ``normalize(vec3(0.0))``), which renders
differently on each implementation and tells nothing about a translation.
So verify gives each uniform the scene leaves unset a deterministic,
non-degenerate value, in several sets, each drawn from a seeded generator
(``numpy.random.default_rng((seed, set))``): ``--seed`` reproduces them,
and each set is printed.

* ``float`` components lie in [0.25, 1.0] (not zero, not negative, a
  colour, a weight, an exponent's base alike); ``int`` in 1..3; ``bool``
  either;
* a matrix is the identity plus components in [-0.2, 0.2] (invertible);
* arrays and structs get a value per element and member;
* every sampler the scene does not set gets a texture unit of its own,
  distinct from every other sampler's and from the scene's textures (GL
  2.1 §2.15.3: "It is not allowed to have variables of different sampler
  types pointing to the same texture image unit" -- an unset sampler is
  0, and two of them would share unit 0).  A ``sampler1D``, ``sampler2D``,
  ``sampler3D`` or ``samplerCube`` gets a seeded RGBA texture of its own
  kind, 8 texels a side (an 8-texel row, an 8x8 image, an 8x8x8 volume,
  six 8x8 faces), components in [0.25, 1.0] and alpha 1; the other kinds
  (shadow, array, rectangle and integer samplers) an empty unit, which both back
  ends read as (0, 0, 0, 1): GL 2.1 §3.11.2 gives (0, 0, 0, 1) for a
  sampler whose texture is not complete (§3.8.10), and a unit's default
  texture object has no image.
"""

from __future__ import annotations

import numpy as np

from ..records import field, record
from ..types import ArrayType, MatrixType, SamplerType, ScalarKind, StructType, VectorType
from .scene import Scene, TextureSpec

#: How many uniform sets verify draws when the scene leaves uniforms unset.
DEFAULT_SETS = 3


@record
class UniformSet:
    """One set of generated values: ``uniforms`` (name -> numbers, the
    scene's ``[uniforms]`` form) and ``textures`` to add to the scene."""

    index: int
    seed: int
    uniforms: dict = field(default_factory=dict)
    textures: list = field(default_factory=list)
    unset: list = field(default_factory=list)  # uniforms left as they are
    #: sampler uniform path -> (unit, what it reads: "8x8 seeded RGBA 2D", ... or "empty")
    samplers: dict = field(default_factory=dict)

    def describe(self, digits: int = 3) -> str:
        parts = []
        for name, values in self.uniforms.items():
            if name in self.samplers:
                unit, texture = self.samplers[name]
                parts.append(f"{name} = unit {unit}: " + (f"{texture} texture" if texture != "empty"
                                                            else "no texture (reads (0, 0, 0, 1))"))
                continue
            shown = ", ".join(f"{v:.{digits}g}" if isinstance(v, float) else str(v) for v in values)
            parts.append(f"{name} = {shown if len(values) == 1 else '(' + shown + ')'}")
        if self.unset:
            parts.append("not set: " + ", ".join(self.unset))
        return "; ".join(parts)

    def apply(self, scene: Scene) -> Scene:
        """A copy of ``scene`` with these values added (the scene's own win)."""
        from ..records import replace

        return replace(scene, uniforms={**self.uniforms, **scene.uniforms}, textures=list(scene.textures) + self.textures)


def unset_uniforms(uniform_types: dict, scene: Scene) -> dict:
    """The uniforms (name -> type) that ``scene`` gives no value, in name order."""
    given = {name.split("[", 1)[0].split(".", 1)[0] for name in scene.uniforms}
    given |= set(scene.bound_uniforms or ())  # the engine's matrices (:mod:`.engine`)
    return {name: t for name, t in sorted(uniform_types.items()) if name not in given}


def uniform_sets(uniform_types: dict, scene: Scene, seed: int = 0, count: int = DEFAULT_SETS) -> list[UniformSet]:
    """``count`` seeded sets for the uniforms ``scene`` leaves unset (none
    when it sets them all)."""
    unset = unset_uniforms(uniform_types, scene)
    if not unset:
        return []
    sets = []
    for index in range(count):
        rng = np.random.default_rng((seed, index))
        chosen = UniformSet(index + 1, seed)
        units = {t.unit for t in scene.textures} | _scene_units(scene, uniform_types)
        for name, t in unset.items():
            for leaf, values in _leaves(name, t, rng):
                if not isinstance(values, SamplerType):
                    chosen.uniforms[leaf] = values
                    continue
                sampler = values
                unit = next((u for u in range(_UNITS) if u not in units), None)
                if unit is None:  # more samplers than units: left as they are
                    chosen.unset.append(leaf)
                    continue
                units.add(unit)
                chosen.uniforms[leaf] = [unit]
                shape = _SHAPES.get(sampler.dim) if not (sampler.shadow or sampler.arrayed) else None
                if shape is None or sampler.kind is not ScalarKind.FLOAT:
                    chosen.samplers[leaf] = (unit, "empty")
                    continue
                image = np.ones((*shape, 4))
                image[..., :3] = rng.uniform(0.25, 1.0, (*shape, 3))
                if sampler.dim == "Cube":
                    _same_edges(image, rng)
                chosen.textures.append(TextureSpec(unit, image, "linear", sampler.dim))
                chosen.samplers[leaf] = (unit, f"{_SIZES[sampler.dim]} seeded RGBA {sampler.dim}")
        sets.append(chosen)
    return sets


#: texture units verify hands out (GL 2.1's minimum of combined units is 2; Mesa has 16 and more)
_UNITS = 16
#: the shape of the seeded texture of each sampler kind (with the components last)
_SHAPES = {"1D": (1, 8), "2D": (8, 8), "3D": (8, 8, 8), "Cube": (6, 8, 8)}
_SIZES = {"1D": "8", "2D": "8x8", "3D": "8x8x8", "Cube": "6 faces 8x8"}


def _sampler_of(t):
    while isinstance(t, ArrayType):
        t = t.element
    return t


def _same_edges(faces: np.ndarray, rng) -> None:
    """Give the edge texels of every face of a cube map one colour.  A
    lookup within half a texel of a face's edge filters that face's edge
    texels (GL 2.1 §3.8.6, ``CLAMP_TO_EDGE``; the interpreter) or, where an
    implementation filters across the seams (ARB_seamless_cube_map, as
    llvmpipe was seen to do: the seeded cube maps FAILed there with random
    edges), those of the face next to it too: with one colour on every
    edge both read the same."""
    colour = rng.uniform(0.25, 1.0, 3)
    for edge in (np.s_[:, 0, :], np.s_[:, -1, :], np.s_[:, :, 0], np.s_[:, :, -1]):
        faces[edge + (np.s_[:3],)] = colour


def _scene_units(scene: Scene, uniform_types: dict) -> set:
    """The units the scene's own sampler uniforms name."""
    units = set()
    for name, values in scene.uniforms.items():
        t = uniform_types.get(name.split("[", 1)[0].split(".", 1)[0])
        if isinstance(_sampler_of(t), SamplerType):
            units.update(int(v) for v in values)
    return units


def _leaves(name: str, t, rng):
    """(uniform path, numbers) of every leaf of a uniform of type ``t``;
    for a sampler its type instead (its unit and texture are chosen apart)."""
    if isinstance(t, ArrayType):
        for i in range(t.size or 1):
            yield from _leaves(f"{name}[{i}]", t.element, rng)
    elif isinstance(t, StructType):
        for member in t.fields:
            yield from _leaves(f"{name}.{member.name}", member.type, rng)
    elif isinstance(t, MatrixType):
        m = np.eye(t.cols, t.rows) + rng.uniform(-0.2, 0.2, (t.cols, t.rows))
        yield name, [round(float(v), 4) for v in m.reshape(-1)]
    elif isinstance(t, SamplerType):
        yield name, t
    else:
        size = t.size if isinstance(t, VectorType) else 1
        kind = t.kind
        if kind is ScalarKind.BOOL:
            yield name, [int(v) for v in rng.integers(0, 2, size)]
        elif kind in (ScalarKind.INT, ScalarKind.UINT):
            yield name, [int(v) for v in rng.integers(1, 4, size)]
        else:
            yield name, [round(float(v), 4) for v in rng.uniform(0.25, 1.0, size)]
