"""Built-in functions of GL_EXT_gpu_shader4 (desktop GLSL 1.10/1.20), as rows.

The extension's §8.3 (Common Functions) adds integer overloads of ``abs
sign min max clamp`` ("int abs(int x)", "ivec2 min(ivec2 x, int y)",
"unsigned int clamp(unsigned int x, unsigned int minval, unsigned int
maxval)" ...) and ``truncate`` and ``round`` on float types; §8.6 (Vector
Relational Functions) adds the ``uvec`` overloads of ``lessThan
lessThanEqual greaterThan greaterThanEqual equal notEqual``.

Its §8.7 (Texture Lookup Functions) adds, for the sampler dimensions 1D,
2D, 3D, Cube, 2DRect, 1DArray and 2DArray:

* the integer-sampler forms of every lookup ("ivec4 texture2D(isampler2D
  sampler, vec2 coord)", "uvec4 ...(usampler...)"): a lookup on an
  ``isampler*`` returns ``ivec4``, on a ``usampler*`` ``uvec4``;
* ``...Grad`` lookups with explicit derivatives ("vec4 texture2DGrad(
  sampler2D sampler, vec2 coord, vec2 ddx, vec2 ddy)") in every stage;
* ``...Offset`` variants of the lookups that take "a constant integer
  vector used to offset the texel locations" ("vec4 texture2DOffset(
  sampler2D sampler, vec2 coord, ivec2 offset [, float bias])"), the bias
  after the offset;
* ``texelFetch{1D,2D,3D,2DRect,1DArray,2DArray,Buffer}[Offset]`` ("vec4
  texelFetch2D(sampler2D sampler, ivec2 coord, int lod)") and
  ``textureSize{1D,2D,3D,Cube,2DRect,1DArray,2DArray,Buffer}`` ("ivec2
  textureSize2D(sampler2D sampler, int lod)");
* the array lookups of EXT_texture_array, ``shadowCube``, and shadow
  lookups with ``Grad``/``Offset``/``Lod``;
* as in GLSL 1.10 the bias forms exist in fragment shaders only ("The bias
  parameter is not accepted in a vertex shader"), while the ``Lod`` forms
  work in fragment shaders too (Mesa's ``lod_exists_in_stage`` counts the
  extension, as it counts GL_ARB_shader_texture_lod).

Every row needs the extension and ends at 1.30, where the overloaded core
lookups (``texture``, ``texelFetch``, ``textureSize`` ...) replace them.
Lookups are never constant expressions.
"""

from __future__ import annotations

from .functions_texture import _LOD_SIGNATURES
from .signatures import FRAGMENT, Builtin

EXTENSION = "GL_EXT_gpu_shader4"
_EXT = dict(until=130, extension=EXTENSION)


def B(signature: str, **columns) -> Builtin:
    """A common-function row of the extension (constant-foldable)."""
    return Builtin(signature, **_EXT, **columns)


def T(signature: str, **columns) -> Builtin:
    """A lookup row of the extension: not constant."""
    return Builtin(signature, constant=False, **_EXT, **columns)


COMMON = (
    B("genIType abs(genIType)"),
    B("genIType sign(genIType)"),
    B("genIType min(genIType, genIType)"),
    B("genIType min(genIType, int)"),
    B("genUType min(genUType, genUType)"),
    B("genUType min(genUType, uint)"),
    B("genIType max(genIType, genIType)"),
    B("genIType max(genIType, int)"),
    B("genUType max(genUType, genUType)"),
    B("genUType max(genUType, uint)"),
    B("genIType clamp(genIType, genIType, genIType)"),
    B("genIType clamp(genIType, int, int)"),
    B("genUType clamp(genUType, genUType, genUType)"),
    B("genUType clamp(genUType, uint, uint)"),
    B("genType truncate(genType)"),
    B("genType round(genType)"),
    B("bvec lessThan(uvec, uvec)"),
    B("bvec lessThanEqual(uvec, uvec)"),
    B("bvec greaterThan(uvec, uvec)"),
    B("bvec greaterThanEqual(uvec, uvec)"),
    B("bvec equal(uvec, uvec)"),
    B("bvec notEqual(uvec, uvec)"),
)

#: name, coordinate, projective coordinates, offset, derivative, whether
#: the dimension has Lod and bias forms.
_DIMENSIONS = (
    ("1D", "float", ("vec2", "vec4"), "int", "float", True),
    ("2D", "vec2", ("vec3", "vec4"), "ivec2", "vec2", True),
    ("3D", "vec3", ("vec4",), "ivec3", "vec3", True),
    ("Cube", "vec3", (), None, "vec3", True),
    ("2DRect", "vec2", ("vec3", "vec4"), "ivec2", "vec2", False),
    ("1DArray", "vec2", (), "int", "float", True),
    ("2DArray", "vec3", (), "ivec2", "vec2", True),
)
#: The float lookups GLSL 1.10 (or an extension glslx checks alongside)
#: already names, which the table does not repeat.
_CORE_FLOAT = {"1D", "2D", "3D", "Cube"}


def _grad_and_offset(ret: str, fn: str, sampler: str, coord: str, grad: str, offset, *, bias: bool) -> list:
    """``fnGrad``, and where the lookup takes an offset ``fnOffset`` and
    ``fnGradOffset`` (with a bias, in fragment shaders, when ``bias``)."""
    rows = [T(f"{ret} {fn}Grad({sampler}, {coord}, {grad}, {grad})")]
    if offset is not None:
        rows.append(T(f"{ret} {fn}Offset({sampler}, {coord}, {offset})"))
        rows.append(T(f"{ret} {fn}GradOffset({sampler}, {coord}, {grad}, {grad}, {offset})"))
        if bias:
            rows.append(T(f"{ret} {fn}Offset({sampler}, {coord}, {offset}, float)", stages=FRAGMENT))
    return rows


def _lookups():
    rows = []
    for dim, coord, projs, offset, grad, lod in _DIMENSIONS:
        for g in ("", "i", "u"):
            ret, sampler = f"{g}vec4", f"{g}sampler{dim}"
            name = f"texture{dim}"
            plain = [(name, coord)] + [(name + "Proj", p) for p in projs]
            for fn, c in plain:
                if g or dim not in _CORE_FLOAT:
                    rows.append(T(f"{ret} {fn}({sampler}, {c})"))
                    if lod:
                        rows.append(T(f"{ret} {fn}({sampler}, {c}, float)", stages=FRAGMENT))
                        rows.append(T(f"{ret} {fn}Lod({sampler}, {c}, float)"))
                rows += _grad_and_offset(ret, fn, sampler, c, grad, offset, bias=lod)
                if offset is not None and lod:
                    rows.append(T(f"{ret} {fn}LodOffset({sampler}, {c}, float, {offset})"))
    return rows


# texelFetch: (dimension, coordinate, whether it takes a lod, offset type)
_FETCH = (
    ("1D", "int", True, "int"),
    ("2D", "ivec2", True, "ivec2"),
    ("3D", "ivec3", True, "ivec3"),
    ("2DRect", "ivec2", False, "ivec2"),
    ("1DArray", "ivec2", True, "int"),
    ("2DArray", "ivec3", True, "ivec2"),
    ("Buffer", "int", False, None),
)
# textureSize: (dimension, result, whether it takes a lod)
_SIZE = (
    ("1D", "int", True), ("2D", "ivec2", True), ("3D", "ivec3", True), ("Cube", "ivec2", True),
    ("2DRect", "ivec2", False), ("1DArray", "ivec2", True), ("2DArray", "ivec3", True),
    ("Buffer", "int", False),
)


def _fetch_and_size():
    rows = []
    for dim, coord, lod, offset in _FETCH:
        extra = ", int" if lod else ""
        rows.append(T(f"gvec4 texelFetch{dim}(gsampler{dim}, {coord}{extra})"))
        if offset is not None:
            rows.append(T(f"gvec4 texelFetch{dim}Offset(gsampler{dim}, {coord}{extra}, {offset})"))
    for dim, result, lod in _SIZE:
        rows.append(T(f"{result} textureSize{dim}(gsampler{dim}{', int' if lod else ''})"))
    return rows


#: Depth-comparison lookups: dimension, coordinate, projective coordinate,
#: offset, derivative, Lod forms, bias forms.
_SHADOW = (
    ("1D", "vec3", "vec4", "int", "float", True, True),
    ("2D", "vec3", "vec4", "ivec2", "vec2", True, True),
    ("1DArray", "vec3", None, "int", "float", True, True),
    ("2DArray", "vec4", None, "ivec2", "vec2", False, False),
    ("2DRect", "vec3", "vec4", "ivec2", "vec2", False, False),
    ("Cube", "vec4", None, None, "vec3", False, False),
)


def _shadow():
    rows = []
    for dim, coord, proj, offset, grad, lod, bias in _SHADOW:
        sampler = f"sampler{dim}Shadow"
        forms = [(f"shadow{dim}", coord)] + ([(f"shadow{dim}Proj", proj)] if proj else [])
        for fn, c in forms:
            if dim not in ("1D", "2D"):  # shadow1D*/shadow2D*: GLSL 1.10 has them
                rows.append(T(f"vec4 {fn}({sampler}, {c})"))
                if bias:
                    rows.append(T(f"vec4 {fn}({sampler}, {c}, float)", stages=FRAGMENT))
            rows += _grad_and_offset("vec4", fn, sampler, c, grad, offset, bias=bias)
            if lod:
                lod_name = f"{fn}Lod"
                if dim == "1DArray":
                    rows.append(T(f"vec4 {lod_name}({sampler}, {c}, float)"))
                if offset is not None:
                    rows.append(T(f"vec4 {lod_name}Offset({sampler}, {c}, float, {offset})"))
    return rows


#: GLSL 1.10's Lod lookups (vertex-only there) in fragment shaders.
LOD_IN_FRAGMENT = tuple(T(sig, stages=FRAGMENT) for sig, _ in _LOD_SIGNATURES)

ROWS: tuple[Builtin, ...] = COMMON + tuple(_lookups()) + tuple(_fetch_and_size()) + tuple(_shadow()) \
    + LOD_IN_FRAGMENT
