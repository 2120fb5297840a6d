"""Legacy programs in a moderngl application: :func:`program`.

``program(ctx, vertex_shader=..., fragment_shader=...)`` translates the
legacy sources for the context's core version, links a real
``moderngl.Program`` and exposes the legacy state the program reads by its
legacy names; the derived values (normal matrix, model-view-projection,
inverses and transposes, light products, half vectors ...) are recomputed
from the state (:mod:`glslx.gl.legacy_state`) whenever a piece changes::

    prog = glslx.moderngl.program(ctx, vertex_shader=vs, fragment_shader=fs)
    prog.legacy.modelview = view @ model          # numpy 4x4, GL's (row, column) convention
    prog.legacy.projection = perspective
    prog.legacy.light[0].position = (-1, 2, 3, 1)  # eye coordinates, as gl_LightSource[0].position reads
    prog.legacy.front_material.diffuse = (0.8, 0.2, 0.2, 1)
    vao = ctx.vertex_array(prog.program, [(vbo, "3f 3f", prog.legacy.attribute_name("gl_Vertex"),
                                                         prog.legacy.attribute_name("gl_Normal"))])

``glLightfv(GL_LIGHT0, GL_POSITION, p)`` transformed ``p`` by the model-view
matrix current at the call (OpenGL 2.1 §2.14.1); here the position is given
already in eye coordinates.  The core profile has no current vertex
colour: feed ``gl_Color`` as an attribute, or :meth:`Legacy.bind_constant`.
moderngl has no 1D texture object: a ``sampler1D`` becomes a ``sampler2D``
that reads a width x 1 2D texture (the manifest marks it ``texture: 2D,
height 1``).
"""

from __future__ import annotations

import numpy as np

from ..render.state import FixedFunctionState
from .backend import GLProgram
from .context import glsl_target
from .legacy_state import apply_legacy_state

_ALIASES = {"spot_direction": "spotDirection", "spot_exponent": "spotExponent", "spot_cutoff": "spotCutoff",
            "constant_attenuation": "constantAttenuation", "linear_attenuation": "linearAttenuation",
            "quadratic_attenuation": "quadraticAttenuation"}


class _StateDict:
    """Attribute access to one light's or material's parameters."""

    def __init__(self, legacy: "Legacy", table: dict, what: str):
        object.__setattr__(self, "_legacy", legacy)
        object.__setattr__(self, "_table", table)
        object.__setattr__(self, "_what", what)

    def _key(self, name: str) -> str:
        key = _ALIASES.get(name, name)
        if key not in self._table:
            raise AttributeError(f"{self._what} has no {name!r}; use one of {', '.join(sorted(self._table))}")
        return key

    def __getattr__(self, name):
        return self._table[self._key(name)]

    def __setattr__(self, name, value):
        key = self._key(name)
        old = self._table[key]
        if isinstance(old, np.ndarray):
            new = np.zeros_like(old, dtype=float)
            given = np.asarray(value, float).reshape(-1)[:old.size]
            new[:given.size] = given
            if old.size == 4 and given.size == 3:
                new[3] = 1.0
            self._table[key] = new
        else:
            self._table[key] = float(value)
        self._legacy.update()


class Legacy:
    """The fixed-function state of one program, by legacy names."""

    def __init__(self, glprogram: GLProgram, state: FixedFunctionState | None = None):
        self._program = glprogram
        self.state = state or FixedFunctionState()
        self.light = [_StateDict(self, light, f"light {i}") for i, light in enumerate(self.state.lights)]
        self.front_material = _StateDict(self, self.state.front_material, "the front material")
        self.back_material = _StateDict(self, self.state.back_material, "the back material")
        self.fog = _StateDict(self, self.state.fog, "fog")
        self.update()

    def update(self) -> None:
        """Write every legacy uniform the program reads from the state."""
        apply_legacy_state(self._program.program, self._program.manifest, self.state)

    @property
    def modelview(self) -> np.ndarray:
        return self.state.modelview

    @modelview.setter
    def modelview(self, m):
        self.state.modelview = _matrix(m)
        self.update()

    @property
    def projection(self) -> np.ndarray:
        return self.state.projection

    @projection.setter
    def projection(self, m):
        self.state.projection = _matrix(m)
        self.update()

    def set_texture_matrix(self, unit: int, m) -> None:
        self.state.texture_matrices[unit] = _matrix(m)
        self.update()

    @property
    def light_model_ambient(self):
        return self.state.light_model_ambient

    @light_model_ambient.setter
    def light_model_ambient(self, rgba):
        self.state.light_model_ambient = np.asarray(rgba, float)
        self.update()

    # -- attributes -----------------------------------------------------------
    def attribute_name(self, legacy_name: str) -> str:
        """The translation's input for a legacy attribute (``gl_Vertex`` ->
        ``glx_Vertex``; a user attribute keeps its name unless renamed)."""
        for new, old in self._program.legacy_names.items():
            if old == legacy_name:
                return new
        return legacy_name

    def attribute_location(self, legacy_name: str) -> int:
        """The location of a legacy attribute, -1 if the program does not
        read it (OpenGL 3.3 §2.11.3 ``glGetAttribLocation``)."""
        name = self.attribute_name(legacy_name)
        try:
            return int(self._program.program[name].location)
        except KeyError:
            return -1

    def bind_constant(self, vao, legacy_name: str, value, ctx=None) -> bool:
        """Feed one value to every vertex (the legacy current attribute):
        a one-element buffer with an instance divisor no draw reaches."""
        location = self.attribute_location(legacy_name)
        if location < 0:
            return False
        ctx = ctx or self._program.ctx
        data = np.asarray(value, np.float32).reshape(-1)
        buffer = ctx.buffer(data.tobytes())
        vao.bind(location, "f", buffer, f"{data.size}f", divisor=1 << 30)
        return True


def _matrix(m) -> np.ndarray:
    m = np.asarray(m, float)
    if m.shape != (4, 4):
        raise ValueError(f"a 4x4 matrix is needed, not shape {m.shape}")
    return m


class LegacyProgram:
    """A translated, linked program: ``program`` is the ``moderngl.Program``;
    ``legacy`` its state by legacy names; indexing reaches its members."""

    def __init__(self, glprogram: GLProgram):
        self._gl = glprogram
        self.program = glprogram.program
        self.translation = glprogram.translation
        self.manifest = glprogram.manifest
        self.legacy = Legacy(glprogram)

    def __getitem__(self, name):
        return self.program[self._gl.gl_name(name)]

    def __contains__(self, name):
        return self._gl.gl_name(name) in self.program

    def set_uniform(self, name: str, value) -> bool:
        """Set a user uniform by its legacy name (renames followed)."""
        return self._gl.set_uniform(name, value)

    def release(self) -> None:
        from . import backend

        for key, cached in list(backend._PROGRAM_CACHE.items()):
            if cached is self.program:
                del backend._PROGRAM_CACHE[key]
        self.program.release()


def program(ctx, vertex_shader: str, fragment_shader: str, target: str | None = None) -> LegacyProgram:
    """Translate a legacy program for ``ctx`` and link it."""
    glprogram = GLProgram(ctx, [("program.vert", vertex_shader, "vertex"),
                                ("program.frag", fragment_shader, "fragment")], target or glsl_target(ctx))
    return LegacyProgram(glprogram)
