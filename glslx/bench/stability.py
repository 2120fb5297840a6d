"""The stability suite: scenes where a shading method is known to break.

Each case renders a small scene, measures the error against the exact
image (:mod:`.reference`) and checks its *signature*: the measured
pattern that says "this is the failure, and it is this large".  Where a
lint rule warns about the mistake in the source, the case names it (the
program it renders triggers that rule: ``glslx check`` reports it).

==========================  =====  =========================================================
case                        rule   what breaks
==========================  =====  =========================================================
gouraud-specular            --     a highlight between the vertices of a coarse sphere is lost
normal-by-modelview         W003   normals by the model-view matrix under a non-uniform scale
unnormalized-normal         W004   interpolated normals shorter than 1 darken face interiors
zero-length-normal          --     ``normalize`` of a zero normal (GLSL leaves it undefined)
unclamped-lambert           W005   light below the horizon: the negative cosine eats the ambient
grazing-light               --     per-vertex lighting along the terminator of a side light
homogeneous-divide          W002   ``p.xyz`` without ``/ p.w`` as w approaches 0
float32-far                 --     a sphere at 1e5 units: float32 cancels the vertex offsets
depth-precision             --     a tiny near plane: two surfaces 0.01 apart z-fight
==========================  =====  =========================================================

Zero-length normals: GLSL 1.10 §8.4 defines ``normalize(x)`` as "a vector
in the same direction as x but with a length of 1"; for x = 0 there is
none, and the result is undefined.  The interpreter computes ``x /
length(x)`` = 0/0 = NaN in IEEE arithmetic; ``max(0., NaN)`` stays NaN
(numpy's ``maximum`` propagates NaN); the colour write turns NaN into 0
(:func:`glslx.interp.pipeline.quantise`), so the surface is **black**.
The case records what the GL driver does with the same program and warns
where the two differ (both are allowed).
"""

from __future__ import annotations

import warnings

import numpy as np

from ..records import field, record, replace
from ..verify.scene import Camera, Light, rotation, scaling, translation
from . import methods as M
from .metrics import error_metrics, image_rgb
from .reference import render_reference
from .render import render_once
from .shapes import Shape, single_shape_scene

SIDE_LIGHT = Light(position=(3.0, 0.0, -3.4, 1.0))  # beside the sphere at (0, 0, -3.4): the terminator in view


@record
class CaseResult:
    name: str
    rule: str | None
    measured: dict
    signature: str
    holds: bool
    panels: list = field(default_factory=list)  # (label, image or 2-D map) for the chart
    notes: list = field(default_factory=list)


@record
class Case:
    name: str
    title: str
    rule: str | None
    programs: tuple  # corpus files it renders (the rule fires on the first when rule is set)
    run: object  # (size, backend) -> CaseResult


def _gl_available() -> bool:
    try:
        from ..gl.context import shared_context

        shared_context()
        return True
    except Exception:
        return False


def _diff(ref, image):
    return np.abs(image_rgb(image) - ref.rgb).max(axis=2)


def _erode(mask: np.ndarray, pixels: int = 2) -> np.ndarray:
    out = mask.copy()
    for _ in range(pixels):
        m = out.copy()
        m[1:] &= out[:-1]
        m[:-1] &= out[1:]
        m[:, 1:] &= out[:, :-1]
        m[:, :-1] &= out[:, 1:]
        out = m
    return out


def _mean_in(ref, image, region) -> float:
    d = np.abs(image_rgb(image) - ref.rgb)[region]
    return float(d.mean()) if d.size else 0.0


def _sphere(level_scale=(1.0, 1.0, 1.0), color=(1.0, 0.8, 0.6, 1.0), offset=(0.0, 0.0, 0.0)) -> Shape:
    model = translation(*(-np.asarray(offset))) @ scaling(*level_scale)
    return Shape("sphere", {"radius": 1.0}, model, color, offset=offset)


# -- the cases ------------------------------------------------------------------------

def gouraud_specular(size=128, backend="interp32") -> CaseResult:
    """Blinn-Phong per vertex against per fragment on an 8-slice sphere."""
    shape = _sphere(color=(0.5, 0.4, 0.3, 1.0))  # diffuse <= 0.5, so the highlight does not saturate
    scene = single_shape_scene(shape, size)
    ref = render_reference(scene, M.BLINN_PHONG)
    diffuse_only = render_reference(scene, M.LAMBERT)
    highlight = _erode(ref.mask, 2) & ((ref.rgb - diffuse_only.rgb).max(axis=2) > 0.05)
    vscene = scene.at_level(8)
    uniforms = {"shininess": [M.DEFAULT_SHININESS]}
    vertex = M.program("blinn-vertex", "blinn-vertex", M.BLINN_PHONG, uniforms=uniforms)
    img_v = render_once(vertex, backend, vscene)
    img_f = render_once(M.METHODS["blinn-phong"], backend, vscene)
    ev, ef = _mean_in(ref, img_v, highlight), _mean_in(ref, img_f, highlight)
    peak_ref = float(ref.rgb[highlight].max())
    peak_v = float(image_rgb(img_v)[highlight].max())
    peak_f = float(image_rgb(img_f)[highlight].max())
    measured = {"per_vertex_mean_abs_highlight": ev, "per_fragment_mean_abs_highlight": ef,
                "per_vertex_mean_abs": error_metrics(ref, img_v).mean_abs,
                "per_fragment_mean_abs": error_metrics(ref, img_f).mean_abs,
                "reference_peak": peak_ref, "per_vertex_peak": peak_v, "per_fragment_peak": peak_f,
                "highlight_pixels": int(highlight.sum())}
    holds = ef * 3 <= ev and peak_ref - peak_v >= 0.1 and abs(peak_ref - peak_f) < 0.05
    sig = ("in the highlight (pixels where the specular term adds > 0.05): per-fragment mean error <= 1/3 "
           "of the per-vertex one; the per-vertex peak at least 0.1 below the reference peak, the "
           "per-fragment peak within 0.05 of it")
    return CaseResult("gouraud-specular", None, measured, sig, holds,
                      [("reference (Blinn-Phong)", ref.rgb), ("per vertex, 8 slices", image_rgb(img_v)),
                       ("per fragment, 8 slices", image_rgb(img_f)), ("|per vertex - ref|", _diff(ref, img_v))])


def normal_by_modelview(size=128, backend="interp32") -> CaseResult:
    """W003: under scale (1, 3, 1) the model-view-transformed normal tilts."""
    shape = _sphere(level_scale=(1.0, 3.0, 1.0))
    scene = single_shape_scene(shape, size, camera=Camera(eye=(0.0, 0.0, 9.0), fovy=45.0),
                               light=Light(position=(-1.0, 2.0, 3.0, 1.0)))
    ref = render_reference(scene, M.LAMBERT)
    vscene = scene.at_level(64)
    good = M.program("phong-light0", "phong-light0")
    bad = M.program("normal-by-modelview", "phong-light0")
    img_g, img_b = render_once(good, backend, vscene), render_once(bad, backend, vscene)
    interior = _erode(ref.mask, 2)
    eg, eb = _mean_in(ref, img_g, interior), _mean_in(ref, img_b, interior)
    measured = {"normal_matrix_mean_abs": eg, "modelview_mean_abs": eb}
    holds = eg < 1 / 255 and eb > 0.05
    sig = "inside the silhouette: normal-matrix mean error < 1/255, model-view mean error > 0.05"
    return CaseResult("normal-by-modelview", "W003", measured, sig, holds,
                      [("reference", ref.rgb), ("gl_NormalMatrix", image_rgb(img_g)),
                       ("gl_ModelViewMatrix", image_rgb(img_b)), ("|model-view - ref|", _diff(ref, img_b))])


def unnormalized_normal(size=128, backend="interp32") -> CaseResult:
    """W004: the interpolated normal used without normalize()."""
    scene = single_shape_scene(_sphere(), size)
    ref = render_reference(scene, M.LAMBERT)
    vscene = scene.at_level(16)
    img_n = render_once(M.program("phong-light0", "phong-light0"), backend, vscene)
    img_u = render_once(M.program("phong-light0", "unnormalized"), backend, vscene)
    interior = _erode(ref.mask, 2)
    en, eu = _mean_in(ref, img_n, interior), _mean_in(ref, img_u, interior)
    darker = float((image_rgb(img_u) - image_rgb(img_n))[interior].mean())
    measured = {"normalized_mean_abs": en, "unnormalized_mean_abs": eu, "unnormalized_minus_normalized": darker}
    holds = eu >= 1.4 * en and darker < -1 / 255
    sig = ("16-slice sphere, inside the silhouette: unnormalised error >= 1.4x the normalised one, and the "
           "unnormalised image darker than the normalised one by more than 1/255 on average")
    return CaseResult("unnormalized-normal", "W004", measured, sig, holds,
                      [("reference", ref.rgb), ("normalize(mynorm)", image_rgb(img_n)),
                       ("mynorm as interpolated", image_rgb(img_u)), ("|unnormalised - ref|", _diff(ref, img_u))])


def _zero_normals(attrs):
    attrs = dict(attrs)
    attrs["gl_Normal"] = np.zeros_like(np.asarray(attrs["gl_Normal"], float))
    return attrs


def zero_length_normal(size=128, backend="interp32", with_gl: bool | None = None) -> CaseResult:
    """normalize(vec3(0.)): the interpreter's NaN -> black, against the driver."""
    from .render import draw_list, make_renderer

    scene = single_shape_scene(Shape("square", {"size": 2.0}, np.eye(4), (0.9, 0.9, 0.9, 1.0)), size)
    ref = render_reference(scene, M.LAMBERT)
    vscene = scene.at_level(8)
    method = M.program("lambert-light0", "lambert-light0")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        img_i = render_once(method, backend, vscene, attributes_hook=_zero_normals)
    inside = _erode(ref.mask, 2)
    interp_max = float(image_rgb(img_i)[inside].max())
    measured = {"interpreter_max": interp_max, "reference_mean": float(ref.rgb[inside].mean()),
                "interpreter_mean_abs": _mean_in(ref, img_i, inside)}
    panels = [("reference (unit normals)", ref.rgb), ("interpreter: NaN -> black", image_rgb(img_i))]
    notes = []
    if with_gl is None:
        with_gl = _gl_available()
    if with_gl:
        renderer = make_renderer(method, "gl")
        try:
            img_g = renderer.frame(vscene, draw_list(vscene, method, _zero_normals))
        finally:
            renderer.close()
        gl_rgb = image_rgb(img_g)[inside]
        measured["gl_renderer"] = renderer.renderer
        measured["gl_max"] = float(gl_rgb.max())
        measured["gl_mean"] = float(gl_rgb.mean())
        panels.append((f"GL ({renderer.renderer.split(' (')[0]})", image_rgb(img_g)))
        if measured["gl_max"] > 1 / 255:
            message = (f"normalize(0) differs: the interpreter draws black, {renderer.renderer} draws "
                       f"mean {measured['gl_mean']:.3f} (GLSL leaves it undefined)")
            notes.append(message)
            warnings.warn(message, RuntimeWarning, stacklevel=2)
    holds = interp_max == 0.0
    sig = "the interpreter draws the zero-normal surface black (every channel 0); the GL result is recorded"
    return CaseResult("zero-length-normal", None, measured, sig, holds, panels, notes)


def unclamped_lambert(size=128, backend="interp32") -> CaseResult:
    """W005: ambient + unclamped diffuse, light from the side."""
    scene = single_shape_scene(_sphere(), size, light=SIDE_LIGHT)
    model = M.LightingModel(ambient=0.2, diffuse=0.8)
    ref = render_reference(scene, model)
    vscene = scene.at_level(32)
    img_c = render_once(M.program("phong-light0", "ambient-clamped", model), backend, vscene)
    img_u = render_once(M.program("phong-light0", "ambient-unclamped", model), backend, vscene)
    unlit = _erode(ref.mask, 2) & (np.nan_to_num(ref.cosine, nan=1.0) < 0)
    ec, eu = _mean_in(ref, img_c, unlit), _mean_in(ref, img_u, unlit)
    measured = {"clamped_mean_abs_unlit": ec, "unclamped_mean_abs_unlit": eu,
                "unlit_share": float(unlit.sum() / max(ref.mask.sum(), 1))}
    holds = ec < 2 / 255 and eu > 0.05
    sig = "where the light is below the horizon: clamped mean error < 2/255, unclamped > 0.05 (ambient lost)"
    return CaseResult("unclamped-lambert", "W005", measured, sig, holds,
                      [("reference (ambient 0.2)", ref.rgb), ("max(0., dot)", image_rgb(img_c)),
                       ("dot unclamped", image_rgb(img_u)), ("|unclamped - ref|", _diff(ref, img_u))])


def grazing_light(size=128, backend="interp32") -> CaseResult:
    """Gouraud along the terminator of a side light, 16-slice sphere."""
    scene = single_shape_scene(_sphere(), size, light=SIDE_LIGHT)
    ref = render_reference(scene, M.LAMBERT)
    vscene = scene.at_level(16)
    img_g = render_once(M.program("lambert-light0", "lambert-light0"), backend, vscene)
    img_p = render_once(M.program("phong-light0", "phong-light0"), backend, vscene)
    inside = _erode(ref.mask, 2)
    cos = np.nan_to_num(ref.cosine, nan=-2.0)
    band = inside & (np.abs(cos) < 0.2)
    lit = inside & (cos >= 0.2)
    g_band, g_lit = _mean_in(ref, img_g, band), _mean_in(ref, img_g, lit)
    p_band, p_lit = _mean_in(ref, img_p, band), _mean_in(ref, img_p, lit)
    ratio_band, ratio_lit = g_band / max(p_band, 1e-9), g_lit / max(p_lit, 1e-9)
    measured = {"gouraud_band_mean_abs": g_band, "phong_band_mean_abs": p_band, "gouraud_lit_mean_abs": g_lit,
                "phong_lit_mean_abs": p_lit, "gouraud_over_phong_band": ratio_band,
                "gouraud_over_phong_lit": ratio_lit, "band_share": float(band.sum() / max(inside.sum(), 1))}
    holds = ratio_band >= 2 and ratio_band >= 2 * ratio_lit
    sig = ("16-slice sphere, light from the side: in the terminator band (|cos| < 0.2) Gouraud's mean error "
           ">= 2x Phong's, and that ratio >= 2x the same ratio on the lit part")
    band_map = np.where(band, _diff(ref, img_g), 0.0)
    return CaseResult("grazing-light", None, measured, sig, holds,
                      [("reference, side light", ref.rgb), ("Gouraud, 16 slices", image_rgb(img_g)),
                       ("Phong, 16 slices", image_rgb(img_p)), ("|Gouraud - ref| in the band", band_map)])


def _homogeneous(w):
    def hook(attrs):
        attrs = dict(attrs)
        v = np.asarray(attrs["gl_Vertex"], float).copy()
        v[:, :3] *= w
        v[:, 3] = w
        attrs["gl_Vertex"] = v
        return attrs
    return hook


HOMOGENEOUS_W = (1.0, 0.5, 0.1, 0.01)


def homogeneous_divide(size=128, backend="interp32") -> CaseResult:
    """W002: the same points given as (w x, w y, w z, w), w -> 0."""
    scene = single_shape_scene(_sphere(), size)
    ref = render_reference(scene, M.LAMBERT)
    vscene = scene.at_level(32)
    inside = _erode(ref.mask, 2)
    divide = M.program("phong-light0", "phong-light0")
    nodiv = M.program("no-divide", "phong-light0")
    measured, images = {}, {}
    for w in HOMOGENEOUS_W:
        for label, method in (("divide", divide), ("no_divide", nodiv)):
            img = render_once(method, backend, vscene, attributes_hook=_homogeneous(w))
            measured[f"{label}_w{w:g}"] = _mean_in(ref, img, inside)
            images[(label, w)] = img
    base = measured["divide_w1"]
    holds = (all(abs(measured[f"divide_w{w:g}"] - base) < 1 / 255 for w in HOMOGENEOUS_W)
             and measured["no_divide_w1"] - base < 1 / 255
             and all(measured[f"no_divide_w{w:g}"] > 0.05 for w in HOMOGENEOUS_W if w <= 0.1)
             and measured["no_divide_w0.01"] >= measured["no_divide_w0.1"] >= measured["no_divide_w0.5"])
    sig = ("with the divide the error stays within 1/255 of w = 1 for every w; without it the error "
           "grows as w falls and exceeds 0.05 for w <= 0.1")
    return CaseResult("homogeneous-divide", "W002", measured, sig, holds,
                      [("reference", ref.rgb), ("xyz / w, w = 0.1", image_rgb(images[("divide", 0.1)])),
                       ("xyz, w = 0.1", image_rgb(images[("no_divide", 0.1)])),
                       ("|xyz - ref|, w = 0.1", _diff(ref, images[("no_divide", 0.1)]))])


FAR_OFFSETS = {"0": 0.0, "1e4": 1e4, "1e5": 1e5, "1e6": 1e6}


def float32_far(size=128, backend="interp32") -> CaseResult:
    """The vertex data of a unit sphere at x = 1e4 .. 1e6; the model matrix
    brings it back in front of the camera."""
    method = M.program("phong-light0", "phong-light0")
    measured, images = {}, {}
    ref0 = None
    for key, offset in FAR_OFFSETS.items():
        scene = single_shape_scene(_sphere(offset=(offset, 0.0, 0.0)), size)
        ref = render_reference(scene, M.LAMBERT)
        ref0 = ref0 or ref
        vscene = scene.at_level(32)
        for b in ("interp32", "interp64"):
            img = render_once(method, b, vscene)
            measured[f"{b}_at_{key}"] = error_metrics(ref, img).mean_abs
            images[(b, key)] = img
    holds = (all(abs(measured[f"interp64_at_{k}"] - measured["interp64_at_0"]) < 0.5 / 255 for k in FAR_OFFSETS)
             and measured["interp32_at_1e6"] >= 3 * measured["interp32_at_0"]
             and abs(measured["interp32_at_1e5"] - measured["interp32_at_0"]) < 0.5 / 255)
    sig = ("float64: the error does not move (within 0.5/255) up to 1e6; float32: unchanged at 1e5 "
           "(its 1/128-unit spacing is below a pixel here), >= 3x the error at 0 at 1e6 (spacing 1/16 unit)")
    return CaseResult("float32-far", None, measured, sig, holds,
                      [("reference", ref0.rgb), ("float64 at 1e6", image_rgb(images[("interp64", "1e6")])),
                       ("float32 at 1e5", image_rgb(images[("interp32", "1e5")])),
                       ("float32 at 1e6", image_rgb(images[("interp32", "1e6")])),
                       ("|float32 at 1e6 - ref|", _diff(ref0, images[("interp32", "1e6")]))])


NEAR_PLANES = (1.0, 1e-2, 1e-4, 1e-5)
DEPTH_GAP = 0.01


def depth_precision(size=128, backend="interp32", with_gl: bool | None = None) -> CaseResult:
    """Two surfaces a gap g apart along the view ray at distance d get
    window depths about n g / d^2 apart (depth = 1 - n / d for d >> n):
    under the 2^-24 step of a 24-bit buffer (or of float32 near 1) they
    tie and round either way, pixel by pixel.  Here a red square 0.01 in
    front of a blue one, tilted 60° (g = 0.02), 6 units away; near 1 .. 1e-5."""
    tilt = rotation(-60.0, 1.0, 0.0, 0.0)  # depth varies across the squares, so rounding varies too
    front = Shape("square", {"size": 2.0}, tilt, (1.0, 0.2, 0.2, 1.0))
    back = Shape("square", {"size": 2.0}, tilt @ translation(0, 0, -DEPTH_GAP), (0.2, 0.2, 1.0, 1.0))
    method = M.program("phong-light0", "phong-light0")
    backends = ["interp32", "interp64"]
    if with_gl is None:
        with_gl = _gl_available()
    if with_gl:
        backends.append("gl")
    measured, images = {}, {}
    for near in NEAR_PLANES:
        camera = Camera(eye=(0.0, 0.0, 6.0), fovy=30.0, near=near, far=20.0)
        scene = single_shape_scene(front, size, camera=camera)
        scene = replace(scene, shapes=[front, back])
        vscene = scene.at_level(8)
        ref = render_reference(scene, M.LAMBERT)
        inside = _erode(ref.mask, 1)
        for b in backends:
            img = image_rgb(render_once(method, b, vscene))
            front_lost = inside & ~(img[..., 0] > img[..., 2])  # the red front square does not show
            name = "gl" if b == "gl" else b
            measured[f"{name}_share_near_{near:g}"] = float(front_lost.sum() / max(inside.sum(), 1))
            images[(b, near)] = img
    holds = (all(measured[f"{b}_share_near_1"] == 0 for b in backends)
             and measured["interp32_share_near_1e-05"] >= 0.05
             and measured["interp64_share_near_1e-05"] < 0.01
             and (not with_gl or measured["gl_share_near_1e-05"] >= 0.05))
    sig = ("the front square wins every pixel at near = 1 on every back end; at near = 1e-5 it loses >= 5 % "
           "of them in float32 (and on GL's depth buffer), < 1 % in float64")
    panels = [(f"{b}, near 1e-5", images[(b, 1e-5)]) for b in backends]
    return CaseResult("depth-precision", None, measured, sig, holds,
                      [("float32, near 1", images[("interp32", 1.0)])] + panels)


CASES = {
    "gouraud-specular": Case("gouraud-specular", "Gouraud misses a specular highlight", None,
                             ("bench/blinn-vertex.vert", "bench/blinn-phong.frag"), gouraud_specular),
    "normal-by-modelview": Case("normal-by-modelview", "Normals by the model-view matrix under scale (1, 3, 1)",
                                "W003", ("bench/normal-by-modelview.vert",), normal_by_modelview),
    "unnormalized-normal": Case("unnormalized-normal", "Unnormalised interpolated normals", "W004",
                                ("bench/unnormalized.frag",), unnormalized_normal),
    "zero-length-normal": Case("zero-length-normal", "normalize() of a zero-length normal", None,
                               ("bench/lambert-light0.vert",), zero_length_normal),
    "unclamped-lambert": Case("unclamped-lambert", "Light below the horizon without the clamp", "W005",
                              ("bench/ambient-unclamped.frag",), unclamped_lambert),
    "grazing-light": Case("grazing-light", "Grazing light along the terminator", None,
                          ("bench/lambert-light0.vert",), grazing_light),
    "homogeneous-divide": Case("homogeneous-divide", "The homogeneous divide as w approaches 0", "W002",
                               ("bench/no-divide.vert",), homogeneous_divide),
    "float32-far": Case("float32-far", "float32 at large coordinates (a sphere at 1e5 units)", None,
                        ("bench/phong-light0.vert",), float32_far),
    "depth-precision": Case("depth-precision", "Depth-buffer precision with a tiny near plane", None,
                            ("bench/phong-light0.vert",), depth_precision),
}


def run_case(name: str, size: int = 128) -> CaseResult:
    return CASES[name].run(size)
