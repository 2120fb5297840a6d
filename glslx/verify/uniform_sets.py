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
* a ``sampler2D`` the scene binds no texture to gets a free texture unit
  and an 8x8 RGBA texture of components in [0.25, 1.0] (alpha 1).  Other
  sampler kinds are left as they are (listed as unset).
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
    unset: list = field(default_factory=list)  # uniforms left as they are (other sampler kinds)

    def describe(self, digits: int = 3) -> str:
        parts = []
        for name, values in self.uniforms.items():
            shown = ", ".join(f"{v:.{digits}g}" if isinstance(v, float) else str(v) for v in values)
            parts.append(f"{name} = {shown if len(values) == 1 else '(' + shown + ')'}")
        for tex in self.textures:
            parts.append(f"texture unit {tex.unit}: 8x8 seeded RGBA")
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
        units = {t.unit for t in scene.textures}
        for name, t in unset.items():
            if isinstance(t, SamplerType):
                if t.dim == "2D" and not t.shadow and not t.arrayed:
                    unit = next(u for u in range(16) if u not in units)
                    units.add(unit)
                    chosen.uniforms[name] = [unit]
                    image = np.ones((8, 8, 4))
                    image[..., :3] = rng.uniform(0.25, 1.0, (8, 8, 3))
                    chosen.textures.append(TextureSpec(unit, image, "linear"))
                else:
                    chosen.unset.append(name)
                continue
            for leaf, values in _leaves(name, t, rng):
                chosen.uniforms[leaf] = values
        sets.append(chosen)
    return sets


def _leaves(name: str, t, rng):
    """(uniform path, numbers) of every leaf of a uniform of type ``t``."""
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
        return
    else:
        size = t.size if isinstance(t, VectorType) else 1
        kind = t.kind
        if kind is ScalarKind.BOOL:
            yield name, [int(v) for v in rng.integers(0, 2, size)]
        elif kind in (ScalarKind.INT, ScalarKind.UINT):
            yield name, [int(v) for v in rng.integers(1, 4, size)]
        else:
            yield name, [round(float(v), 4) for v in rng.uniform(0.25, 1.0, size)]
