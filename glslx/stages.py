"""Shader stages and how a file name tells them."""

from __future__ import annotations

STAGES = ("vertex", "fragment", "geometry", "tess_control", "tess_evaluation", "compute")

# Longest suffix first, so `x.vert.glsl` is vertex, not an unknown `.glsl`.
_SUFFIXES = (
    (".vert.glsl", "vertex"), (".vs.glsl", "vertex"), (".frag.glsl", "fragment"),
    (".fs.glsl", "fragment"), (".geom.glsl", "geometry"), (".gs.glsl", "geometry"),
    (".tesc.glsl", "tess_control"), (".tese.glsl", "tess_evaluation"), (".comp.glsl", "compute"),
    (".vert", "vertex"), (".vsh", "vertex"), (".vs", "vertex"), (".vp", "vertex"),
    (".frag", "fragment"), (".fsh", "fragment"), (".fs", "fragment"), (".fp", "fragment"),
    (".geom", "geometry"), (".gsh", "geometry"), (".gs", "geometry"),
    (".tesc", "tess_control"), (".tese", "tess_evaluation"), (".comp", "compute"),
)

ALIASES = {
    "vert": "vertex", "vs": "vertex", "vertex": "vertex",
    "frag": "fragment", "fs": "fragment", "fragment": "fragment",
    "geom": "geometry", "gs": "geometry", "geometry": "geometry",
    "tesc": "tess_control", "tese": "tess_evaluation", "comp": "compute",
}


def stage_from_filename(name: str) -> str | None:
    """The stage a file name implies (``lit.vert`` -> ``vertex``), or None."""
    lower = name.lower()
    for suffix, stage in _SUFFIXES:
        if lower.endswith(suffix):
            return stage
    return None


def stem_of(name: str) -> str:
    """The program stem of a shader file name: ``phong.vert`` -> ``phong``."""
    lower = name.lower()
    for suffix, _ in _SUFFIXES:
        if lower.endswith(suffix):
            return name[: len(name) - len(suffix)]
    return name.rsplit(".", 1)[0]
