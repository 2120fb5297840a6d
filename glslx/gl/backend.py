"""The GL back end's program and framebuffer: what the piglit runner and
``glslx verify`` drive, in the roles the interpreter's
:class:`~glslx.interp.pipeline.LinkedProgram` and
:class:`~glslx.interp.pipeline.Framebuffer` play.

:class:`GLProgram` translates a legacy program (:func:`glslx.translate.translate`)
and links the translation on a real context; it knows, from the interface
manifest, which new name stands for which legacy built-in (attributes bound
by legacy name, legacy uniforms fed from a
:class:`~glslx.render.state.FixedFunctionState`) and which user identifiers
were renamed.  moderngl takes one source per stage and has no 1D texture
object, so the translation merges the shaders of a stage and turns 1D
textures into 2D textures of height 1 (uploaded so by :mod:`.render`).
A compile or link error of either step raises
:class:`ProgramError`, as a failed ``glLinkProgram`` would be reported.
"""

from __future__ import annotations

import re

import numpy as np

from ..render.state import FixedFunctionState
from .legacy_state import apply_legacy_state, write_uniform
from .render import RenderTarget, draw

#: Linked programs by their translated sources: a context reuses them.
_PROGRAM_CACHE: dict = {}
_CACHE_LIMIT = 256


class ProgramError(Exception):
    """The translation or the driver rejected the program."""


def link_on_context(ctx, vertex_source: str, fragment_source: str):
    """A moderngl program, reused when the same sources were linked before."""
    key = (id(ctx), vertex_source, fragment_source)
    program = _PROGRAM_CACHE.get(key)
    if program is None:
        try:
            program = ctx.program(vertex_shader=vertex_source, fragment_shader=fragment_source)
        except Exception as error:  # moderngl.Error: the driver's compile or link log
            raise ProgramError(f"the driver rejected the translation: {str(error).strip()[:400]}") from error
        if len(_PROGRAM_CACHE) >= _CACHE_LIMIT:
            _PROGRAM_CACHE.pop(next(iter(_PROGRAM_CACHE))).release()
        _PROGRAM_CACHE[key] = program
    return program


_COLOR_VARYINGS = ("gl_FrontColor", "gl_BackColor", "gl_FrontSecondaryColor", "gl_BackSecondaryColor")


def _qualify_flat(text: str, names, storage: str) -> str:
    """Add ``flat`` to the ``in``/``out`` declarations of ``names`` in ``text``."""
    for name in names:
        pattern = re.compile(rf"^(\s*)(?:smooth\s+)?((?:centroid\s+)?{storage}\s+\w+\s+{re.escape(name)}\s*;)", re.M)
        text = pattern.sub(r"\1flat \2", text)
    return text


_DEPTH_MODES = {
    "intensity": "vec4({0})",
    "alpha": "vec4(0.0, 0.0, 0.0, {0})",
    "red": "vec4({0}, 0.0, 0.0, 1.0)",
    "luminance": "vec4(vec3({0}), 1.0)",
}


def _depth_mode(text: str, mode: str) -> str:
    """Rewrite the ``return vec4(vec3(r), 1.0);`` of the shadow helpers for ``mode``."""
    template = _DEPTH_MODES.get(mode.lower())
    if template is None:
        return text
    pattern = re.compile(r"return vec4\(vec3\((texture\w*\([^;]*\))\), 1\.0\);")
    return pattern.sub(lambda m: "return " + template.format(m.group(1)) + ";", text)


class GLProgram:
    """A legacy program, translated for ``target`` and linked on ``ctx``."""

    def __init__(self, ctx, sources, target: str = "330 core", synthesize: bool = True, flat_colors: bool = False,
                 depth_mode: str = "luminance", options=None, configurations=None):
        """``flat_colors``: qualify the colour varyings ``flat``, which is how
        core GL expresses ``glShadeModel(GL_FLAT)`` (GL 2.1 §2.14.7: with flat
        shading the colour of the provoking vertex is used for the whole
        primitive).  ``depth_mode``: the legacy ``GL_DEPTH_TEXTURE_MODE`` the
        application sets, which core GL no longer has; the translation's
        ``shadow*`` helpers expand the comparison result as it did (GL 2.1
        §3.8.14: luminance (r, r, r, 1), intensity (r, r, r, r), alpha
        (0, 0, 0, r), red (r, 0, 0, 1)).  ``options``: how the sources are
        read (:class:`glslx.source_options.SourceOptions`).  ``configurations``:
        as :func:`glslx.translate.translate` takes it (``"auto"``: every
        configuration is translated and merged, and the merge is linked
        under the one ``options`` give)."""
        from ..translate import translate

        self.ctx = ctx
        one_file = one_file_program(sources)
        if one_file is not None:  # a one-file program: translated as one file, linked once per stage build
            sources, configurations = [(one_file[0], one_file[1], None)], "auto"
        # moderngl takes one source per stage: the shaders of a stage are
        # merged; it has no 1D texture object: 1D textures are 2D of height 1
        self.translation = translate(sources, target, synthesize=synthesize, merge_stages=True,
                                     textures_1d_as_2d=True, options=options, configurations=configurations)
        if not self.translation.ok:
            errors = [d for d in self.translation.diagnostics if d.is_error]
            raise ProgramError(f"translation failed: {errors[0].message if errors else 'unknown error'}")
        self.manifest = self.translation.manifest
        stages = self.manifest.get("stages", {})
        texts = {"vertex": [], "fragment": []}
        for kind in texts:
            for name in stages.get(kind, {}).get("files", []):
                texts[kind].append(self.translation.sources[one_file[0] if one_file else name])
        if len(texts["vertex"]) != 1 or len(texts["fragment"]) != 1:
            raise ProgramError("the translation lacks a vertex or a fragment stage")
        from ..source_options import for_driver

        files = {kind: stages.get(kind, {}).get("files", []) for kind in texts}
        built = {kind: options(files[kind][0]) if callable(options) else options for kind in texts}
        if one_file is not None:
            from ..source_options import SourceOptions

            for build in one_file[2].builds:
                base = options(one_file[0]) if callable(options) else options
                built[build.stage] = (base or SourceOptions()).merged(SourceOptions(defines=build.defines))
            files = {kind: [one_file[0]] for kind in texts}
        # the engine's preludes go first, translated with the sources (glslx.translate.preludes)
        built = {kind: o.with_preludes(self.translation.preludes) if o is not None else None for kind, o in built.items()}
        self.vertex_source = for_driver(texts["vertex"][0], files["vertex"][0], built["vertex"])
        self.fragment_source = for_driver(texts["fragment"][0], files["fragment"][0], built["fragment"])
        if flat_colors:
            names = [entry["name"] for entry in stages.get("vertex", {}).get("outputs", [])
                     if entry.get("builtin") in _COLOR_VARYINGS]
            self.vertex_source = _qualify_flat(self.vertex_source, names, "out")
            self.fragment_source = _qualify_flat(self.fragment_source, names, "in")
        if depth_mode != "luminance":
            self.vertex_source = _depth_mode(self.vertex_source, depth_mode)
            self.fragment_source = _depth_mode(self.fragment_source, depth_mode)
        self.program = link_on_context(ctx, self.vertex_source, self.fragment_source)
        self._linked_values: dict | None = None
        #: ES 2.0 §3.3 always takes the point size from gl_PointSize; desktop
        #: GL only with GL_PROGRAM_POINT_SIZE enabled (GL 2.1 §2.15.4), which
        #: a legacy desktop program's application enables itself.
        self.program_point_size = any(_is_es_source(text) for _, text, *_ in _source_items(sources))
        self.renamed = {r["from"]: r["to"] for r in self.manifest.get("renamed", [])}
        self.legacy_names = {}
        for entry in stages.get("vertex", {}).get("inputs", []):
            self.legacy_names[entry["name"]] = entry.get("builtin") or entry["name"]
        for old, new in self.renamed.items():
            self.legacy_names.setdefault(new, old)

    # -- uniforms -----------------------------------------------------------
    def gl_name(self, user_name: str) -> str:
        """The translation's name for a user uniform path (``a[1].b``): the
        root and every struct member renamed where the translation renamed
        them (a member named like a target built-in, ``tex.mix`` ->
        ``tex.glx_mix``, is renamed like any other identifier)."""
        return _IDENTIFIER.sub(lambda m: self.renamed.get(m.group(0), m.group(0)), user_name)

    def reset_uniforms(self) -> None:
        """Give every user uniform its freshly linked value again, so a
        reused program does not keep the last test's values.  That value is
        the initializer's where the declaration has one (GLSL 1.20 §4.3.5:
        "The link time initial value is either the value of the variable's
        initializer, if present, or 0"; the translation keeps uniform
        initializers), else zero (OpenGL 3.3 §2.11.4): the values read once,
        right after linking, before anything was written."""
        import moderngl

        if self._linked_values is None:
            self._linked_values = {}
            for name in self.program:
                member = self.program[name]
                if isinstance(member, moderngl.Uniform):
                    size = member.dimension * member.array_length
                    value = np.asarray(_read(member), np.float64).reshape(-1)
                    self._linked_values[name] = value if value.size == size else np.zeros(size)
            # The initial values the translation moved into the manifest
            # (ES targets have no uniform initializers), uploaded as an
            # application would, once after linking.
            for entry in self.manifest.get("uniform_values") or ():
                if entry["name"] in self._linked_values:
                    self._linked_values[entry["name"]] = np.asarray(entry["value"], np.float64)
        for name, value in self._linked_values.items():
            write_uniform(self.program, name, value)

    def set_uniform(self, user_name: str, values) -> bool:
        """Set a user uniform by its legacy path; consecutive numbers fill
        consecutive array elements from the one named.  False when the
        uniform is not active."""
        name = self.gl_name(user_name)
        if name in self.program:
            return write_uniform(self.program, name, values)
        base, index = _array_element(name)
        if base is None:
            if name + "[0]" in self.program:
                return write_uniform(self.program, name + "[0]", values)
            return False
        if base in self.program:
            uniform = self.program[base]
            if index >= uniform.array_length:
                return False
            current = np.asarray(_read(uniform), np.float64).reshape(-1)
            if current.size != uniform.dimension * uniform.array_length:
                current = np.zeros(uniform.dimension * uniform.array_length)
            values = np.asarray(values, np.float64).reshape(-1)
            start = index * uniform.dimension
            stop = min(start + values.size, current.size)
            current[start:stop] = values[:stop - start]
            return write_uniform(self.program, base, current)
        return False

    @property
    def emulates_clipping(self) -> bool:
        """Whether the translation clips by a fragment discard (a target
        without gl_ClipDistance) instead of GL_CLIP_DISTANCEi."""
        return (self.manifest.get("clip_planes") or {}).get("method") == "emulated"

    def apply_state(self, state: FixedFunctionState) -> None:
        apply_legacy_state(self.program, self.manifest, state)
        if self.emulates_clipping:
            # a disabled plane is (0, 0, 0, 0): its distance never discards
            planes = [np.asarray(p, np.float64) if on else np.zeros(4)
                      for p, on in zip(state.clip_planes, state.clip_enabled)]
            write_uniform(self.program, self.manifest["clip_planes"]["uniform"], np.concatenate(planes))

    # -- drawing ------------------------------------------------------------
    def draw(self, target: RenderTarget, state: FixedFunctionState, attributes: dict, count: int,
             mode: str = "GL_TRIANGLES", textures: dict | None = None) -> None:
        self.apply_state(state)
        draw(self.program, target, state, attributes, count, mode, textures, self.legacy_names,
             clip_distances=not self.emulates_clipping, program_point_size=self.program_point_size)


_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")
_ES_VERSION = re.compile(r"^\s*#\s*version\s+(100|\d+\s+es)\b", re.M)


def one_file_program(sources):
    """``(path, text, convention)`` when ``sources`` is one file holding both
    stages (:mod:`glslx.conventions`): given once without a stage, or as
    the same file and text for the vertex and the fragment stage."""
    from ..conventions import convention_for

    items = _source_items(sources)
    if len(items) == 1 and (len(items[0]) < 3 or items[0][2] is None):
        path, text = items[0][0], items[0][1]
    elif len(items) == 2 and items[0][:2] == items[1][:2] and {i[2] for i in items if len(i) > 2} == \
            {"vertex", "fragment"}:
        path, text = items[0][0], items[0][1]
    else:
        return None
    convention = convention_for(path, text)
    return (path, text, convention) if convention is not None else None


def _source_items(sources):
    if isinstance(sources, dict):
        return list(sources.items())
    return [tuple(item) for item in sources] if isinstance(sources, (list, tuple)) else []


def _is_es_source(text) -> bool:
    return isinstance(text, str) and _ES_VERSION.search(text) is not None


def _array_element(name: str):
    """(``a``, 2) for ``a[2]``; (None, 0) otherwise."""
    if name.endswith("]") and "[" in name:
        base, _, index = name[:-1].rpartition("[")
        if index.isdigit():
            return base, int(index)
    return None, 0


def _read(uniform):
    try:
        value = uniform.value
    except Exception:
        return []
    if isinstance(value, (list, tuple)) and value and isinstance(value[0], (list, tuple)):
        return [x for v in value for x in v]
    return value


class GLFramebuffer:
    """The window of a piglit test on the GL back end: ``color`` reads the
    pixels back (row 0 at the bottom, floats in [0, 1]) like the
    interpreter's framebuffer array."""

    def __init__(self, ctx, width: int, height: int):
        self.width, self.height = int(width), int(height)
        self.target = RenderTarget(ctx, width, height)

    @property
    def color(self) -> np.ndarray:
        return self.target.read()

    def clear(self, rgba, depth: float = 1.0):
        self.target.clear(rgba, depth)

    def release(self):
        self.target.release()
