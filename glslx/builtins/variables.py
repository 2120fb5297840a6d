"""Built-in variables and uniform state, as table rows.

* GLSL 1.10 §7.1 vertex special variables (gl_Position, gl_PointSize,
  gl_ClipVertex), §7.2 fragment special variables (gl_FragCoord,
  gl_FrontFacing, gl_FragColor, gl_FragData, gl_FragDepth), §7.3 vertex
  attributes, §7.5 built-in uniform state, §7.6 varying variables.  "The
  size [of gl_TexCoord] can be at most gl_MaxTextureCoords"; gl_TexCoord
  may be redeclared with a size.
* GLSL 1.20 adds gl_PointCoord and ``invariant`` redeclaration (§4.6.1:
  built-in outputs of the vertex shader, built-in inputs and outputs of the
  fragment shader).
* GLSL 1.30 deprecates the attributes, varyings, gl_FragColor/gl_FragData,
  gl_ClipVertex and all uniform state except gl_DepthRange (removed from the
  core profile from 1.40), adds gl_VertexID, gl_ClipDistance and
  interpolation-qualifier redeclaration of the color varyings (§4.3.7).
  1.40 gl_InstanceID; 1.50 gl_PrimitiveID/gl_Layer; 4.20 ``layout``
  redeclaration of gl_FragDepth (depth_any, depth_greater ...).
* GLSL ES 1.00 §7: gl_Position gl_PointSize gl_FragCoord gl_FrontFacing
  gl_FragColor gl_FragData[gl_MaxDrawBuffers] gl_PointCoord and the uniform
  gl_DepthRange only; ``invariant gl_Position`` is allowed.

Each row's ``legacy`` string names the fixed-function state it stands for;
the translator uses it to name the uniform or input that replaces it.
"""

from __future__ import annotations

import re
from enum import Enum

from ..records import record
from ..types import ArrayType, StructField, StructType, Type, type_by_name
from ..version import Version
from .constants import constant_value
from .signatures import ALL, COMPUTE, FRAGMENT, GEOMETRY, VERTEX, Availability, Stage, as_stage

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

# ---------------------------------------------------------------------------
# Built-in struct types (GLSL 1.10 §7.5; ES 1.00 §7.5 for gl_DepthRangeParameters)


def _struct(name: str, *fields: tuple[str, str]) -> StructType:
    return StructType(name, tuple(StructField(n, type_by_name(t)) for t, n in fields), "builtin")


_V4 = "vec4"
STRUCTS: dict[str, StructType] = {s.name: s for s in (
    _struct("gl_DepthRangeParameters", ("float", "near"), ("float", "far"), ("float", "diff")),
    _struct("gl_PointParameters", ("float", "size"), ("float", "sizeMin"), ("float", "sizeMax"),
            ("float", "fadeThresholdSize"), ("float", "distanceConstantAttenuation"),
            ("float", "distanceLinearAttenuation"), ("float", "distanceQuadraticAttenuation")),
    _struct("gl_MaterialParameters", (_V4, "emission"), (_V4, "ambient"), (_V4, "diffuse"),
            (_V4, "specular"), ("float", "shininess")),
    _struct("gl_LightSourceParameters", (_V4, "ambient"), (_V4, "diffuse"), (_V4, "specular"),
            (_V4, "position"), (_V4, "halfVector"), ("vec3", "spotDirection"),
            ("float", "spotExponent"), ("float", "spotCutoff"), ("float", "spotCosCutoff"),
            ("float", "constantAttenuation"), ("float", "linearAttenuation"),
            ("float", "quadraticAttenuation")),
    _struct("gl_LightModelParameters", (_V4, "ambient")),
    _struct("gl_LightModelProducts", (_V4, "sceneColor")),
    _struct("gl_LightProducts", (_V4, "ambient"), (_V4, "diffuse"), (_V4, "specular")),
    _struct("gl_FogParameters", (_V4, "color"), ("float", "density"), ("float", "start"),
            ("float", "end"), ("float", "scale")),
    # GLSL 1.50 §7.1: "in gl_PerVertex { vec4 gl_Position; float
    # gl_PointSize; float gl_ClipDistance[]; } gl_in[];" in the geometry
    # language, read here as a struct (gl_ClipDistance is not modelled).
    _struct("gl_PerVertex", (_V4, "gl_Position"), ("float", "gl_PointSize")),
)}

#: The GL state behind each field of the built-in structs (GLSL 1.10 §7.5).
STRUCT_FIELD_STATE: dict[tuple[str, str], str] = {
    ("gl_DepthRangeParameters", "near"): "glDepthRange near",
    ("gl_DepthRangeParameters", "far"): "glDepthRange far",
    ("gl_DepthRangeParameters", "diff"): "glDepthRange far - near",
    ("gl_PointParameters", "size"): "glPointSize",
    ("gl_PointParameters", "sizeMin"): "GL_POINT_SIZE_MIN",
    ("gl_PointParameters", "sizeMax"): "GL_POINT_SIZE_MAX",
    ("gl_PointParameters", "fadeThresholdSize"): "GL_POINT_FADE_THRESHOLD_SIZE",
    ("gl_PointParameters", "distanceConstantAttenuation"): "GL_POINT_DISTANCE_ATTENUATION[0]",
    ("gl_PointParameters", "distanceLinearAttenuation"): "GL_POINT_DISTANCE_ATTENUATION[1]",
    ("gl_PointParameters", "distanceQuadraticAttenuation"): "GL_POINT_DISTANCE_ATTENUATION[2]",
    ("gl_MaterialParameters", "emission"): "material GL_EMISSION",
    ("gl_MaterialParameters", "ambient"): "material GL_AMBIENT",
    ("gl_MaterialParameters", "diffuse"): "material GL_DIFFUSE",
    ("gl_MaterialParameters", "specular"): "material GL_SPECULAR",
    ("gl_MaterialParameters", "shininess"): "material GL_SHININESS",
    ("gl_LightSourceParameters", "ambient"): "light i GL_AMBIENT",
    ("gl_LightSourceParameters", "diffuse"): "light i GL_DIFFUSE",
    ("gl_LightSourceParameters", "specular"): "light i GL_SPECULAR",
    ("gl_LightSourceParameters", "position"): "light i GL_POSITION (eye space)",
    ("gl_LightSourceParameters", "halfVector"): "light i derived half vector",
    ("gl_LightSourceParameters", "spotDirection"): "light i GL_SPOT_DIRECTION (eye space)",
    ("gl_LightSourceParameters", "spotExponent"): "light i GL_SPOT_EXPONENT",
    ("gl_LightSourceParameters", "spotCutoff"): "light i GL_SPOT_CUTOFF (degrees)",
    ("gl_LightSourceParameters", "spotCosCutoff"): "light i cos(GL_SPOT_CUTOFF)",
    ("gl_LightSourceParameters", "constantAttenuation"): "light i GL_CONSTANT_ATTENUATION",
    ("gl_LightSourceParameters", "linearAttenuation"): "light i GL_LINEAR_ATTENUATION",
    ("gl_LightSourceParameters", "quadraticAttenuation"): "light i GL_QUADRATIC_ATTENUATION",
    ("gl_LightModelParameters", "ambient"): "GL_LIGHT_MODEL_AMBIENT",
    ("gl_LightModelProducts", "sceneColor"): "material emission + material ambient * "
                                             "GL_LIGHT_MODEL_AMBIENT",
    ("gl_LightProducts", "ambient"): "material ambient * light i ambient",
    ("gl_LightProducts", "diffuse"): "material diffuse * light i diffuse",
    ("gl_LightProducts", "specular"): "material specular * light i specular",
    ("gl_FogParameters", "color"): "GL_FOG_COLOR",
    ("gl_FogParameters", "density"): "GL_FOG_DENSITY",
    ("gl_FogParameters", "start"): "GL_FOG_START",
    ("gl_FogParameters", "end"): "GL_FOG_END",
    ("gl_FogParameters", "scale"): "1 / (GL_FOG_END - GL_FOG_START)",
}


# ---------------------------------------------------------------------------
# Rows


class Access(Enum):
    READ_ONLY = "read-only"     # inputs, attributes, uniforms, constants
    WRITE = "write"             # outputs: written by the shader, may be read back after
    READ_WRITE = "read-write"


@record(frozen=True, slots=True)
class Redeclare:
    """A permitted redeclaration: ``what`` is ``size`` (an unsized array
    given a size), ``invariant``, ``interpolation`` (flat/smooth/...) or
    ``layout``; from ``since`` (desktop) / ``es_since`` (ES)."""

    what: str
    since: Optional[int] = 110
    es_since: Optional[int] = None

    def allowed(self, version: Version) -> bool:
        first = self.es_since if version.is_es else self.since
        return first is not None and version.number >= first


SIZE = Redeclare("size", 110)
INVARIANT = Redeclare("invariant", 120, 100)
INTERPOLATION = Redeclare("interpolation", 130)
LAYOUT = Redeclare("layout", 420)

_DECL = re.compile(r"^(\w+)\s+(\w+)\s*(?:\[(\w*)\])?$")


@record(frozen=True, slots=True)
class BuiltinVariable(Availability):
    """``decl`` is ``TYPE NAME`` or ``TYPE NAME[SIZE]`` where SIZE is a
    number, a built-in constant name, or empty (unsized); ``storage`` is the
    spec's qualifier (attribute, varying, uniform, in, out, const)."""

    decl: str
    stages: frozenset = ALL
    storage: str = "in"
    access: Access = Access.READ_ONLY
    legacy: str = ""
    redeclare: tuple[Redeclare, ...] = ()
    max_size: Optional[str] = None  # bound of an unsized array (a constant name)
    #: Size of the inner dimension of an array of arrays (a constant name):
    #: only GL_EXT_geometry_shader4's ``gl_TexCoordIn[][]``.
    inner_size: Optional[str] = None

    @property
    def name(self) -> str:
        return self._parts()[1]

    def _parts(self) -> tuple[str, str, Optional[str]]:
        m = _DECL.match(self.decl)
        if not m:
            raise ValueError(f"bad built-in variable declaration {self.decl!r}")
        return m.group(1), m.group(2), m.group(3)

    @property
    def element_type(self) -> Type:
        word = self._parts()[0]
        t = STRUCTS.get(word) or type_by_name(word)
        if t is None:
            raise ValueError(f"unknown type {word!r} in {self.decl!r}")
        return t

    @property
    def is_array(self) -> bool:
        return self._parts()[2] is not None

    def type_in(self, version: Version) -> Type:
        """The declared type; array sizes named by a constant take the
        constant's (minimum) value in ``version``."""
        base, _, size = self._parts()
        t = self.element_type
        if self.inner_size is not None:
            t = ArrayType(t, constant_value(self.inner_size, version))
        if size is None:
            return t
        if size == "":
            return ArrayType(t, None)
        if size.isdigit():
            return ArrayType(t, int(size))
        return ArrayType(t, constant_value(size, version))

    @property
    def type(self) -> Type:
        """The type with constant-named sizes at their GLSL 1.10 minimums."""
        return self.type_in(Version(110))

    def can_redeclare(self, what: str, version: Version) -> bool:
        return any(r.what == what and r.allowed(version) for r in self.redeclare)


V = BuiltinVariable
_OLD = dict(deprecated_in=130, removed_in=140)
_OUT = dict(storage="out", access=Access.WRITE)
_V_OUT = dict(stages=VERTEX, **_OUT)
_F_IN = dict(stages=FRAGMENT, storage="in")
_F_OUT = dict(stages=FRAGMENT, **_OUT)
_INV = (INVARIANT,)

SPECIAL = (
    # GLSL 1.10 §7.1 / ES 1.00 §7.1
    V("vec4 gl_Position", es_since=100, legacy="clip-space position (ftransform() output)",
      redeclare=_INV, **_V_OUT),
    V("float gl_PointSize", es_since=100, legacy="point size (GL_VERTEX_PROGRAM_POINT_SIZE)",
      redeclare=_INV, **_V_OUT),
    V("vec4 gl_ClipVertex", legacy="eye-space position compared with glClipPlane planes",
      redeclare=_INV, **_OLD, **_V_OUT),
    # GLSL 1.10 §7.2 / ES 1.00 §7.2
    V("vec4 gl_FragCoord", es_since=100, legacy="window position (x, y, z, 1/w)",
      redeclare=_INV, **_F_IN),
    # ES 1.00 §4.6.4: "It is an error to declare gl_FrontFacing as invariant."
    V("bool gl_FrontFacing", es_since=100, legacy="front-facing primitive",
      redeclare=(Redeclare("invariant", 120, None),), **_F_IN),
    V("vec4 gl_FragColor", es_since=100, es_until=300,
      legacy="color written to every draw buffer", redeclare=_INV, **_OLD, **_F_OUT),
    V("vec4 gl_FragData[gl_MaxDrawBuffers]", es_since=100, es_until=300,
      legacy="color of draw buffer i (glDrawBuffers)", redeclare=_INV, **_OLD, **_F_OUT),
    V("float gl_FragDepth", es_since=300, legacy="window depth",
      redeclare=(INVARIANT, LAYOUT), **_F_OUT),
    V("vec2 gl_PointCoord", since=120, es_since=100, legacy="point sprite coordinate",
      redeclare=_INV, **_F_IN),
    # GL_EXT_frag_depth (ES 1.00): "a new built-in fragment shader output
    # ... gl_FragDepthEXT" of type float; core as gl_FragDepth in ES 3.00.
    V("float gl_FragDepthEXT", since=None, es_since=100, es_until=300, extension="GL_EXT_frag_depth",
      legacy="window depth (GL_EXT_frag_depth)", **_F_OUT),
    # GL_EXT_gpu_shader4 §7.1: "gl_VertexID" and "gl_InstanceID" are
    # vertex shader inputs ("int gl_VertexID; // read-only"), and §7.2
    # "gl_PrimitiveID" a fragment shader input, of type int.
    V("int gl_VertexID", until=130, stages=VERTEX, extension="GL_EXT_gpu_shader4", legacy="vertex index"),
    V("int gl_InstanceID", until=130, stages=VERTEX, extension="GL_EXT_gpu_shader4",
      legacy="instance index"),
    V("int gl_PrimitiveID", until=130, extension="GL_EXT_gpu_shader4", legacy="primitive index", **_F_IN),
    # GLSL 1.30+ (names a translator must know; ES 3.00 where given)
    V("int gl_VertexID", since=130, es_since=300, stages=VERTEX, legacy="vertex index"),
    V("int gl_InstanceID", since=140, es_since=300, stages=VERTEX, legacy="instance index"),
    V("float gl_ClipDistance[]", since=130, max_size="gl_MaxClipDistances",
      legacy="user clip distances (GL_CLIP_DISTANCEi)", redeclare=(SIZE,), **_V_OUT),
    V("float gl_ClipDistance[]", since=130, max_size="gl_MaxClipDistances",
      legacy="interpolated clip distances", redeclare=(SIZE,), **_F_IN),
    V("int gl_PrimitiveIDIn", since=150, es_since=320, stages=GEOMETRY, legacy="primitive index"),
    V("int gl_PrimitiveID", since=150, es_since=320, stages=GEOMETRY, legacy="primitive index",
      **_OUT),
    V("int gl_PrimitiveID", since=150, es_since=320, legacy="primitive index", **_F_IN),
    V("int gl_Layer", since=150, es_since=320, stages=GEOMETRY, legacy="layered render target",
      **_OUT),
    V("int gl_Layer", since=430, es_since=320, legacy="layered render target", **_F_IN),
    V("int gl_ViewportIndex", since=410, stages=GEOMETRY, legacy="viewport index", **_OUT),
    V("int gl_SampleID", since=400, es_since=320, legacy="sample index", **_F_IN),
    V("vec2 gl_SamplePosition", since=400, es_since=320, legacy="sample position", **_F_IN),
    V("int gl_SampleMaskIn[]", since=400, es_since=320, legacy="coverage mask", **_F_IN),
    V("int gl_SampleMask[]", since=400, es_since=320, legacy="output coverage mask", **_F_OUT),
    V("bool gl_HelperInvocation", since=450, es_since=310, legacy="helper invocation", **_F_IN),
    # GLSL 4.30 compute-stage inputs (ES 3.10)
    V("uvec3 gl_NumWorkGroups", since=430, es_since=310, stages=COMPUTE, legacy="dispatch size"),
    V("uvec3 gl_WorkGroupID", since=430, es_since=310, stages=COMPUTE, legacy="work group"),
    V("uvec3 gl_LocalInvocationID", since=430, es_since=310, stages=COMPUTE, legacy="local id"),
    V("uvec3 gl_GlobalInvocationID", since=430, es_since=310, stages=COMPUTE, legacy="global id"),
    V("uint gl_LocalInvocationIndex", since=430, es_since=310, stages=COMPUTE, legacy="local index"),
)

# GLSL 1.10 §7.3 built-in vertex attributes
_ATTR = dict(stages=VERTEX, storage="attribute", **_OLD)
ATTRIBUTES = (
    V("vec4 gl_Color", legacy="glColor (GL_COLOR_ARRAY)", **_ATTR),
    V("vec4 gl_SecondaryColor", legacy="glSecondaryColor (GL_SECONDARY_COLOR_ARRAY)", **_ATTR),
    V("vec3 gl_Normal", legacy="glNormal (GL_NORMAL_ARRAY)", **_ATTR),
    V("vec4 gl_Vertex", legacy="glVertex (GL_VERTEX_ARRAY)", **_ATTR),
    *(V(f"vec4 gl_MultiTexCoord{i}", legacy=f"glMultiTexCoord(GL_TEXTURE{i})", **_ATTR)
      for i in range(8)),
    V("float gl_FogCoord", legacy="glFogCoord (GL_FOG_COORD_ARRAY)", **_ATTR),
)

# GLSL 1.10 §7.6 varying variables
_VARY_OUT = dict(stages=VERTEX, storage="varying", access=Access.WRITE, **_OLD)
_VARY_IN = dict(stages=FRAGMENT, storage="varying", **_OLD)
_COLOR_REDECL = (INVARIANT, INTERPOLATION)
VARYINGS = (
    V("vec4 gl_FrontColor", legacy="front primary color", redeclare=_COLOR_REDECL, **_VARY_OUT),
    V("vec4 gl_BackColor", legacy="back primary color", redeclare=_COLOR_REDECL, **_VARY_OUT),
    V("vec4 gl_FrontSecondaryColor", legacy="front secondary color", redeclare=_COLOR_REDECL,
      **_VARY_OUT),
    V("vec4 gl_BackSecondaryColor", legacy="back secondary color", redeclare=_COLOR_REDECL,
      **_VARY_OUT),
    V("vec4 gl_TexCoord[]", max_size="gl_MaxTextureCoords", legacy="texture coordinate set i",
      redeclare=(SIZE, INVARIANT), **_VARY_OUT),
    V("float gl_FogFragCoord", legacy="fog coordinate", redeclare=_INV, **_VARY_OUT),
    V("vec4 gl_Color", legacy="primary color (front or back by facing)",
      redeclare=_COLOR_REDECL, **_VARY_IN),
    V("vec4 gl_SecondaryColor", legacy="secondary color (front or back by facing)",
      redeclare=_COLOR_REDECL, **_VARY_IN),
    V("vec4 gl_TexCoord[]", max_size="gl_MaxTextureCoords", legacy="texture coordinate set i",
      redeclare=(SIZE, INVARIANT), **_VARY_IN),
    V("float gl_FogFragCoord", legacy="fog coordinate", redeclare=_INV, **_VARY_IN),
)

# GLSL 1.10 §7.5 built-in uniform state (vertex and fragment)
_U = dict(storage="uniform", **_OLD)


def _matrix_rows(name: str, t: str, state: str, size: str = "") -> tuple[BuiltinVariable, ...]:
    dims = f"[{size}]" if size else ""
    return (
        V(f"{t} gl_{name}{dims}", legacy=state, **_U),
        V(f"{t} gl_{name}Inverse{dims}", legacy=f"inverse({state})", **_U),
        V(f"{t} gl_{name}Transpose{dims}", legacy=f"transpose({state})", **_U),
        V(f"{t} gl_{name}InverseTranspose{dims}", legacy=f"transpose(inverse({state}))", **_U),
    )


UNIFORMS = (
    *_matrix_rows("ModelViewMatrix", "mat4", "GL_MODELVIEW matrix"),
    *_matrix_rows("ProjectionMatrix", "mat4", "GL_PROJECTION matrix"),
    *_matrix_rows("ModelViewProjectionMatrix", "mat4", "GL_PROJECTION * GL_MODELVIEW matrix"),
    *_matrix_rows("TextureMatrix", "mat4", "GL_TEXTURE matrix of unit i", "gl_MaxTextureCoords"),
    V("mat3 gl_NormalMatrix",
      legacy="transpose(inverse(upper-left 3x3 of GL_MODELVIEW matrix))", **_U),
    V("float gl_NormalScale", legacy="normal rescale factor (GL_RESCALE_NORMAL)", **_U),
    V("gl_DepthRangeParameters gl_DepthRange", storage="uniform", es_since=100,
      legacy="glDepthRange (near, far, far - near)"),
    V("vec4 gl_ClipPlane[gl_MaxClipPlanes]", legacy="glClipPlane(GL_CLIP_PLANEi), eye space", **_U),
    V("gl_PointParameters gl_Point", legacy="glPointSize / glPointParameter", **_U),
    V("gl_MaterialParameters gl_FrontMaterial", legacy="glMaterial(GL_FRONT)", **_U),
    V("gl_MaterialParameters gl_BackMaterial", legacy="glMaterial(GL_BACK)", **_U),
    V("gl_LightSourceParameters gl_LightSource[gl_MaxLights]", legacy="glLight(GL_LIGHTi)", **_U),
    V("gl_LightModelParameters gl_LightModel", legacy="glLightModel(GL_LIGHT_MODEL_AMBIENT)",
      **_U),
    V("gl_LightModelProducts gl_FrontLightModelProduct",
      legacy="front emission + front ambient * light-model ambient", **_U),
    V("gl_LightModelProducts gl_BackLightModelProduct",
      legacy="back emission + back ambient * light-model ambient", **_U),
    V("gl_LightProducts gl_FrontLightProduct[gl_MaxLights]",
      legacy="front material * light i (ambient, diffuse, specular)", **_U),
    V("gl_LightProducts gl_BackLightProduct[gl_MaxLights]",
      legacy="back material * light i (ambient, diffuse, specular)", **_U),
    V("vec4 gl_TextureEnvColor[gl_MaxTextureUnits]",
      legacy="glTexEnv(GL_TEXTURE_ENV_COLOR) of unit i", **_U),
    *(V(f"vec4 gl_EyePlane{c}[gl_MaxTextureCoords]",
        legacy=f"glTexGen(GL_{c}, GL_EYE_PLANE) of unit i", **_U) for c in "STRQ"),
    *(V(f"vec4 gl_ObjectPlane{c}[gl_MaxTextureCoords]",
        legacy=f"glTexGen(GL_{c}, GL_OBJECT_PLANE) of unit i", **_U) for c in "STRQ"),
    V("gl_FogParameters gl_Fog", legacy="glFog (color, density, start, end, 1/(end-start))", **_U),
)

# GL_EXT_geometry_shader4, "Additions to Chapter 7 of the OpenGL Shading
# Language Specification": the geometry language's built-in inputs
# ("varying in vec4 gl_FrontColorIn[gl_VerticesIn]; ... varying in vec4
# gl_TexCoordIn[gl_VerticesIn][]; ... varying in vec4
# gl_PositionIn[gl_VerticesIn]; varying in float gl_PointSizeIn[gl_VerticesIn];
# varying in vec4 gl_ClipVertexIn[gl_VerticesIn];"), "int gl_PrimitiveIDIn"
# and the constant "const int gl_VerticesIn" (its value comes from the
# input primitive type the application sets with ProgramParameteriEXT, so
# it is a constant whose value the shader text does not give); the outputs
# "gl_Position, gl_PointSize, gl_ClipVertex", "varying out vec4
# gl_FrontColor; ... varying out vec4 gl_TexCoord[]; varying out float
# gl_FogFragCoord;", "int gl_PrimitiveID" and "int gl_Layer".  Arrays
# sized by gl_VerticesIn are unsized here; ``max_size="gl_VerticesIn"``
# marks them as per-vertex inputs, which may be indexed with a variable.
_G4 = dict(since=110, until=150, stages=GEOMETRY, extension="GL_EXT_geometry_shader4")
_G4_IN = dict(storage="varying", max_size="gl_VerticesIn", **_G4)
_G4_OUT = dict(storage="varying", access=Access.WRITE, **_G4)
GEOMETRY4 = (
    V("int gl_VerticesIn", storage="const", legacy="vertices per input primitive (GEOMETRY_INPUT_TYPE_EXT)",
      **_G4),
    V("int gl_PrimitiveIDIn", legacy="primitive index", **_G4),
    V("vec4 gl_FrontColorIn[]", legacy="front primary color of vertex i", **_G4_IN),
    V("vec4 gl_BackColorIn[]", legacy="back primary color of vertex i", **_G4_IN),
    V("vec4 gl_FrontSecondaryColorIn[]", legacy="front secondary color of vertex i", **_G4_IN),
    V("vec4 gl_BackSecondaryColorIn[]", legacy="back secondary color of vertex i", **_G4_IN),
    V("vec4 gl_TexCoordIn[]", inner_size="gl_MaxTextureCoords", legacy="texture coordinate set j of vertex i",
      **_G4_IN),
    V("float gl_FogFragCoordIn[]", legacy="fog coordinate of vertex i", **_G4_IN),
    V("vec4 gl_PositionIn[]", legacy="clip-space position of vertex i", **_G4_IN),
    V("float gl_PointSizeIn[]", legacy="point size of vertex i", **_G4_IN),
    V("vec4 gl_ClipVertexIn[]", legacy="eye-space clip vertex of vertex i", **_G4_IN),
    V("vec4 gl_Position", legacy="clip-space position of the emitted vertex", **_G4, **_OUT),
    V("float gl_PointSize", legacy="point size of the emitted vertex", **_G4, **_OUT),
    V("vec4 gl_ClipVertex", legacy="eye-space clip vertex of the emitted vertex", **_G4, **_OUT),
    V("vec4 gl_FrontColor", legacy="front primary color", **_G4_OUT),
    V("vec4 gl_BackColor", legacy="back primary color", **_G4_OUT),
    V("vec4 gl_FrontSecondaryColor", legacy="front secondary color", **_G4_OUT),
    V("vec4 gl_BackSecondaryColor", legacy="back secondary color", **_G4_OUT),
    V("vec4 gl_TexCoord[]", max_size="gl_MaxTextureCoords", legacy="texture coordinate set i",
      redeclare=(SIZE,), **_G4_OUT),
    V("float gl_FogFragCoord", legacy="fog coordinate", **_G4_OUT),
    V("int gl_PrimitiveID", legacy="primitive index", **_G4, **_OUT),
    V("int gl_Layer", legacy="layered render target", **_G4, **_OUT),
)

# GLSL 1.50 §7.1: the geometry language's "in gl_PerVertex { ... } gl_in[];"
# (one element per input vertex, sized by the input layout: marked as a
# per-vertex input, like GL_EXT_geometry_shader4's arrays) and the outputs
# "out gl_PerVertex { vec4 gl_Position; float gl_PointSize; float
# gl_ClipDistance[]; };".
_G15 = dict(since=150, es_since=320, stages=GEOMETRY)
GEOMETRY_150 = (
    V("gl_PerVertex gl_in[]", max_size="gl_VerticesIn", legacy="per-vertex inputs", **_G15),
    V("vec4 gl_Position", legacy="clip-space position of the emitted vertex", **_G15, **_OUT),
    V("float gl_PointSize", legacy="point size of the emitted vertex", **_G15, **_OUT),
    V("float gl_ClipDistance[]", max_size="gl_MaxClipDistances", legacy="user clip distances",
      redeclare=(SIZE,), since=150, stages=GEOMETRY, **_OUT),
)

VARIABLE_ROWS: tuple[BuiltinVariable, ...] = (SPECIAL + ATTRIBUTES + VARYINGS + UNIFORMS + GEOMETRY4
                                              + GEOMETRY_150)


def _index() -> dict[str, tuple[BuiltinVariable, ...]]:
    by_name: dict[str, list[BuiltinVariable]] = {}
    for row in VARIABLE_ROWS:
        by_name.setdefault(row.name, []).append(row)
    return {k: tuple(v) for k, v in by_name.items()}


_BY_NAME = _index()


def lookup_variable(name: str, version: Version, stage: "Stage | str",
                    extensions: frozenset = frozenset()) -> Optional[BuiltinVariable]:
    """The row of built-in variable ``name`` in ``version`` and ``stage``
    (``gl_Color`` is an attribute in vertex and a varying in fragment); a
    row behind an extension only while that extension is in ``extensions``."""
    st = as_stage(stage)
    for row in _BY_NAME.get(name, ()):
        if st in row.stages and row.in_version(version) and (row.extension is None or row.extension in extensions):
            return row
    return None


def variable_rows(name: str) -> tuple[BuiltinVariable, ...]:
    """Every row of ``name`` in any version or stage (for diagnostics such
    as "gl_FragColor is fragment-only")."""
    return _BY_NAME.get(name, ())


def variables_for(version: Version, stage: "Stage | str") -> dict[str, BuiltinVariable]:
    st = as_stage(stage)
    return {r.name: r for r in VARIABLE_ROWS if st in r.stages and r.in_version(version) and r.extension is None}


def is_builtin_variable_name(name: str, version: Version) -> bool:
    return any(r.in_version(version) for r in _BY_NAME.get(name, ()))
