"""The four shading methods of the benchmark, as GLSL 1.10 programs.

* ``flat`` -- "compute a normal for each facet ... and use these for
  lighting computations" (the lecture).  Chosen implementation: a vertex
  stream whose ``gl_Normal`` is each triangle's facet normal, duplicated at
  its three corners (:func:`facet_normal_attributes`), lit per vertex by
  ``corpus/bench/flat.vert``.  (The alternative, a facet normal from
  ``cross(dFdx(p), dFdy(p))`` per fragment, depends on derivative
  precision at triangle edges, which drivers are allowed to approximate;
  the facet stream is exact on every back end.)
* ``gouraud`` -- the lecture's per-vertex Lambert program
  (``corpus/lambert/lambert.*``): "compute a normal at each vertex, then do
  lighting computations at each vertex ... interpolate colors".
* ``phong`` -- per-fragment Lambert (``corpus/lambert/phong.*``): "we
  interpolate normals, and then do the lighting computations at the
  fragment level".
* ``blinn-phong`` -- Lambert diffuse plus a Blinn-Phong highlight per
  fragment (``corpus/bench/blinn-phong.*``), ``uniform float shininess``.

The first three approximate the Lambertian model ``color * max(0, dot(L, N))``
and are measured against the Lambert reference; ``blinn-phong`` against the
Blinn-Phong reference (:mod:`.reference`).  The light is the lecture's:
``(-1, 2, 3)`` in camera coordinates (``corpus/lambert`` has it as a
constant, ``corpus/bench`` reads it from light 0, which the scenes set to
the same point).
"""

from __future__ import annotations

from pathlib import Path

from ..records import field, record

#: The bench's shaders: ``glslx/corpus`` (in a wheel; a link to the
#: checkout's ``corpus/`` in a checkout), so ``glslx bench`` runs installed.
CORPUS = Path(__file__).resolve().parent.parent / "corpus"

#: The specular strength the Blinn-Phong programs use (``* 0.5``).
SPECULAR_STRENGTH = 0.5
DEFAULT_SHININESS = 32.0


@record(frozen=True)
class LightingModel:
    """What a method approximates: ``ambient + diffuse * max(0, cos)`` times
    the colour, plus ``specular * pow(max(0, dot(N, H)), shininess)`` where
    the light is above the horizon."""

    ambient: float = 0.0
    diffuse: float = 1.0
    specular: float = 0.0
    shininess: float = DEFAULT_SHININESS


LAMBERT = LightingModel()
BLINN_PHONG = LightingModel(specular=SPECULAR_STRENGTH)


@record(frozen=True)
class Method:
    name: str
    label: str
    vertex: Path
    fragment: Path
    model: LightingModel
    facet_normals: bool = False
    uniforms: dict = field(default_factory=dict, compare=False)  # compare=False: out of the hash too, as in dataclasses

    def sources(self) -> tuple[str, str]:
        return self.vertex.read_text(), self.fragment.read_text()

    @property
    def names(self) -> tuple[str, str]:
        return self.vertex.name, self.fragment.name


def _pair(folder: str, stem: str, fragment_stem: str | None = None) -> tuple[Path, Path]:
    return CORPUS / folder / f"{stem}.vert", CORPUS / folder / f"{fragment_stem or stem}.frag"


METHODS = {
    "flat": Method("flat", "flat (facet normals)", *_pair("bench", "flat"), LAMBERT, facet_normals=True),
    "gouraud": Method("gouraud", "Gouraud (per-vertex Lambert)", *_pair("lambert", "lambert"), LAMBERT),
    "phong": Method("phong", "Phong (per-fragment Lambert)", *_pair("lambert", "phong"), LAMBERT),
    "blinn-phong": Method("blinn-phong", "Blinn-Phong (per-fragment)", *_pair("bench", "blinn-phong"), BLINN_PHONG,
                          uniforms={"shininess": [DEFAULT_SHININESS]}),
}


def program(vertex_stem: str, fragment_stem: str, model: LightingModel = LAMBERT, *, folder: str = "bench",
            uniforms: dict | None = None, facet_normals: bool = False) -> Method:
    """A program of ``corpus/<folder>/`` as a method (the stability cases)."""
    vertex, fragment = _pair(folder, vertex_stem, fragment_stem)
    return Method(f"{vertex_stem}+{fragment_stem}", f"{vertex.name} + {fragment.name}", vertex, fragment,
                  model, facet_normals, dict(uniforms or {}))


def facet_normal_attributes(attributes: dict):
    """Per-corner attributes of a ``GL_TRIANGLES`` draw with ``gl_Normal``
    replaced by each triangle's unit facet normal (edge cross product; the
    meshes are counter-clockwise about their normals, so it points out)."""
    import numpy as np

    p = np.asarray(attributes["gl_Vertex"], float)[:, :3].reshape(-1, 3, 3)
    face = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    length = np.linalg.norm(face, axis=1, keepdims=True)
    face = face / np.where(length == 0, 1, length)
    out = dict(attributes)
    out["gl_Normal"] = np.repeat(face, 3, axis=0)
    return out
