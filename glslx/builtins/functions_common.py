"""Built-in functions other than texture lookups, as table rows.

Sources (facts, not text):

* GLSL 1.10 §8.1 angle and trigonometry, §8.2 exponential, §8.3 common,
  §8.4 geometric (``ftransform`` vertex-only), §8.5 matrix
  (``matrixCompMult``), §8.6 vector relational, §8.8 fragment processing
  ("available only in fragment shaders"), §8.9 noise.
* GLSL 1.20 §8.5 adds ``outerProduct`` and ``transpose`` and lets
  ``matrixCompMult`` take the non-square matrices.
* GLSL ES 1.00 §8: the 1.10 list without ``ftransform`` and noise; §8.8
  derivatives only with ``GL_OES_standard_derivatives`` (core in ES 3.00).
* GLSL 1.30 §8.1-8.6 add hyperbolic functions, ``trunc round roundEven
  modf isnan isinf``, int/uint forms of ``abs sign min max clamp`` and of
  the relational functions, ``mix`` with a bool selector; 1.40 ``inverse``;
  1.50 ``determinant`` and the geometry-stage ``EmitVertex EndPrimitive``;
  3.30 the float bit casts; 4.00 doubles, ``fma frexp ldexp``, packing and
  the integer functions (§8.8); 4.20/4.30 barriers and atomics.
  ES 3.00/3.10/3.20 take these over in the versions given in ``es_since``.

Calls to functions with ``out`` parameters, lookups, noise, derivatives,
interpolation, barriers and atomics are never constant expressions
(``constant=False``).
"""

from __future__ import annotations

from .signatures import COMPUTE, FRAGMENT, GEOMETRY, TESS_CONTROL, VERTEX, Builtin

B = Builtin

# -- §8.1 Angle and trigonometry functions ------------------------------------
ANGLE = (
    B("genType radians(genType)", es_since=100),
    B("genType degrees(genType)", es_since=100),
    B("genType sin(genType)", es_since=100),
    B("genType cos(genType)", es_since=100),
    B("genType tan(genType)", es_since=100),
    B("genType asin(genType)", es_since=100),
    B("genType acos(genType)", es_since=100),
    B("genType atan(genType, genType)", es_since=100),
    B("genType atan(genType)", es_since=100),
    # GLSL 1.30 §8.1
    B("genType sinh(genType)", since=130, es_since=300),
    B("genType cosh(genType)", since=130, es_since=300),
    B("genType tanh(genType)", since=130, es_since=300),
    B("genType asinh(genType)", since=130, es_since=300),
    B("genType acosh(genType)", since=130, es_since=300),
    B("genType atanh(genType)", since=130, es_since=300),
)

# -- §8.2 Exponential functions ------------------------------------------------
EXPONENTIAL = (
    B("genType pow(genType, genType)", es_since=100),
    B("genType exp(genType)", es_since=100),
    B("genType log(genType)", es_since=100),
    B("genType exp2(genType)", es_since=100),
    B("genType log2(genType)", es_since=100),
    B("genType sqrt(genType)", es_since=100),
    B("genType inversesqrt(genType)", es_since=100),
    # GLSL 4.00 §8.2
    B("genDType sqrt(genDType)", since=400),
    B("genDType inversesqrt(genDType)", since=400),
)

# -- §8.3 Common functions -----------------------------------------------------
COMMON = (
    B("genType abs(genType)", es_since=100),
    B("genType sign(genType)", es_since=100),
    B("genType floor(genType)", es_since=100),
    B("genType ceil(genType)", es_since=100),
    B("genType fract(genType)", es_since=100),
    B("genType mod(genType, float)", es_since=100),
    B("genType mod(genType, genType)", es_since=100),
    B("genType min(genType, genType)", es_since=100),
    B("genType min(genType, float)", es_since=100),
    B("genType max(genType, genType)", es_since=100),
    B("genType max(genType, float)", es_since=100),
    B("genType clamp(genType, genType, genType)", es_since=100),
    B("genType clamp(genType, float, float)", es_since=100),
    B("genType mix(genType, genType, genType)", es_since=100),
    B("genType mix(genType, genType, float)", es_since=100),
    B("genType step(genType, genType)", es_since=100),
    B("genType step(float, genType)", es_since=100),
    B("genType smoothstep(genType, genType, genType)", es_since=100),
    B("genType smoothstep(float, float, genType)", es_since=100),
    # GLSL 1.30 §8.3
    B("genIType abs(genIType)", since=130, es_since=300),
    B("genIType sign(genIType)", since=130, es_since=300),
    B("genType trunc(genType)", since=130, es_since=300),
    B("genType round(genType)", since=130, es_since=300),
    B("genType roundEven(genType)", since=130, es_since=300),
    B("genType modf(genType, out genType)", since=130, es_since=300, constant=False),
    B("genIType min(genIType, genIType)", since=130, es_since=300),
    B("genIType min(genIType, int)", since=130, es_since=300),
    B("genUType min(genUType, genUType)", since=130, es_since=300),
    B("genUType min(genUType, uint)", since=130, es_since=300),
    B("genIType max(genIType, genIType)", since=130, es_since=300),
    B("genIType max(genIType, int)", since=130, es_since=300),
    B("genUType max(genUType, genUType)", since=130, es_since=300),
    B("genUType max(genUType, uint)", since=130, es_since=300),
    B("genIType clamp(genIType, genIType, genIType)", since=130, es_since=300),
    B("genIType clamp(genIType, int, int)", since=130, es_since=300),
    B("genUType clamp(genUType, genUType, genUType)", since=130, es_since=300),
    B("genUType clamp(genUType, uint, uint)", since=130, es_since=300),
    B("genType mix(genType, genType, genBType)", since=130, es_since=300),
    B("genBType isnan(genType)", since=130, es_since=300),
    B("genBType isinf(genType)", since=130, es_since=300),
    # GLSL 3.30 §8.3
    B("genIType floatBitsToInt(genType)", since=330, es_since=300),
    B("genUType floatBitsToUint(genType)", since=330, es_since=300),
    B("genType intBitsToFloat(genIType)", since=330, es_since=300),
    B("genType uintBitsToFloat(genUType)", since=330, es_since=300),
    # GLSL 4.00 §8.3
    B("genType fma(genType, genType, genType)", since=400, es_since=320),
    B("genType frexp(genType, out genIType)", since=400, es_since=310, constant=False),
    B("genType ldexp(genType, genIType)", since=400, es_since=310),
    # GLSL 4.50 §8.3 (ES 3.10): mix with a bool selector on int/uint/bool
    B("genIType mix(genIType, genIType, genBType)", since=450, es_since=310),
    B("genUType mix(genUType, genUType, genBType)", since=450, es_since=310),
    B("genBType mix(genBType, genBType, genBType)", since=450, es_since=310),
)

# GLSL 4.00 §8.3: the double-precision forms (desktop only).
COMMON_DOUBLE = (
    B("genDType abs(genDType)", since=400),
    B("genDType sign(genDType)", since=400),
    B("genDType floor(genDType)", since=400),
    B("genDType trunc(genDType)", since=400),
    B("genDType round(genDType)", since=400),
    B("genDType roundEven(genDType)", since=400),
    B("genDType ceil(genDType)", since=400),
    B("genDType fract(genDType)", since=400),
    B("genDType mod(genDType, double)", since=400),
    B("genDType mod(genDType, genDType)", since=400),
    B("genDType modf(genDType, out genDType)", since=400, constant=False),
    B("genDType min(genDType, genDType)", since=400),
    B("genDType min(genDType, double)", since=400),
    B("genDType max(genDType, genDType)", since=400),
    B("genDType max(genDType, double)", since=400),
    B("genDType clamp(genDType, genDType, genDType)", since=400),
    B("genDType clamp(genDType, double, double)", since=400),
    B("genDType mix(genDType, genDType, genDType)", since=400),
    B("genDType mix(genDType, genDType, double)", since=400),
    B("genDType mix(genDType, genDType, genBType)", since=400),
    B("genDType step(genDType, genDType)", since=400),
    B("genDType step(double, genDType)", since=400),
    B("genDType smoothstep(genDType, genDType, genDType)", since=400),
    B("genDType smoothstep(double, double, genDType)", since=400),
    B("genBType isnan(genDType)", since=400),
    B("genBType isinf(genDType)", since=400),
    B("genDType fma(genDType, genDType, genDType)", since=400),
    B("genDType frexp(genDType, out genIType)", since=400, constant=False),
    B("genDType ldexp(genDType, genIType)", since=400),
)

# -- GLSL 4.00 §8.4 Floating-point pack and unpack functions -------------------
PACKING = (
    B("uint packUnorm2x16(vec2)", since=400, es_since=300),
    B("vec2 unpackUnorm2x16(uint)", since=400, es_since=300),
    B("uint packSnorm2x16(vec2)", since=420, es_since=300),
    B("vec2 unpackSnorm2x16(uint)", since=420, es_since=300),
    B("uint packHalf2x16(vec2)", since=420, es_since=300),
    B("vec2 unpackHalf2x16(uint)", since=420, es_since=300),
    B("uint packUnorm4x8(vec4)", since=400, es_since=310),
    B("uint packSnorm4x8(vec4)", since=400, es_since=310),
    B("vec4 unpackUnorm4x8(uint)", since=400, es_since=310),
    B("vec4 unpackSnorm4x8(uint)", since=400, es_since=310),
    B("double packDouble2x32(uvec2)", since=400),
    B("uvec2 unpackDouble2x32(double)", since=400),
)

# -- §8.4 Geometric functions --------------------------------------------------
GEOMETRIC = (
    B("float length(genType)", es_since=100),
    B("float distance(genType, genType)", es_since=100),
    B("float dot(genType, genType)", es_since=100),
    B("vec3 cross(vec3, vec3)", es_since=100),
    B("genType normalize(genType)", es_since=100),
    # GLSL 1.10 §8.4: "Available only when using a vertex shader."
    B("vec4 ftransform()", stages=VERTEX, deprecated_in=130, removed_in=140, constant=False),
    B("genType faceforward(genType, genType, genType)", es_since=100),
    B("genType reflect(genType, genType)", es_since=100),
    B("genType refract(genType, genType, float)", es_since=100),
    # GLSL 4.00 §8.5
    B("double length(genDType)", since=400),
    B("double distance(genDType, genDType)", since=400),
    B("double dot(genDType, genDType)", since=400),
    B("dvec3 cross(dvec3, dvec3)", since=400),
    B("genDType normalize(genDType)", since=400),
    B("genDType faceforward(genDType, genDType, genDType)", since=400),
    B("genDType reflect(genDType, genDType)", since=400),
    B("genDType refract(genDType, genDType, double)", since=400),
)

# -- §8.5 Matrix functions -----------------------------------------------------
MATRIX = (
    B("mat matrixCompMult(mat, mat)", es_since=100),
    # GLSL 1.20 §8.5
    B("matNS matrixCompMult(matNS, matNS)", since=120, es_since=300),
    B("mat2 outerProduct(vec2, vec2)", since=120, es_since=300),
    B("mat3 outerProduct(vec3, vec3)", since=120, es_since=300),
    B("mat4 outerProduct(vec4, vec4)", since=120, es_since=300),
    B("mat2x3 outerProduct(vec3, vec2)", since=120, es_since=300),
    B("mat3x2 outerProduct(vec2, vec3)", since=120, es_since=300),
    B("mat2x4 outerProduct(vec4, vec2)", since=120, es_since=300),
    B("mat4x2 outerProduct(vec2, vec4)", since=120, es_since=300),
    B("mat3x4 outerProduct(vec4, vec3)", since=120, es_since=300),
    B("mat4x3 outerProduct(vec3, vec4)", since=120, es_since=300),
    B("mat2 transpose(mat2)", since=120, es_since=300),
    B("mat3 transpose(mat3)", since=120, es_since=300),
    B("mat4 transpose(mat4)", since=120, es_since=300),
    B("mat2x3 transpose(mat3x2)", since=120, es_since=300),
    B("mat3x2 transpose(mat2x3)", since=120, es_since=300),
    B("mat2x4 transpose(mat4x2)", since=120, es_since=300),
    B("mat4x2 transpose(mat2x4)", since=120, es_since=300),
    B("mat3x4 transpose(mat4x3)", since=120, es_since=300),
    B("mat4x3 transpose(mat3x4)", since=120, es_since=300),
    # GLSL 1.50 §8.5 determinant; GLSL 1.40 §8.5 inverse
    B("float determinant(mat2)", since=150, es_since=300),
    B("float determinant(mat3)", since=150, es_since=300),
    B("float determinant(mat4)", since=150, es_since=300),
    B("mat inverse(mat)", since=140, es_since=300),
    # GLSL 4.00 §8.6: double matrices
    B("dmat matrixCompMult(dmat, dmat)", since=400),
    B("dmatNS matrixCompMult(dmatNS, dmatNS)", since=400),
    B("dmat2 outerProduct(dvec2, dvec2)", since=400),
    B("dmat3 outerProduct(dvec3, dvec3)", since=400),
    B("dmat4 outerProduct(dvec4, dvec4)", since=400),
    B("dmat2 transpose(dmat2)", since=400),
    B("dmat3 transpose(dmat3)", since=400),
    B("dmat4 transpose(dmat4)", since=400),
    B("double determinant(dmat2)", since=400),
    B("double determinant(dmat3)", since=400),
    B("double determinant(dmat4)", since=400),
    B("dmat inverse(dmat)", since=400),
)

# -- §8.6 Vector relational functions ------------------------------------------
RELATIONAL = (
    B("bvec lessThan(vec, vec)", es_since=100),
    B("bvec lessThan(ivec, ivec)", es_since=100),
    B("bvec lessThanEqual(vec, vec)", es_since=100),
    B("bvec lessThanEqual(ivec, ivec)", es_since=100),
    B("bvec greaterThan(vec, vec)", es_since=100),
    B("bvec greaterThan(ivec, ivec)", es_since=100),
    B("bvec greaterThanEqual(vec, vec)", es_since=100),
    B("bvec greaterThanEqual(ivec, ivec)", es_since=100),
    B("bvec equal(vec, vec)", es_since=100),
    B("bvec equal(ivec, ivec)", es_since=100),
    B("bvec equal(bvec, bvec)", es_since=100),
    B("bvec notEqual(vec, vec)", es_since=100),
    B("bvec notEqual(ivec, ivec)", es_since=100),
    B("bvec notEqual(bvec, bvec)", es_since=100),
    B("bool any(bvec)", es_since=100),
    B("bool all(bvec)", es_since=100),
    B("bvec not(bvec)", es_since=100),
    # GLSL 1.30 §8.6: uvec forms
    B("bvec lessThan(uvec, uvec)", since=130, es_since=300),
    B("bvec lessThanEqual(uvec, uvec)", since=130, es_since=300),
    B("bvec greaterThan(uvec, uvec)", since=130, es_since=300),
    B("bvec greaterThanEqual(uvec, uvec)", since=130, es_since=300),
    B("bvec equal(uvec, uvec)", since=130, es_since=300),
    B("bvec notEqual(uvec, uvec)", since=130, es_since=300),
    # GLSL 4.00 §8.7: dvec forms
    B("bvec lessThan(dvec, dvec)", since=400),
    B("bvec lessThanEqual(dvec, dvec)", since=400),
    B("bvec greaterThan(dvec, dvec)", since=400),
    B("bvec greaterThanEqual(dvec, dvec)", since=400),
    B("bvec equal(dvec, dvec)", since=400),
    B("bvec notEqual(dvec, dvec)", since=400),
)

# -- GLSL 4.00 §8.8 Integer functions --------------------------------------------
INTEGER = (
    B("genUType uaddCarry(genUType, genUType, out genUType)", since=400, es_since=310, constant=False),
    B("genUType usubBorrow(genUType, genUType, out genUType)", since=400, es_since=310, constant=False),
    B("void umulExtended(genUType, genUType, out genUType, out genUType)", since=400, es_since=310,
      constant=False),
    B("void imulExtended(genIType, genIType, out genIType, out genIType)", since=400, es_since=310,
      constant=False),
    B("genIType bitfieldExtract(genIType, int, int)", since=400, es_since=310),
    B("genUType bitfieldExtract(genUType, int, int)", since=400, es_since=310),
    B("genIType bitfieldInsert(genIType, genIType, int, int)", since=400, es_since=310),
    B("genUType bitfieldInsert(genUType, genUType, int, int)", since=400, es_since=310),
    B("genIType bitfieldReverse(genIType)", since=400, es_since=310),
    B("genUType bitfieldReverse(genUType)", since=400, es_since=310),
    B("genIType bitCount(genIType)", since=400, es_since=310),
    B("genIType bitCount(genUType)", since=400, es_since=310),
    B("genIType findLSB(genIType)", since=400, es_since=310),
    B("genIType findLSB(genUType)", since=400, es_since=310),
    B("genIType findMSB(genIType)", since=400, es_since=310),
    B("genIType findMSB(genUType)", since=400, es_since=310),
)

# -- §8.8 Fragment processing functions (GLSL 1.10; ES 1.00 by extension) ------
_D = dict(stages=FRAGMENT, constant=False)
DERIVATIVES = (
    B("genType dFdx(genType)", es_since=300, **_D),
    B("genType dFdy(genType)", es_since=300, **_D),
    B("genType fwidth(genType)", es_since=300, **_D),
    # ES 1.00 §8.8: "only available if the GL_OES_standard_derivatives
    # extension is enabled"
    B("genType dFdx(genType)", since=None, es_since=100, es_until=300,
      extension="GL_OES_standard_derivatives", **_D),
    B("genType dFdy(genType)", since=None, es_since=100, es_until=300,
      extension="GL_OES_standard_derivatives", **_D),
    B("genType fwidth(genType)", since=None, es_since=100, es_until=300,
      extension="GL_OES_standard_derivatives", **_D),
    # GLSL 4.50 §8.13.1
    B("genType dFdxFine(genType)", since=450, **_D),
    B("genType dFdyFine(genType)", since=450, **_D),
    B("genType dFdxCoarse(genType)", since=450, **_D),
    B("genType dFdyCoarse(genType)", since=450, **_D),
    B("genType fwidthFine(genType)", since=450, **_D),
    B("genType fwidthCoarse(genType)", since=450, **_D),
    # GLSL 4.00 §8.13.2 interpolation functions (ES 3.20)
    B("genType interpolateAtCentroid(genType)", since=400, es_since=320, **_D),
    B("genType interpolateAtSample(genType, int)", since=400, es_since=320, **_D),
    B("genType interpolateAtOffset(genType, vec2)", since=400, es_since=320, **_D),
)

# -- §8.9 Noise functions (deprecated in GLSL 4.40; none in ES) ----------------
NOISE = (
    B("float noise1(genType)", deprecated_in=440, constant=False),
    B("vec2 noise2(genType)", deprecated_in=440, constant=False),
    B("vec3 noise3(genType)", deprecated_in=440, constant=False),
    B("vec4 noise4(genType)", deprecated_in=440, constant=False),
)

# -- GLSL 1.50 §8.10 geometry shader functions; 4.00 streams ----------------------
GEOMETRY_FUNCTIONS = (
    B("void EmitVertex()", since=150, es_since=320, stages=GEOMETRY, constant=False),
    B("void EndPrimitive()", since=150, es_since=320, stages=GEOMETRY, constant=False),
    # GL_EXT_geometry_shader4 (GLSL 1.10/1.20): "void EmitVertex()" and
    # "void EndPrimitive()", "only available in geometry shaders".
    B("void EmitVertex()", since=110, until=150, stages=GEOMETRY, constant=False,
      extension="GL_EXT_geometry_shader4"),
    B("void EndPrimitive()", since=110, until=150, stages=GEOMETRY, constant=False,
      extension="GL_EXT_geometry_shader4"),
    B("void EmitStreamVertex(int)", since=400, stages=GEOMETRY, constant=False),
    B("void EndStreamPrimitive(int)", since=400, stages=GEOMETRY, constant=False),
)

# -- GLSL 4.00-4.30 barriers, 4.30 atomic memory functions -------------------------
_ATOMIC = dict(since=430, es_since=310, constant=False)
SYNC = (
    B("void barrier()", since=400, es_since=310, stages=TESS_CONTROL | COMPUTE, constant=False),
    B("void memoryBarrier()", since=420, es_since=310, constant=False),
    B("void memoryBarrierAtomicCounter()", since=430, es_since=310, constant=False),
    B("void memoryBarrierBuffer()", since=430, es_since=310, constant=False),
    B("void memoryBarrierImage()", since=430, es_since=310, constant=False),
    B("void memoryBarrierShared()", since=430, es_since=310, stages=COMPUTE, constant=False),
    B("void groupMemoryBarrier()", since=430, es_since=310, stages=COMPUTE, constant=False),
    B("uint atomicAdd(inout uint, uint)", **_ATOMIC),
    B("int atomicAdd(inout int, int)", **_ATOMIC),
    B("uint atomicMin(inout uint, uint)", **_ATOMIC),
    B("int atomicMin(inout int, int)", **_ATOMIC),
    B("uint atomicMax(inout uint, uint)", **_ATOMIC),
    B("int atomicMax(inout int, int)", **_ATOMIC),
    B("uint atomicAnd(inout uint, uint)", **_ATOMIC),
    B("int atomicAnd(inout int, int)", **_ATOMIC),
    B("uint atomicOr(inout uint, uint)", **_ATOMIC),
    B("int atomicOr(inout int, int)", **_ATOMIC),
    B("uint atomicXor(inout uint, uint)", **_ATOMIC),
    B("int atomicXor(inout int, int)", **_ATOMIC),
    B("uint atomicExchange(inout uint, uint)", **_ATOMIC),
    B("int atomicExchange(inout int, int)", **_ATOMIC),
    B("uint atomicCompSwap(inout uint, uint, uint)", **_ATOMIC),
    B("int atomicCompSwap(inout int, int, int)", **_ATOMIC),
)

ROWS = (ANGLE + EXPONENTIAL + COMMON + COMMON_DOUBLE + PACKING + GEOMETRIC + MATRIX
        + RELATIONAL + INTEGER + DERIVATIVES + NOISE + GEOMETRY_FUNCTIONS + SYNC)
