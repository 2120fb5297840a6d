"""Drawing: vertex stage, primitive assembly, clipping, rasterization,
fragment stage and the framebuffer writes, after OpenGL 2.1 chapters 2-4.

* the vertex stage runs once for all vertices of a draw;
* §2.6.1 primitive assembly: ``TRIANGLES`` takes vertices 3i..3i+2;
  ``TRIANGLE_STRIP`` "vertices i, i+1, i+2 (in that order) for even i, i+1,
  i, i+2 for odd i"; ``TRIANGLE_FAN`` 0, i+1, i+2; ``QUADS`` split in two;
  §2.14.7 flat shading takes the colour of the provoking (last) vertex;
* §2.14.1 two-sided colour selection: with ``VERTEX_PROGRAM_TWO_SIDE`` a
  back-facing polygon gets ``gl_BackColor``, otherwise ``gl_FrontColor``;
  §2.14.6 "the color components ... are clamped to [0, 1]"
  (``CLAMP_VERTEX_COLOR`` is ``TRUE`` by default);
* the fragment stage runs once per draw for all its fragments, in 2x2 quads when it
  takes derivatives; with the depth test and no discard or gl_FragDepth only the
  fragments the depth test keeps are shaded (shading has no other effect);
* §4.1.5 depth test ``LESS`` when enabled ("passes if the incoming z value
  is less than the stored z value"); §4.1.6 / §4.3 colour writes to an
  RGBA8 buffer: clamped to [0, 1] and quantised to 8 bits per channel.
"""

from __future__ import annotations

import numpy as np

from ..records import field, record
from ..render.assembly import assemble, assemble_arrays  # noqa: F401 (re-exported)
from ..render.state import FixedFunctionState
from ..types import ScalarKind, vector_of
from . import values as V
from .clipping import clip_to_window, corner_rows, view_volume_distances
from .compile import StageProgram
from .fragments import fragment_traits, quantise, rasterize_shade_write, stored_colour  # noqa: F401 (re-exported)
from .memory import retain_freed_memory
from .raster import Triangles, Viewport

_VEC4 = vector_of(ScalarKind.FLOAT, 4)

#: Built-in vertex outputs that feed built-in fragment inputs.
_COLOR_OUTPUTS = {"gl_Color": ("gl_FrontColor", "gl_BackColor"),
                  "gl_SecondaryColor": ("gl_FrontSecondaryColor", "gl_BackSecondaryColor")}
_DIRECT_BUILTINS = ("gl_TexCoord", "gl_FogFragCoord")
_ATTRIBUTE_DEFAULTS = {"gl_Color": (1.0, 1.0, 1.0, 1.0), "gl_SecondaryColor": (0.0, 0.0, 0.0, 1.0),
                       "gl_Normal": (0.0, 0.0, 1.0), "gl_FogCoord": (0.0,)}


#: Bounds on one draw, so a hostile ``.shader_test`` gets a diagnostic
#: instead of growing until a ``MemoryError`` (GL itself reports
#: ``GL_INVALID_VALUE`` for a negative count, OpenGL 2.1 §2.8).  The
#: interpreter holds about 1 KiB per vertex and 40 bytes per pixel.
MAX_DRAW_VERTICES = 1_000_000
MAX_FRAMEBUFFER_PIXELS = 4096 * 4096


class InterpreterLimit(ValueError):
    """A draw or a framebuffer beyond the interpreter's bounds; the message
    says which bound and by how much."""


def check_draw_count(count: int) -> None:
    if count < 0:
        raise InterpreterLimit(f"draw of {count} vertices: the count must not be negative (GL_INVALID_VALUE)")
    if count > MAX_DRAW_VERTICES:
        raise InterpreterLimit(f"draw of {count:,} vertices exceeds the interpreter's bound of "
                               f"{MAX_DRAW_VERTICES:,} vertices per draw")


@record
class Framebuffer:
    """An RGBA8 colour buffer and a depth buffer, (height, width) with row 0
    at the bottom.  ``color`` holds what the RGBA8 buffer stores, as floats
    k / 255 (the default), or with ``levels`` as the 8-bit levels k (uint8)."""

    width: int
    height: int
    color: np.ndarray = None
    depth: np.ndarray = None
    levels: bool = False

    def __post_init__(self):
        if self.width < 1 or self.height < 1 or self.width * self.height > MAX_FRAMEBUFFER_PIXELS:
            raise InterpreterLimit(f"a {self.width}x{self.height} framebuffer is outside the interpreter's bounds "
                                   f"(1 to {MAX_FRAMEBUFFER_PIXELS:,} pixels, about "
                                   f"{MAX_FRAMEBUFFER_PIXELS * 40 // 2**20} MiB)")
        if self.color is None:
            self.color = np.zeros((self.height, self.width, 4), np.uint8 if self.levels else np.float64)
        self.levels = self.color.dtype == np.uint8
        if self.depth is None:
            self.depth = np.ones((self.height, self.width))

    def clear(self, rgba, depth=1.0):
        row = np.empty((self.width, 4), self.color.dtype)
        row[:] = stored_colour(np.asarray(rgba, float), self.color.dtype)
        self.color[:] = row  # whole rows at a time
        self.depth[:] = depth


def _to_dtype(value, dtype):
    if isinstance(value, dict):
        return {k: _to_dtype(v, dtype) for k, v in value.items()}
    if isinstance(value, list):
        return [_to_dtype(v, dtype) for v in value]
    value = np.asarray(value)
    return value.astype(dtype) if value.dtype.kind == "f" else value


@record
class LinkedProgram:
    """Both stages of a program with its uniform storage (one value per name)."""

    vertex_shaders: list
    fragment_shaders: list
    float_dtype: object = np.float32
    uniforms: dict = field(default_factory=dict)

    @classmethod
    def of(cls, program, float_dtype=np.float32) -> "LinkedProgram":
        """The interpreter's program of a :class:`glslx.program.Program`
        (its vertex and fragment shaders, which must be analysed)."""
        return cls(program.all_shaders_of("vertex"), program.all_shaders_of("fragment"), float_dtype)

    def __post_init__(self):
        self.vertex = StageProgram(self.vertex_shaders, "vertex", self.float_dtype)
        self.fragment = StageProgram(self.fragment_shaders, "fragment", self.float_dtype)
        self.uniform_types = {}
        self.builtin_uniforms = set()
        self.stage_uniform_names = {"vertex": set(), "fragment": set()}
        self.stage_builtin_uniforms = {"vertex": {"gl_ModelViewProjectionMatrix"}, "fragment": set()}
        #: GLSL 1.20 §4.3.5: "The link time initial value is either the value
        #: of the variable's initializer, if present, or 0".
        initial_values = {}
        for stage, shaders in (("vertex", self.vertex_shaders), ("fragment", self.fragment_shaders)):
            for fe in shaders:
                for sym in fe.analysis.symbols:
                    if sym.is_global and sym.storage == "uniform":
                        if sym.kind == "builtin":
                            self.builtin_uniforms.add(sym.name)
                            self.stage_builtin_uniforms[stage].add(sym.name)
                        else:
                            self.uniform_types.setdefault(sym.name, sym.type)
                            self.stage_uniform_names[stage].add(sym.name)
                            initial = _initial_value(fe, sym)
                            if initial is not None:
                                initial_values.setdefault(sym.name, initial)
        for name, t in self.uniform_types.items():
            if name in initial_values:
                self.uniforms[name] = V.from_constant(initial_values[name], 1, self.float_dtype)
            else:
                self.uniforms[name] = V.zeros(t, 1, self.float_dtype)
        self.builtin_uniforms.add("gl_ModelViewProjectionMatrix")
        self.fragment_reads = set()
        self.fragment_written = set()
        for fe in self.fragment_shaders:
            self.fragment_reads |= {s.name for s in fe.analysis.symbols
                                    if s.is_global and (s.storage == "varying" or s.kind == "builtin")}
            self.fragment_written |= fe.analysis.builtins_written
        #: user fragment outputs (GL_EXT_gpu_shader4 `varying out`, GLSL 1.30
        #: `out`): with exactly one, it is draw buffer 0's colour
        self.fragment_outputs = [s.name for fe in self.fragment_shaders for s in fe.analysis.user_globals("out")]
        self.vertex_attribute_names = set()
        for fe in self.vertex_shaders:
            self.vertex_attribute_names |= {s.name for s in fe.analysis.attributes}

    def stage_uniforms(self, state: FixedFunctionState, n: int, stage: str) -> dict:
        """The uniforms ``stage`` reads (its own and the built-in ones; the vertex
        stage also gets the MVP matrix ``ftransform`` uses), for ``n`` invocations."""
        out = {}
        for name in self.stage_uniform_names[stage]:
            out[name] = V.broadcast_value(self.uniforms[name], n)
        for name in self.stage_builtin_uniforms[stage]:
            value = state.uniform(name)
            if value is not None:
                out[name] = V.broadcast_value(_to_dtype(value, self.float_dtype), n)
        return out


def _initial_value(fe, symbol):
    """The folded constant initializer of a uniform declaration, or None."""
    declarator = symbol.declaration
    initializer = getattr(declarator, "initializer", None)
    if initializer is None:
        return None
    return fe.analysis.constants.get(initializer)


def _flat_inputs(program: LinkedProgram, outputs: dict, n: int):
    """The vertex outputs the fragment stage reads, flattened to (n, k) columns."""
    layout = []  # (fragment name, vertex names (front, back), shape, is_colour)
    columns = []
    for name in sorted(program.fragment_reads):
        if name in _COLOR_OUTPUTS:
            front, back = _COLOR_OUTPUTS[name]
            for source in (front, back):
                value = outputs.get(source)
                value = np.zeros((n, 4)) if value is None else np.clip(np.asarray(value, float), 0, 1)
                columns.append(np.broadcast_to(value, (n, 4)))
            layout.append((name, (4,), True))
            continue
        if name in _DIRECT_BUILTINS or (name in outputs and name in program.vertex.globals_declared
                                        and program.vertex.globals_declared[name].storage == "varying"):
            value = outputs.get(name)
            if value is None or isinstance(value, (dict, list)):
                continue
            value = np.broadcast_to(np.asarray(value, float), (n,) + np.shape(value)[1:])
            layout.append((name, value.shape[1:], False))
            columns.append(value.reshape(n, -1))
    data = np.concatenate(columns, axis=1) if columns else np.zeros((n, 0))
    return layout, data


def draw(program: LinkedProgram, fb: Framebuffer, state: FixedFunctionState, attributes: dict,
         count: int, mode: str = "GL_TRIANGLES", textures: dict | None = None) -> None:
    """Draw ``count`` vertices of ``attributes`` (name -> (count, k) arrays).
    A count outside ``0..MAX_DRAW_VERTICES`` raises :class:`InterpreterLimit`."""
    check_draw_count(count)
    retain_freed_memory()
    textures = textures or {}
    fd = program.float_dtype
    vglobals = program.stage_uniforms(state, count, "vertex")
    for name, default in _ATTRIBUTE_DEFAULTS.items():
        vglobals[name] = np.broadcast_to(np.asarray(default if name != "gl_Color" else state.current_color,
                                                    fd), (count, len(default)))
    for name in program.vertex_attribute_names:
        sym = program.vertex.globals_declared[name]
        vglobals[name] = V.broadcast_value(V.from_components(
            sym.type, _default_attribute(sym.type), 1, fd), count)
    for i in range(8):
        vglobals[f"gl_MultiTexCoord{i}"] = np.broadcast_to(np.array([0, 0, 0, 1], fd), (count, 4))
    for name, data in attributes.items():
        sym = program.vertex.globals_declared.get(name)
        if sym is None:
            if name == "gl_Vertex":  # ftransform() reads it without naming it
                vglobals[name] = _attribute_value(np.asarray(data, float), _VEC4, fd)
            continue
        vglobals[name] = _attribute_value(np.asarray(data, float), sym.type, fd)
    vctx = program.vertex.run(count, vglobals, textures=textures)
    outputs = vctx.globals
    position = np.broadcast_to(np.asarray(outputs["gl_Position"], np.float64), (count, 4))
    layout, flat = _flat_inputs(program, outputs, count)
    distances = view_volume_distances(position)
    clip_vertex = outputs.get("gl_ClipVertex")
    enabled = [i for i, on in enumerate(state.clip_enabled) if on]
    if enabled:
        eye = np.asarray(clip_vertex if clip_vertex is not None else position, np.float64)
        planes = np.stack([state.clip_planes[i] for i in enabled])
        distances = np.concatenate([distances, np.broadcast_to(eye, (count, 4)) @ planes.T], axis=1)
    vertex_data = np.concatenate([position, flat], axis=1)
    viewport = Viewport(0, 0, fb.width, fb.height, *state.depth_range)
    if mode == "GL_POINTS":
        _draw_points(program, fb, state, viewport, vertex_data, distances, outputs, layout, textures)
        return
    corners, provoking = assemble_arrays(mode, count)
    if corners.shape[0] == 0:
        return
    data = corner_rows(vertex_data, corners)  # (T, 3, 4 + K)
    if state.flat_shading:
        data = _flatten_colours_many(data, vertex_data[provoking], layout)
    window, attrs, front = clip_to_window(data, corners, distances, viewport)
    if window.shape[0] == 0:
        return
    rasterize_shade_write(program, fb, state, Triangles.setup(window), attrs, front, layout, textures)


def _draw_points(program, fb, state, viewport, vertex_data, distances, outputs, layout, textures) -> None:
    """GL 2.1 §3.3 points, non-antialiased: a point of size ``s`` (the
    written gl_PointSize, else 1) covers the fragments whose centres lie in
    the square of side ``s`` around its window position, every fragment with
    the vertex's values; §2.12: a point outside the clip volume is discarded.
    The square is rasterized as two triangles.  gl_PointCoord (varying across
    the square) is not modelled: a program reading it is refused rather than
    drawn wrong."""
    if "gl_PointCoord" in program.fragment_reads:
        raise NotImplementedError("gl_PointCoord in point sprites")
    inside = np.all(distances >= 0, axis=1)
    if not np.any(inside):
        return
    data = vertex_data[inside]
    window = viewport.to_window(data[:, :4])
    sizes = outputs.get("gl_PointSize")
    size = np.ones(len(data)) if sizes is None else \
        np.broadcast_to(np.asarray(sizes, np.float64).reshape(-1), inside.shape)[inside]
    half = np.maximum(size, 1.0) / 2.0
    corners = []
    for dx, dy in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        corner = window.copy()
        corner[:, 0] += dx * half
        corner[:, 1] += dy * half
        corners.append(corner)
    quads = np.stack(corners, axis=1)  # (P, 4, 4), counter-clockwise
    triangles = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    attrs = np.concatenate([np.repeat(data[:, None, 4:], 3, axis=1)] * 2)
    front = np.ones(len(triangles), bool)  # GL 2.1 §3.3: points are front-facing
    rasterize_shade_write(program, fb, state, Triangles.setup(triangles), attrs, front, layout, textures)


def _default_attribute(t):
    """GL 2.1 §2.7: the current generic attribute is (0, 0, 0, 1).  A
    matrix attribute takes one generic attribute per column (GL 2.1 §2.15.3:
    "the first column ... the second column ..." at consecutive locations),
    so each column is the first rows of (0, 0, 0, 1): a zero mat2 or mat3,
    and a mat4 whose last row is ones, not the identity."""
    full = [0.0, 0.0, 0.0, 1.0]
    if t.is_matrix:
        return np.tile(np.array(full[:t.row_count]), t.col_count)
    return full[:t.components] if t.components < 4 else full


def _attribute_value(data: np.ndarray, t, fd):
    """Vertex data columns (count, k) as an attribute of type ``t``: missing
    components from (0, 0, 0, 1) (§2.7)."""
    count = data.shape[0]
    if data.ndim == 1:
        data = data[:, None]
    if t.is_matrix:
        return data.reshape(count, t.col_count, t.row_count).astype(fd)
    full = np.tile(np.array([0, 0, 0, 1.0]), (count, 1))
    full[:, :min(data.shape[1], 4)] = data[:, :4]
    if t.is_scalar:
        return full[:, 0].astype(V.numpy_dtype(t.base, fd))
    return full[:, :t.components].astype(V.numpy_dtype(t.base, fd))


def _flatten_colours_many(data, provoking_rows, layout):
    """Flat shading (§2.14.7) of (T, 3, C) triangles: every corner takes the colours of
    its triangle's (T, C) provoking row."""
    data = data.copy()
    offset = 4
    for _name, shape, is_colour in layout:
        width = int(np.prod(shape)) * (2 if is_colour else 1)
        if is_colour:
            data[:, :, offset:offset + width] = provoking_rows[:, None, offset:offset + width]
        offset += width
    return data
