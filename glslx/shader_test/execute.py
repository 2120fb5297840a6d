"""The ``[test]`` commands of a ``.shader_test``, one method each.

Window coordinates have their origin at the bottom left (GL).  Probes
compare like piglit's ``piglit_probe_pixel_rgb[a]``: a channel fails when
``|observed - expected| > piglit_tolerance`` (0.01 by default).
"""

from __future__ import annotations

import numpy as np

from ..interp import texture as T
from ..interp.pipeline import InterpreterLimit, check_draw_count, draw, quantise
from ..interp.uniforms import set_path
from ..render.state import FixedFunctionState, frustum_matrix, ortho_matrix
from . import commands as C


class Session:
    def __init__(self, program, framebuffer, test):
        self.program = program
        self.fb = framebuffer
        self.state = FixedFunctionState()
        self.textures: dict = {}
        self.active_unit = 0
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.tolerance = [0.01] * 4
        self.vertex_data = C.parse_vertex_data(test.sections.get("vertex data", []))
        self.last_failure = ""

    # -- dispatch -----------------------------------------------------------
    def execute(self, line: str) -> bool:
        """Run one command; False when a probe fails or the command is unknown."""
        words = line.split()
        head = words[0]
        if head == "clear" and len(words) > 1 and words[1] == "color":
            self.clear_color = tuple(C.numbers(line)[:4])
            return True
        if head == "clear":
            self.fb.color[:] = quantise(np.asarray(self.clear_color))
            if len(words) > 1 and words[1] == "depth":
                self.fb.depth[:] = 1.0
            return True
        if head == "draw":
            return self._draw(words, line)
        if head in ("probe", "relative"):
            return self._probe(line)
        if head == "uniform":
            return self._uniform(words)
        if head == "ortho":
            values = C.numbers(line)
            if len(values) >= 4:
                self.state.projection = ortho_matrix(*values[:4], -1, 1)
            else:
                self.state.projection = ortho_matrix(0, self.fb.width, 0, self.fb.height, -1, 1)
            self.state.modelview = np.eye(4)
            return True
        if head == "frustum":
            self.state.projection = frustum_matrix(*C.numbers(line)[:6])
            self.state.modelview = np.eye(4)
            return True
        if head in ("enable", "disable"):
            return self._enable(words[1], head == "enable")
        if head == "clip" and len(words) >= 7:
            index = int(words[2])
            plane = np.array([float(w) for w in words[3:7]])
            self.state.clip_planes[index] = plane @ np.linalg.inv(self.state.modelview)
            return True
        if head == "shade":
            self.state.flat_shading = words[-1] == "flat"
            return True
        if head == "color":
            self.state.current_color = np.array(C.numbers(line)[:4])
            return True
        if head == "tolerance":
            self.tolerance = C.numbers(line)[:4]
            return True
        if head == "texture":
            return self._texture(words, line)
        if head == "texparameter":
            return self._texparameter(words)
        if head in ("hint", "link"):
            return True
        self.last_failure = f"unknown command `{line}`"
        return False

    # -- drawing ----------------------------------------------------------
    def _draw(self, words, line) -> bool:
        try:
            return self._draw_checked(words, line)
        except InterpreterLimit as error:
            self.last_failure = f"`{line}`: {error}"
            return False

    def _draw_checked(self, words, line) -> bool:
        if words[1] == "rect":
            attrs = C.rect_attributes(words, line, self.fb.width, self.fb.height)
            draw(self.program, self.fb, self.state, attrs, 4, "GL_TRIANGLE_STRIP", self.textures)
            return True
        if words[1] == "arrays":
            mode, first, count = words[2], int(words[3]), int(words[4])
            check_draw_count(count)
            attrs = {}
            for name, data in self.vertex_data.columns.items():
                attrs[name] = data[first:first + count]
            draw(self.program, self.fb, self.state, attrs, count, mode, self.textures)
            return True
        self.last_failure = f"unsupported draw `{line}`"
        return False

    # -- probes -----------------------------------------------------------
    def _probe(self, line: str) -> bool:
        relative = line.startswith("relative")
        body = line.split(None, 1)[1] if relative else line
        warn_only = " warn " in f" {body} "
        if warn_only:
            # ``probe warn``: piglit reports a mismatch as a warning, not a failure.
            return True
        words = body.split()
        rgba = "rgba" in words[1:3]
        values = C.numbers(body)
        channels = 4 if rgba else 3
        if words[1] == "all":
            x, y, w, h = 0, 0, self.fb.width, self.fb.height
            expected = values[:channels]
        elif words[1] == "rect":
            x, y, w, h = values[:4]
            expected = values[4:4 + channels]
            if relative:
                x, y, w, h = x * self.fb.width, y * self.fb.height, w * self.fb.width, h * self.fb.height
        else:
            x, y = values[:2]
            if relative:
                x, y = min(x * self.fb.width, self.fb.width - 1), min(y * self.fb.height, self.fb.height - 1)
            w = h = 1
            expected = values[2:2 + channels]
        x, y, w, h = int(x), int(y), int(w), int(h)
        region = self.fb.color[y:y + h, x:x + w, :channels]
        if region.size == 0:
            self.last_failure = f"probe outside the window: {line}"
            return False
        diff = np.abs(region - np.asarray(expected)[None, None, :])
        bad = np.any(diff > np.asarray(self.tolerance[:channels]) + 1e-6, axis=2)
        if bad.any():
            py, px = np.argwhere(bad)[0]
            observed = region[py, px]
            self.last_failure = (f"probe at ({x + px}, {y + py}): expected {_rgba(expected)}, "
                                 f"observed {_rgba(observed)}")
            return False
        return True

    # -- uniforms ---------------------------------------------------------
    def _uniform(self, words) -> bool:
        type_name, name = words[1], words[2]
        values = C.parse_uniform_values(type_name, words[3:])
        path = C.uniform_path(name)
        root = path[0]
        if root not in self.program.uniforms:
            return True  # an inactive uniform: GL ignores location -1
        t = self.program.uniform_types[root]
        self.program.uniforms[root] = set_path(self.program.uniforms[root], t, path[1:], values)
        return True

    # -- state ------------------------------------------------------------
    def _enable(self, what: str, on: bool) -> bool:
        if what == "GL_VERTEX_PROGRAM_TWO_SIDE":
            self.state.two_side = on
        elif what.startswith("GL_CLIP_PLANE"):
            self.state.clip_enabled[int(what[len("GL_CLIP_PLANE"):])] = on
        elif what == "GL_DEPTH_TEST":
            self.state.depth_test = on
        return True

    def _texture(self, words, line) -> bool:
        if words[1] == "rgbw" and words[2] in ("1D", "3D"):
            unit = int(words[3])
            self.active_unit = unit
            image = RGBW_1D if words[2] == "1D" else RGBW_3D
            self.textures[unit] = T.Texture(words[2], [image.copy()], min_filter="nearest",
                                            mag_filter="nearest", wrap=["clamp_to_edge"] * 3)
            return True
        if words[1] == "rgbw" and words[2] in ("1DArray", "2DArray"):
            # piglit_array_texture: "each slice is a different color ... red,
            # green, blue, white, red, green, ..."; nearest filtering.
            unit = int(words[3])
            self.active_unit = unit
            sizes = [int(v) for v in C.numbers(" ".join(words[4:]))]
            w, h, layers = (sizes[0], 1, sizes[1]) if words[2] == "1DArray" else sizes[:3]
            colours = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 1, 1]], float)
            image = np.zeros((layers, h, w, 4))
            image[:] = colours[np.arange(layers) % 4][:, None, None, :]
            self.textures[unit] = T.Texture(words[2], [image], min_filter="nearest", mag_filter="nearest",
                                            wrap=["clamp_to_edge"] * 3)
            self.active_unit = unit
            return True
        kind, unit = words[1], int(words[2])
        if kind == "miptree":
            # piglit_miptree_texture: "a 8x8 mipmapped texture whose layers
            # contain solid r, g, b, and w", NEAREST_MIPMAP_NEAREST, clamped.
            self.active_unit = unit
            colours = ([1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 1, 1])
            levels = [np.tile(np.array(c, float), (1, 8 >> i, 8 >> i, 1)) for i, c in enumerate(colours)]
            self.textures[unit] = T.Texture("2D", levels, min_filter="nearest_mipmap_nearest",
                                            mag_filter="nearest", wrap=["clamp_to_edge"] * 3)
            return True
        values = C.numbers(" ".join(words[3:]))
        self.active_unit = unit
        if kind == "rgbw":
            w, h = int(values[0]), int(values[1])
            self.textures[unit] = T.Texture("2D", [quantise(rgbw_image(w, h))], min_filter="nearest",
                                            mag_filter="nearest", wrap=["clamp_to_edge"] * 3)
            return True
        if kind == "checkerboard":
            w, h = int(values[1]), int(values[2])  # values[0]: the mip level (one level here)
            black, white = values[3:7], values[7:11]
            image = checkerboard_image(w, h, w // 2, h // 2, black, white)
            self.textures[unit] = T.Texture("2D", [quantise(image)], min_filter="nearest", mag_filter="nearest",
                                            wrap=["clamp_to_edge"] * 3)
            return True
        if kind in ("shadow1D", "shadow2D", "shadowRect", "shadow1DArray", "shadow2DArray"):
            # piglit_depth_texture: depth ramps 0..1 along x, every row and
            # layer alike; shadow1DArray's second size is its layer count.
            w = int(values[0])
            h = int(values[1]) if kind in ("shadow2D", "shadowRect", "shadow2DArray") and len(values) > 1 else 1
            layers = int(values[1]) if kind == "shadow1DArray" and len(values) > 1 else \
                int(values[2]) if kind == "shadow2DArray" and len(values) > 2 else 1
            ramp = np.arange(w) / max(w - 1, 1)
            image = np.zeros((layers, h, w, 4))
            image[..., :] = ramp[None, None, :, None]
            target = {"shadowRect": "2DRect"}.get(kind, kind[len("shadow"):])
            self.textures[unit] = T.Texture(target, [image], min_filter="nearest", mag_filter="nearest",
                                            wrap=["clamp_to_edge"] * 3, compare=True, compare_func="greater")
            return True
        self.last_failure = f"unsupported texture command `{line}`"
        return False

    def _texparameter(self, words) -> bool:
        tex = self.textures.get(self.active_unit)
        if tex is None:
            return True
        parameter, value = words[2], words[3] if len(words) > 3 else ""
        if parameter == "min":
            tex.min_filter = value
        elif parameter == "mag":
            tex.mag_filter = value
        elif parameter.startswith("wrap_"):
            axis = "str".index(parameter[-1])
            tex.wrap[axis] = value
        elif parameter == "compare_func":
            tex.compare_func = value
        elif parameter == "depth_mode":
            tex.depth_mode = value
        elif parameter == "border_color":
            tex.border = tuple(C.numbers(" ".join(words[3:]))[:4])
        return True


#: piglit's 1D rgbw texture: red, green, blue, white texels.
RGBW_1D = np.array([[[[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 1, 1]]]], float)
#: piglit's 3D rgbw texture (2x2x2): the rgbw quadrants in slice 0; yellow,
#: magenta, cyan, black in slice 1.
RGBW_3D = np.array([[[[1, 0, 0, 1], [0, 1, 0, 1]], [[0, 0, 1, 1], [1, 1, 1, 1]]],
                    [[[1, 1, 0, 1], [1, 0, 1, 1]], [[0, 1, 1, 1], [0, 0, 0, 1]]]], float)


def rgbw_image(w: int, h: int) -> np.ndarray:
    """piglit's rgbw texture: red bottom left, green bottom right, blue top
    left, white top right (alpha 1)."""
    image = np.zeros((1, h, w, 4))
    colours = {(0, 0): (1, 0, 0, 1), (1, 0): (0, 1, 0, 1), (0, 1): (0, 0, 1, 1), (1, 1): (1, 1, 1, 1)}
    for (qx, qy), colour in colours.items():
        xs = slice(0, w // 2) if qx == 0 else slice(w // 2, w)
        ys = slice(0, h // 2) if qy == 0 else slice(h // 2, h)
        image[0, ys, xs] = colour
    return image


def checkerboard_image(w, h, square_w, square_h, black, white) -> np.ndarray:
    """piglit's checkerboard: ``white`` where (column / square_w) xor (row / square_h) is odd."""
    ys, xs = np.mgrid[0:h, 0:w]
    odd = ((xs // max(square_w, 1)) ^ (ys // max(square_h, 1))) & 1
    image = np.where(odd[..., None].astype(bool), np.asarray(white), np.asarray(black))
    return image[None].astype(float)


def _rgba(values) -> str:
    """``(0.5, 0.75, 1.0)``: a colour for a failure message."""
    return "(" + ", ".join(f"{float(v):.4g}" for v in values) + ")"
