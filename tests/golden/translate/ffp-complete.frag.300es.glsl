#version 300 es
// Complete fixed-function fragment pipeline, written as one shader.
//
// The per-fragment half of the fixed-function replacement: four texture
// units, each a 2D, projective 2D or cube map target, with the texture
// environment of OpenGL 2.1 (GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND,
// GL_ADD and GL_COMBINE with its RGB and alpha functions, sources and
// operands), the colour sum of separate specular, the alpha test and the
// three fog equations.  The primary and secondary colours arrive through
// gl_Color and gl_SecondaryColor, already chosen for the facing of the
// primitive by two-sided lighting.

precision highp float;
precision highp int;
uniform highp vec4 glx_TextureEnvColor[2];
uniform highp float glx_Fog_end;
uniform highp float glx_Fog_scale;
uniform highp float glx_Fog_density;
uniform highp vec4 glx_Fog_color;
in vec4 glx_ClipDistance[2];
in vec4 glx_FrontColor;
in vec4 glx_BackColor;
in vec4 glx_FrontSecondaryColor;
in vec4 glx_BackSecondaryColor;
in vec4 glx_TexCoord[8];
in float glx_FogFragCoord;
layout(location = 0) out highp vec4 glx_FragColor;

const int TEXTURE_UNITS = 4;

// Texture targets.
const int TARGET_2D = 0;
const int TARGET_2D_PROJECTIVE = 1;
const int TARGET_CUBE = 2;

// glTexEnv(GL_TEXTURE_ENV_MODE).
const int ENV_REPLACE = 0;
const int ENV_MODULATE = 1;
const int ENV_DECAL = 2;
const int ENV_BLEND = 3;
const int ENV_ADD = 4;
const int ENV_COMBINE = 5;

// GL_COMBINE_RGB / GL_COMBINE_ALPHA.
const int COMBINE_REPLACE = 0;
const int COMBINE_MODULATE = 1;
const int COMBINE_ADD = 2;
const int COMBINE_ADD_SIGNED = 3;
const int COMBINE_INTERPOLATE = 4;
const int COMBINE_SUBTRACT = 5;
const int COMBINE_DOT3_RGB = 6;
const int COMBINE_DOT3_RGBA = 7;

// GL_SRCn_RGB / GL_SRCn_ALPHA.
const int SOURCE_TEXTURE = 0;
const int SOURCE_CONSTANT = 1;
const int SOURCE_PRIMARY_COLOR = 2;
const int SOURCE_PREVIOUS = 3;
const int SOURCE_TEXTURE0 = 4;   // GL_TEXTURE0 + n (ARB_texture_env_crossbar)

// GL_OPERANDn_RGB / GL_OPERANDn_ALPHA.
const int OPERAND_SRC_COLOR = 0;
const int OPERAND_ONE_MINUS_SRC_COLOR = 1;
const int OPERAND_SRC_ALPHA = 2;
const int OPERAND_ONE_MINUS_SRC_ALPHA = 3;

// glAlphaFunc.
const int ALPHA_NEVER = 0;
const int ALPHA_LESS = 1;
const int ALPHA_EQUAL = 2;
const int ALPHA_LEQUAL = 3;
const int ALPHA_GREATER = 4;
const int ALPHA_NOTEQUAL = 5;
const int ALPHA_GEQUAL = 6;
const int ALPHA_ALWAYS = 7;

// glFog(GL_FOG_MODE).
const int FOG_OFF = 0;
const int FOG_LINEAR = 1;
const int FOG_EXP = 2;
const int FOG_EXP2 = 3;

// gl_TexCoord is indexed with the unit number, so it needs a size.


uniform sampler2D unit0Map;
uniform sampler2D unit1Map;
uniform sampler2D unit2Map;
uniform samplerCube unit3Cube;
uniform sampler2D unit3Map;

uniform int textureUnitEnabled[TEXTURE_UNITS];
uniform int textureTarget[TEXTURE_UNITS];
uniform int envMode[TEXTURE_UNITS];

// GL_COMBINE state of each unit: the functions, three sources and three
// operands for RGB and for alpha, and the scales.
uniform int combineRgb[TEXTURE_UNITS];
uniform int combineAlpha[TEXTURE_UNITS];
uniform ivec3 sourceRgb[TEXTURE_UNITS];
uniform ivec3 sourceAlpha[TEXTURE_UNITS];
uniform ivec3 operandRgb[TEXTURE_UNITS];
uniform ivec3 operandAlpha[TEXTURE_UNITS];
uniform vec2 combineScale[TEXTURE_UNITS];   // GL_RGB_SCALE, GL_ALPHA_SCALE

uniform int colorSum;                        // GL_COLOR_SUM or separate specular
uniform int alphaFunc;
uniform float alphaRef;
uniform int fogMode;

// ---------------------------------------------------------------------
// Texture fetches
// ---------------------------------------------------------------------

vec4 sample2D(int unit, vec2 coordinate)
{
    if (unit == 0)
        return texture(unit0Map, coordinate);
    if (unit == 1)
        return texture(unit1Map, coordinate);
    if (unit == 2)
        return texture(unit2Map, coordinate);
    return texture(unit3Map, coordinate);
}

vec4 sampleProjective(int unit, vec4 coordinate)
{
    if (unit == 0)
        return textureProj(unit0Map, coordinate);
    if (unit == 1)
        return textureProj(unit1Map, coordinate);
    if (unit == 2)
        return textureProj(unit2Map, coordinate);
    return textureProj(unit3Map, coordinate);
}

// The texel of one unit: only the last unit can be a cube map (the
// engine's environment map); its cube sampler is set to a texture image
// unit of its own, as two sampler types may not share one.
vec4 fetchTexel(int unit)
{
    vec4 coordinate = glx_TexCoord[unit];
    int target = textureTarget[unit];
    if (target == TARGET_CUBE && unit == 3)
        return texture(unit3Cube, coordinate.stp);
    if (target == TARGET_2D_PROJECTIVE)
        return sampleProjective(unit, coordinate);
    return sample2D(unit, coordinate.st);
}

// ---------------------------------------------------------------------
// The classic environment modes (table 3.22 of the specification)
// ---------------------------------------------------------------------

vec4 replaceMode(vec4 previous, vec4 texel)
{
    return texel;
}

vec4 modulateMode(vec4 previous, vec4 texel)
{
    return previous * texel;
}

vec4 decalMode(vec4 previous, vec4 texel)
{
    return vec4(mix(previous.rgb, texel.rgb, texel.a), previous.a);
}

vec4 blendMode(vec4 previous, vec4 texel, vec4 constant)
{
    return vec4(mix(previous.rgb, constant.rgb, texel.rgb), previous.a * texel.a);
}

vec4 addMode(vec4 previous, vec4 texel)
{
    return vec4(clamp(previous.rgb + texel.rgb, 0.0, 1.0), previous.a * texel.a);
}

// ---------------------------------------------------------------------
// GL_COMBINE (tables 3.23 to 3.25)
// ---------------------------------------------------------------------

struct CombineInputs
{
    vec4 texel;
    vec4 constant;
    vec4 primary;
    vec4 previous;
};

vec4 crossbarTexel(int unit)
{
    if (textureUnitEnabled[unit] == 0)
        return vec4(1.0);
    return fetchTexel(unit);
}

vec4 combineSource(int source, CombineInputs inputs)
{
    if (source == SOURCE_TEXTURE)
        return inputs.texel;
    if (source == SOURCE_CONSTANT)
        return inputs.constant;
    if (source == SOURCE_PRIMARY_COLOR)
        return inputs.primary;
    if (source == SOURCE_PREVIOUS)
        return inputs.previous;
    int unit = source - SOURCE_TEXTURE0;
    if (unit >= 0 && unit < TEXTURE_UNITS)
        return crossbarTexel(unit);
    return inputs.previous;
}

vec3 rgbOperand(int operand, vec4 value)
{
    if (operand == OPERAND_ONE_MINUS_SRC_COLOR)
        return 1.0 - value.rgb;
    if (operand == OPERAND_SRC_ALPHA)
        return vec3(value.a);
    if (operand == OPERAND_ONE_MINUS_SRC_ALPHA)
        return vec3(1.0 - value.a);
    return value.rgb;
}

float alphaOperand(int operand, vec4 value)
{
    if (operand == OPERAND_ONE_MINUS_SRC_ALPHA)
        return 1.0 - value.a;
    return value.a;
}

// DOT3: the two arguments read as signed vectors in [-1, 1].
float dot3(vec3 a, vec3 b)
{
    vec3 sa = a - 0.5;
    vec3 sb = b - 0.5;
    return 4.0 * (sa.r * sb.r + sa.g * sb.g + sa.b * sb.b);
}

vec3 combineRgbFunction(int function, vec3 a0, vec3 a1, vec3 a2)
{
    if (function == COMBINE_REPLACE)
        return a0;
    if (function == COMBINE_MODULATE)
        return a0 * a1;
    if (function == COMBINE_ADD)
        return a0 + a1;
    if (function == COMBINE_ADD_SIGNED)
        return a0 + a1 - 0.5;
    if (function == COMBINE_INTERPOLATE)
        return a0 * a2 + a1 * (1.0 - a2);
    if (function == COMBINE_SUBTRACT)
        return a0 - a1;
    return vec3(dot3(a0, a1));
}

float combineAlphaFunction(int function, float a0, float a1, float a2)
{
    if (function == COMBINE_REPLACE)
        return a0;
    if (function == COMBINE_MODULATE)
        return a0 * a1;
    if (function == COMBINE_ADD)
        return a0 + a1;
    if (function == COMBINE_ADD_SIGNED)
        return a0 + a1 - 0.5;
    if (function == COMBINE_INTERPOLATE)
        return a0 * a2 + a1 * (1.0 - a2);
    if (function == COMBINE_SUBTRACT)
        return a0 - a1;
    return a0;
}

vec4 combineMode(int unit, CombineInputs inputs)
{
    ivec3 srcRgb = sourceRgb[unit];
    ivec3 opRgb = operandRgb[unit];
    vec3 rgb0 = rgbOperand(opRgb.x, combineSource(srcRgb.x, inputs));
    vec3 rgb1 = rgbOperand(opRgb.y, combineSource(srcRgb.y, inputs));
    vec3 rgb2 = rgbOperand(opRgb.z, combineSource(srcRgb.z, inputs));

    ivec3 srcAlpha = sourceAlpha[unit];
    ivec3 opAlpha = operandAlpha[unit];
    float alpha0 = alphaOperand(opAlpha.x, combineSource(srcAlpha.x, inputs));
    float alpha1 = alphaOperand(opAlpha.y, combineSource(srcAlpha.y, inputs));
    float alpha2 = alphaOperand(opAlpha.z, combineSource(srcAlpha.z, inputs));

    int rgbFunction = combineRgb[unit];
    vec3 rgb = combineRgbFunction(rgbFunction, rgb0, rgb1, rgb2);
    float alpha = combineAlphaFunction(combineAlpha[unit], alpha0, alpha1, alpha2);
    // DOT3_RGBA writes the dot product into alpha too and ignores the
    // alpha function.
    if (rgbFunction == COMBINE_DOT3_RGBA)
        alpha = rgb.r;

    vec2 scale = combineScale[unit];
    return clamp(vec4(rgb * scale.x, alpha * scale.y), 0.0, 1.0);
}

vec4 textureEnvironment(int unit, vec4 previous, vec4 primary)
{
    vec4 texel = fetchTexel(unit);
    vec4 constant = glx_TextureEnvColor[unit];
    int mode = envMode[unit];
    if (mode == ENV_REPLACE)
        return replaceMode(previous, texel);
    if (mode == ENV_MODULATE)
        return modulateMode(previous, texel);
    if (mode == ENV_DECAL)
        return decalMode(previous, texel);
    if (mode == ENV_BLEND)
        return blendMode(previous, texel, constant);
    if (mode == ENV_ADD)
        return addMode(previous, texel);
    CombineInputs inputs;
    inputs.texel = texel;
    inputs.constant = constant;
    inputs.primary = primary;
    inputs.previous = previous;
    return combineMode(unit, inputs);
}

vec4 applyTextureUnits(vec4 primary)
{
    vec4 color = primary;
    for (int unit = 0; unit < TEXTURE_UNITS; ++unit) {
        if (textureUnitEnabled[unit] != 0)
            color = textureEnvironment(unit, color, primary);
    }
    return color;
}

// ---------------------------------------------------------------------
// Colour sum, alpha test, fog
// ---------------------------------------------------------------------

vec4 addSecondaryColor(vec4 color)
{
    if (colorSum == 0)
        return color;
    return vec4(min(color.rgb + (gl_FrontFacing ? glx_FrontSecondaryColor : glx_BackSecondaryColor).rgb, 1.0), color.a);
}

bool alphaTestPasses(float alpha)
{
    if (alphaFunc == ALPHA_NEVER)
        return false;
    if (alphaFunc == ALPHA_LESS)
        return alpha < alphaRef;
    if (alphaFunc == ALPHA_EQUAL)
        return alpha == alphaRef;
    if (alphaFunc == ALPHA_LEQUAL)
        return alpha <= alphaRef;
    if (alphaFunc == ALPHA_GREATER)
        return alpha > alphaRef;
    if (alphaFunc == ALPHA_NOTEQUAL)
        return alpha != alphaRef;
    if (alphaFunc == ALPHA_GEQUAL)
        return alpha >= alphaRef;
    return true;
}

// The fog blend factor f of section 3.10: the fraction of the fragment's
// own colour that remains.
float fogFactor(float z)
{
    if (fogMode == FOG_LINEAR)
        return (glx_Fog_end - z) * glx_Fog_scale;
    if (fogMode == FOG_EXP)
        return exp(-glx_Fog_density * z);
    if (fogMode == FOG_EXP2) {
        float dz = glx_Fog_density * z;
        return exp(-dz * dz);
    }
    return 1.0;
}

vec4 applyFog(vec4 color)
{
    if (fogMode == FOG_OFF)
        return color;
    float f = clamp(fogFactor(abs(glx_FogFragCoord)), 0.0, 1.0);
    return vec4(mix(glx_Fog_color.rgb, color.rgb, f), color.a);
}

void main()
{
    if (any(lessThan(glx_ClipDistance[0], vec4(0.0))) || any(lessThan(glx_ClipDistance[1], vec4(0.0)))) discard;
    vec4 color = applyTextureUnits((gl_FrontFacing ? glx_FrontColor : glx_BackColor));
    color = addSecondaryColor(color);
    if (!alphaTestPasses(color.a))
        discard;
    glx_FragColor = applyFog(color);
}
