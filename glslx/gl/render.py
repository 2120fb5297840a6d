"""Drawing vertex data with a translated program into an RGBA8 framebuffer.

The framebuffer is an RGBA8 colour renderbuffer and a 24-bit depth
renderbuffer.  :meth:`RenderTarget.read` returns it as floats in [0, 1]
with row 0 at the bottom, as ``glReadPixels`` returns it ("the first pixel
... is the lower left corner", OpenGL 3.3 §4.3.2) and as the interpreter's
:class:`~glslx.interp.pipeline.Framebuffer` stores it; flip the rows
(:func:`to_image`) for a picture file.

Primitive modes the core profile removed (``GL_QUADS``, ``GL_POLYGON``:
OpenGL 3.1 §E.2.2 "QUADS, QUAD_STRIP, and POLYGON" are deprecated) are
drawn as the triangles the interpreter's primitive assembly makes of them.
Legacy vertex attributes are bound by their legacy names through the
translation's manifest; an attribute the data lacks gets the current value
the legacy pipeline would have used (gl_Color: the current colour, gl_Normal:
(0, 0, 1), others (0, 0, 0, 1): OpenGL 2.1 §2.7).
"""

from __future__ import annotations

import numpy as np

from ..render.state import FixedFunctionState

_GL_CLIP_DISTANCE0 = 0x3000
_ATTRIBUTE_DEFAULTS = {"gl_Normal": (0.0, 0.0, 1.0, 1.0), "gl_SecondaryColor": (0.0, 0.0, 0.0, 1.0)}
_EXPANDED_MODES = ("GL_QUADS", "GL_POLYGON", "GL_QUAD_STRIP")


class RenderTarget:
    """An off-screen RGBA8 + depth framebuffer of ``width`` x ``height``."""

    def __init__(self, ctx, width: int, height: int):
        self.ctx = ctx
        self.width, self.height = int(width), int(height)
        self._color = ctx.renderbuffer((self.width, self.height), 4, dtype="f1")
        self._depth = ctx.depth_renderbuffer((self.width, self.height))
        self.fbo = ctx.framebuffer(color_attachments=[self._color], depth_attachment=self._depth)
        self._cache = None

    def use(self):
        self.fbo.use()
        self._cache = None

    def clear(self, rgba=(0.0, 0.0, 0.0, 0.0), depth: float = 1.0, color: bool = True):
        """glClear of the colour (optionally) and depth buffers."""
        self.fbo.use()
        if color:
            self.fbo.clear(*[float(c) for c in rgba], depth=depth)
        else:
            self.ctx.depth_mask = True
            saved = self.fbo.color_mask
            self.fbo.color_mask = (False, False, False, False)
            self.fbo.clear(depth=depth)
            self.fbo.color_mask = saved
        self._cache = None

    def invalidate(self):
        """Forget the copy read back last: the next read reads the framebuffer."""
        self._cache = None

    def read_bytes(self) -> np.ndarray:
        """(height, width, 4) uint8, row 0 at the bottom."""
        if self._cache is None:
            data = self.fbo.read(components=4, dtype="f1", alignment=1)
            self._cache = np.frombuffer(data, np.uint8).reshape(self.height, self.width, 4).copy()
        return self._cache

    def read(self) -> np.ndarray:
        """(height, width, 4) floats in [0, 1], row 0 at the bottom."""
        return self.read_bytes().astype(np.float64) / 255.0

    def release(self):
        for obj in (self.fbo, self._color, self._depth):
            obj.release()


def to_image(rgba: np.ndarray) -> np.ndarray:
    """A bottom-up float framebuffer as a top-down uint8 image."""
    data = np.asarray(rgba)
    if data.dtype != np.uint8:
        data = np.round(np.clip(data, 0, 1) * 255).astype(np.uint8)
    return np.ascontiguousarray(data[::-1])


def _mode_constant(mode: str):
    import moderngl

    table = {"GL_TRIANGLES": moderngl.TRIANGLES, "GL_TRIANGLE_STRIP": moderngl.TRIANGLE_STRIP,
             "GL_TRIANGLE_FAN": moderngl.TRIANGLE_FAN, "GL_POINTS": moderngl.POINTS,
             "GL_LINES": moderngl.LINES, "GL_LINE_STRIP": moderngl.LINE_STRIP,
             "GL_LINE_LOOP": moderngl.LINE_LOOP}
    if mode not in table:
        raise NotImplementedError(f"primitive mode {mode}")
    return table[mode]


def _expanded(mode: str, count: int) -> np.ndarray:
    """Vertex indices of the triangles a removed primitive mode makes."""
    from ..render.assembly import assemble

    if mode == "GL_QUAD_STRIP":
        tris = []
        for i in range(0, count - 3, 2):
            tris += [i, i + 1, i + 3, i, i + 3, i + 2]
        return np.array(tris, np.int64)
    return np.array([i for tri, _ in assemble(mode, count) for i in tri], np.int64)


def attribute_data(name: str, legacy: str, attribute, attributes: dict, count: int,
                   state: FixedFunctionState) -> tuple[np.ndarray, str]:
    """(count, dimension) data and its moderngl format for one program attribute."""
    dim = attribute.dimension
    kind = attribute.shape or "f"
    source = attributes.get(legacy, attributes.get(name))
    columns = getattr(attribute, "rows_length", 1) or 1
    if source is None and columns > 1:
        # a matrix takes one generic attribute per column, each (0, 0, 0, 1)
        # (OpenGL 3.3 §2.7.2: "its matrix columns are taken from the ... components
        # of generic attributes i and i + 1"): a zero mat2/mat3, not (0, 0, 0, 1) spread over it
        column = [0.0, 0.0, 0.0, 1.0][:attribute.row_length]
        full = np.tile(np.asarray(column * columns, np.float64), (count, 1))
    elif source is None:
        default = state.current_color if legacy == "gl_Color" else _ATTRIBUTE_DEFAULTS.get(legacy, (0, 0, 0, 1.0))
        full = np.tile(np.asarray(default, np.float64), (count, 1))
    else:
        src = np.asarray(source, np.float64)
        src = src[:, None] if src.ndim == 1 else src
        full = np.tile(np.array([0, 0, 0, 1.0]), (count, max(1, (dim + 3) // 4)))
        full[:, :min(src.shape[1], full.shape[1])] = src[:count, :full.shape[1]]
    data = full[:, :dim]
    dtype = {"i": np.int32, "u": np.uint32, "d": np.float64}.get(kind, np.float32)
    return np.ascontiguousarray(data.astype(dtype)), f"{dim}{kind if kind in 'iud' else 'f'}"


def draw(program, target: RenderTarget, state: FixedFunctionState, attributes: dict, count: int,
         mode: str = "GL_TRIANGLES", textures: dict | None = None, legacy_names: dict | None = None,
         clip_distances: bool = True, program_point_size: bool = False) -> None:
    """Draw ``count`` vertices of ``attributes`` (legacy name -> (count, k))
    with moderngl ``program``; ``legacy_names`` maps the program's
    attribute names to the legacy names the data uses.  ``clip_distances``:
    enable GL_CLIP_DISTANCEi for each enabled clip plane (off for a program
    that clips by itself)."""
    import moderngl

    ctx = target.ctx
    legacy_names = legacy_names or {}
    index = None
    if mode in _EXPANDED_MODES:
        index = _expanded(mode, count)
        gl_mode = moderngl.TRIANGLES
    else:
        gl_mode = _mode_constant(mode)
    buffers, content = [], []
    for name in program:
        member = program[name]
        if not isinstance(member, moderngl.Attribute) or name.startswith("gl_"):
            continue
        data, fmt = attribute_data(name, legacy_names.get(name, name), member, attributes, count, state)
        if index is not None:
            data = np.ascontiguousarray(data[index])
        buffer = ctx.buffer(data.tobytes())
        buffers.append(buffer)
        content.append((buffer, fmt, name))
    vertices = len(index) if index is not None else count
    vao = ctx.vertex_array(program, content)
    enabled_clip = [i for i, on in enumerate(state.clip_enabled) if on] if clip_distances else []
    bound = bind_textures(ctx, textures or {})
    try:
        target.use()
        if state.depth_test:
            ctx.enable(moderngl.DEPTH_TEST)
            ctx.depth_func = "<"
        else:
            ctx.disable(moderngl.DEPTH_TEST)
        ctx.disable(moderngl.CULL_FACE | moderngl.BLEND)
        for i in enabled_clip:
            ctx.enable_direct(_GL_CLIP_DISTANCE0 + i)
        if program_point_size:
            ctx.enable(moderngl.PROGRAM_POINT_SIZE)
        else:
            ctx.disable(moderngl.PROGRAM_POINT_SIZE)
        if vertices > 0:
            vao.render(gl_mode, vertices=vertices)
    finally:
        for i in enabled_clip:
            ctx.disable_direct(_GL_CLIP_DISTANCE0 + i)
        vao.release()
        for buffer in buffers:
            buffer.release()
        for tex in bound:
            tex.release()


_FILTERS = {"nearest": 0x2600, "linear": 0x2601, "nearest_mipmap_nearest": 0x2700,
            "linear_mipmap_nearest": 0x2701, "nearest_mipmap_linear": 0x2702, "linear_mipmap_linear": 0x2703}
_COMPARE = {"lequal": "<=", "gequal": ">=", "less": "<", "greater": ">", "equal": "==",
            "notequal": "!=", "always": "1", "never": "0"}


def bind_textures(ctx, textures: dict) -> list:
    """Upload the interpreter's :class:`~glslx.interp.texture.Texture`
    objects (unit -> texture) and bind each to its unit; returns the GL
    objects to release after the draw.  Colour textures are RGBA8 (what
    piglit creates); depth textures (``compare``) are 32-bit float depth
    with ``TEXTURE_COMPARE_MODE = COMPARE_REF_TO_TEXTURE`` (OpenGL 3.3
    §3.8.16)."""
    made = []
    for unit, tex in textures.items():
        gl_tex = upload_texture(ctx, tex)
        if gl_tex is None:
            continue
        gl_tex.use(location=int(unit))
        made.append(gl_tex)
    return made


def _rgba8(level: np.ndarray) -> bytes:
    return np.round(np.clip(np.asarray(level, np.float64), 0, 1) * 255).astype(np.uint8).tobytes()


def upload_texture(ctx, tex):
    """One GL texture for an interpreter texture (2D, 3D, Cube).  A 1D
    texture (moderngl has no 1D texture object) is uploaded as a width x 1
    2D texture, which the translation samples at t = 0.5
    (:mod:`glslx.translate.rewrite.textures_1d`)."""
    levels = tex.levels
    if tex.target in ("1D", "2D"):
        base = np.asarray(levels[0])[0]
        h, w = base.shape[:2]
        if tex.compare:
            gl_tex = ctx.depth_texture((w, h), np.ascontiguousarray(base[..., 0], np.float32).tobytes())
            gl_tex.compare_func = _COMPARE.get(tex.compare_func, "<=")
        else:
            gl_tex = ctx.texture((w, h), 4, _rgba8(base))
            if len(levels) > 1:
                gl_tex.build_mipmaps(0, len(levels) - 1)
                for i, level in enumerate(levels[1:], start=1):
                    gl_tex.write(_rgba8(np.asarray(level)[0]), level=i)
    elif tex.target == "3D":
        base = np.asarray(levels[0])
        d, h, w = base.shape[:3]
        gl_tex = ctx.texture3d((w, h, d), 4, _rgba8(base))
    elif tex.target == "Cube":
        faces = [np.asarray(face_levels[0])[0] for face_levels in levels]
        h, w = faces[0].shape[:2]
        gl_tex = ctx.texture_cube((w, h), 4, b"".join(_rgba8(f) for f in faces))
    elif tex.target in ("2DRect", "1DArray", "2DArray"):
        from .raw_textures import upload
        return upload(tex)
    else:
        return None
    gl_tex.filter = (_FILTERS.get(tex.min_filter, 0x2702), _FILTERS.get(tex.mag_filter, 0x2601))
    repeat = [w == "repeat" for w in tex.wrap]
    gl_tex.repeat_x = repeat[0]
    gl_tex.repeat_y = repeat[1]
    if hasattr(gl_tex, "repeat_z"):
        gl_tex.repeat_z = repeat[2]
    return gl_tex
