// Complete fixed-function vertex pipeline, written as one shader.
//
// What a driver or an engine's "fixed-function replacement" does when the
// application still drives everything through glLight, glMaterial,
// glTexGen and glFog: the whole of the OpenGL 2.1 vertex stage, switched by
// uniforms the engine mirrors from its state tracker.
//
//   * eight gl_LightSource lights, each directional, point or spot, with
//     constant/linear/quadratic attenuation, spot cutoff and exponent;
//   * the front and the back material (gl_FrontMaterial, gl_BackMaterial)
//     and two-sided lighting, the back face lit with the flipped normal;
//   * glColorMaterial: the vertex colour standing in for one material term;
//   * GL_SEPARATE_SPECULAR_COLOR (the specular term into the secondary
//     colour), GL_LIGHT_MODEL_LOCAL_VIEWER;
//   * GL_NORMALIZE and GL_RESCALE_NORMAL;
//   * texture coordinate generation for four units, per coordinate (s, t,
//     r, q): object linear, eye linear, sphere map, reflection map and
//     normal map, followed by the unit's texture matrix;
//   * the fog coordinate (glFogCoord or the fragment depth), point size
//     with distance attenuation, and the clip vertex for user clip planes.
//
// Integer switches rather than booleans: the state tracker uploads them
// with glUniform1i / glUniform1iv from the same enum values it keeps.
#version 330 core
struct glx_LightSourceParameters
{
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 position;
    vec4 halfVector;
    vec3 spotDirection;
    float spotExponent;
    float spotCutoff;
    float spotCosCutoff;
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
};
uniform mat3 glx_NormalMatrix;
uniform float glx_NormalScale;
uniform vec4 glx_FrontMaterial_emission;
uniform vec4 glx_FrontMaterial_ambient;
uniform vec4 glx_FrontMaterial_diffuse;
uniform vec4 glx_FrontMaterial_specular;
uniform float glx_FrontMaterial_shininess;
uniform vec4 glx_BackMaterial_emission;
uniform vec4 glx_BackMaterial_ambient;
uniform vec4 glx_BackMaterial_diffuse;
uniform vec4 glx_BackMaterial_specular;
uniform float glx_BackMaterial_shininess;
uniform glx_LightSourceParameters glx_LightSource[8];
uniform vec4 glx_LightModel_ambient;
uniform vec4 glx_ObjectPlaneS[8];
uniform vec4 glx_ObjectPlaneT[8];
uniform vec4 glx_ObjectPlaneR[8];
uniform vec4 glx_ObjectPlaneQ[8];
uniform vec4 glx_EyePlaneS[8];
uniform vec4 glx_EyePlaneT[8];
uniform vec4 glx_EyePlaneR[8];
uniform vec4 glx_EyePlaneQ[8];
uniform mat4 glx_TextureMatrix[8];
uniform float glx_Point_size;
uniform float glx_Point_distanceConstantAttenuation;
uniform float glx_Point_distanceLinearAttenuation;
uniform float glx_Point_distanceQuadraticAttenuation;
uniform float glx_Point_sizeMin;
uniform float glx_Point_sizeMax;
uniform mat4 glx_ModelViewMatrix;
uniform vec4 glx_ClipPlane[8];
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 2) in vec3 glx_Normal;
layout(location = 3) in vec4 glx_Color;
layout(location = 4) in vec4 glx_SecondaryColor;
layout(location = 5) in float glx_FogCoord;
layout(location = 8) in vec4 glx_MultiTexCoord0;
layout(location = 9) in vec4 glx_MultiTexCoord1;
layout(location = 10) in vec4 glx_MultiTexCoord2;
layout(location = 11) in vec4 glx_MultiTexCoord3;
out vec4 glx_FrontColor;
out vec4 glx_BackColor;
out vec4 glx_FrontSecondaryColor;
out vec4 glx_BackSecondaryColor;
out vec4 glx_TexCoord[8];
out float glx_FogFragCoord;
vec4 glx_ClipVertex;

const int MAX_LIGHTS = 8;
const int TEXTURE_UNITS = 4;

// Light model and per-light switches.
uniform int lightingEnabled;
uniform int lightEnabled[MAX_LIGHTS];
uniform int twoSided;
uniform int localViewer;
uniform int separateSpecular;

// GL_NORMALIZE, GL_RESCALE_NORMAL.
uniform int normalizeMode;         // 0 none, 1 rescale, 2 normalize

// glColorMaterial(face, mode).
const int CM_NONE = 0;
const int CM_AMBIENT = 1;
const int CM_DIFFUSE = 2;
const int CM_AMBIENT_AND_DIFFUSE = 3;
const int CM_SPECULAR = 4;
const int CM_EMISSION = 5;
uniform int colorMaterialMode;
uniform int colorMaterialFace;     // 1 front, 2 back, 3 front and back

// glTexGen: one mode per coordinate and unit, packed s, t, r, q.
const int TG_OFF = 0;
const int TG_OBJECT_LINEAR = 1;
const int TG_EYE_LINEAR = 2;
const int TG_SPHERE_MAP = 3;
const int TG_REFLECTION_MAP = 4;
const int TG_NORMAL_MAP = 5;
uniform ivec4 texGenMode[TEXTURE_UNITS];
uniform int textureUnitEnabled[TEXTURE_UNITS];

// gl_TexCoord is indexed with the unit number, so it needs a size.


// Fog: which coordinate feeds it.
uniform int fogCoordinateSource;   // 0 fragment depth, 1 glFogCoord

// Point parameters.
uniform int pointSizeAttenuation;

// Working storage of one lighting pass.
struct LightSums
{
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
};

// The material of one face, once glColorMaterial has been applied.
struct FaceMaterial
{
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
};

// ---------------------------------------------------------------------
// Geometry helpers
// ---------------------------------------------------------------------

vec3 eyePosition3(vec4 eyePosition)
{
    return eyePosition.xyz / eyePosition.w;
}

vec3 transformedNormal()
{
    vec3 n = glx_NormalMatrix * glx_Normal;
    if (normalizeMode == 1)
        n = n * glx_NormalScale;
    else if (normalizeMode == 2)
        n = normalize(n);
    return n;
}

// The eye vector: towards the viewer, or the fixed (0, 0, 1) of an
// infinite viewer.
vec3 viewerDirection(vec3 ecPosition)
{
    if (localViewer != 0)
        return -normalize(ecPosition);
    return vec3(0.0, 0.0, 1.0);
}

// ---------------------------------------------------------------------
// Materials
// ---------------------------------------------------------------------

bool colorMaterialAppliesTo(int face)
{
    if (colorMaterialMode == CM_NONE)
        return false;
    if (face == 0)
        return colorMaterialFace == 1 || colorMaterialFace == 3;
    return colorMaterialFace == 2 || colorMaterialFace == 3;
}

FaceMaterial applyColorMaterial(FaceMaterial m, int face)
{
    if (!colorMaterialAppliesTo(face))
        return m;
    if (colorMaterialMode == CM_AMBIENT || colorMaterialMode == CM_AMBIENT_AND_DIFFUSE)
        m.ambient = glx_Color;
    if (colorMaterialMode == CM_DIFFUSE || colorMaterialMode == CM_AMBIENT_AND_DIFFUSE)
        m.diffuse = glx_Color;
    if (colorMaterialMode == CM_SPECULAR)
        m.specular = glx_Color;
    if (colorMaterialMode == CM_EMISSION)
        m.emission = glx_Color;
    return m;
}

FaceMaterial frontMaterial()
{
    FaceMaterial m;
    m.emission = glx_FrontMaterial_emission;
    m.ambient = glx_FrontMaterial_ambient;
    m.diffuse = glx_FrontMaterial_diffuse;
    m.specular = glx_FrontMaterial_specular;
    m.shininess = glx_FrontMaterial_shininess;
    return applyColorMaterial(m, 0);
}

FaceMaterial backMaterial()
{
    FaceMaterial m;
    m.emission = glx_BackMaterial_emission;
    m.ambient = glx_BackMaterial_ambient;
    m.diffuse = glx_BackMaterial_diffuse;
    m.specular = glx_BackMaterial_specular;
    m.shininess = glx_BackMaterial_shininess;
    return applyColorMaterial(m, 1);
}

// ---------------------------------------------------------------------
// Lights
// ---------------------------------------------------------------------

LightSums noLight()
{
    LightSums sums;
    sums.ambient = vec4(0.0);
    sums.diffuse = vec4(0.0);
    sums.specular = vec4(0.0);
    return sums;
}

// The distance attenuation of the OpenGL 2.1 specification, section
// 2.14.1: 1 / (k0 + k1 d + k2 d^2); directional lights are not attenuated.
float distanceAttenuation(int i, float d)
{
    if (glx_LightSource[i].position.w == 0.0)
        return 1.0;
    float k = glx_LightSource[i].constantAttenuation
            + glx_LightSource[i].linearAttenuation * d
            + glx_LightSource[i].quadraticAttenuation * d * d;
    return 1.0 / max(k, 1e-6);
}

// The spotlight effect: zero outside the cone, the cosine raised to the
// spot exponent inside it, one for a light that is no spot.
float spotEffect(int i, vec3 lightToVertex)
{
    if (glx_LightSource[i].spotCutoff == 180.0)
        return 1.0;
    float cosAngle = dot(normalize(lightToVertex), normalize(glx_LightSource[i].spotDirection));
    if (cosAngle < glx_LightSource[i].spotCosCutoff)
        return 0.0;
    return pow(max(cosAngle, 0.0), glx_LightSource[i].spotExponent);
}

// The unit vector from the vertex towards light i and the distance to it
// (zero for a directional light).
vec3 directionToLight(int i, vec3 ecPosition, out float distanceToLight)
{
    vec4 lightPosition = glx_LightSource[i].position;
    if (lightPosition.w == 0.0) {
        distanceToLight = 0.0;
        return normalize(lightPosition.xyz);
    }
    vec3 toLight = lightPosition.xyz / lightPosition.w - ecPosition;
    distanceToLight = length(toLight);
    return normalize(toLight);
}

// The half-way vector of the Blinn model; for an infinite viewer and a
// directional light the fixed-function pipeline provides it precomputed.
vec3 halfwayVector(int i, vec3 toLight, vec3 eye)
{
    if (localViewer == 0 && glx_LightSource[i].position.w == 0.0)
        return normalize(glx_LightSource[i].halfVector.xyz);
    return normalize(toLight + eye);
}

LightSums addLight(LightSums sums, int i, vec3 normal, vec3 eye, vec3 ecPosition, float shininess)
{
    float d;
    vec3 toLight = directionToLight(i, ecPosition, d);
    float attenuation = distanceAttenuation(i, d);
    if (glx_LightSource[i].position.w != 0.0)
        attenuation *= spotEffect(i, -toLight);
    if (attenuation <= 0.0)
        return sums;

    float nDotL = max(dot(normal, toLight), 0.0);
    float specularFactor = 0.0;
    if (nDotL > 0.0) {
        vec3 h = halfwayVector(i, toLight, eye);
        float nDotH = max(dot(normal, h), 0.0);
        specularFactor = shininess > 0.0 ? pow(nDotH, shininess) : 1.0;
    }

    sums.ambient += attenuation * glx_LightSource[i].ambient;
    sums.diffuse += attenuation * nDotL * glx_LightSource[i].diffuse;
    sums.specular += attenuation * specularFactor * glx_LightSource[i].specular;
    return sums;
}

LightSums lightVertex(vec3 normal, vec3 eye, vec3 ecPosition, float shininess)
{
    LightSums sums = noLight();
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (lightEnabled[i] != 0)
            sums = addLight(sums, i, normal, eye, ecPosition, shininess);
    }
    return sums;
}

// The colour of one face (equation 2.1 of the specification): emission,
// the scene ambient, then every light's ambient, diffuse and specular
// terms against the face's material.  With separate specular the specular
// sum goes into the secondary colour instead.
vec4 shadeFace(FaceMaterial m, LightSums sums, out vec4 secondary)
{
    vec4 color = m.emission + glx_LightModel_ambient * m.ambient;
    color += sums.ambient * m.ambient;
    color += sums.diffuse * m.diffuse;
    vec4 specular = sums.specular * m.specular;
    if (separateSpecular != 0) {
        secondary = vec4(specular.rgb, 0.0);
    } else {
        color += specular;
        secondary = vec4(0.0);
    }
    color.a = m.diffuse.a;
    return clamp(color, 0.0, 1.0);
}

// Without lighting the colours pass through.
void unlitColors()
{
    glx_FrontColor = glx_Color;
    glx_BackColor = glx_Color;
    glx_FrontSecondaryColor = glx_SecondaryColor;
    glx_BackSecondaryColor = glx_SecondaryColor;
}

void litColors(vec3 normal, vec3 eye, vec3 ecPosition)
{
    vec4 secondary;

    FaceMaterial front = frontMaterial();
    LightSums frontSums = lightVertex(normal, eye, ecPosition, front.shininess);
    glx_FrontColor = shadeFace(front, frontSums, secondary);
    glx_FrontSecondaryColor = secondary;

    if (twoSided != 0) {
        FaceMaterial back = backMaterial();
        LightSums backSums = lightVertex(-normal, eye, ecPosition, back.shininess);
        glx_BackColor = shadeFace(back, backSums, secondary);
        glx_BackSecondaryColor = secondary;
    } else {
        glx_BackColor = glx_FrontColor;
        glx_BackSecondaryColor = glx_FrontSecondaryColor;
    }
}

// ---------------------------------------------------------------------
// Texture coordinate generation
// ---------------------------------------------------------------------

// The reflection of the eye-to-vertex direction about the normal, both in
// eye coordinates (section 2.11.4).
vec3 reflectionVector(vec3 ecPosition, vec3 normal)
{
    vec3 u = normalize(ecPosition);
    return reflect(u, normal);
}

// Sphere-map coordinates: the reflection vector projected onto the unit
// sphere's front face.
vec2 sphereMap(vec3 ecPosition, vec3 normal)
{
    vec3 r = reflectionVector(ecPosition, normal);
    r.z += 1.0;
    float m = 2.0 * sqrt(max(dot(r, r), 1e-8));
    return r.xy / m + 0.5;
}

float objectLinear(int unit, int coordinate)
{
    if (coordinate == 0)
        return dot(glx_ObjectPlaneS[unit], glx_Vertex);
    if (coordinate == 1)
        return dot(glx_ObjectPlaneT[unit], glx_Vertex);
    if (coordinate == 2)
        return dot(glx_ObjectPlaneR[unit], glx_Vertex);
    return dot(glx_ObjectPlaneQ[unit], glx_Vertex);
}

// Eye-linear planes are stored already multiplied by the inverse of the
// model-view matrix in force when they were specified.
float eyeLinear(int unit, int coordinate, vec4 eyePosition)
{
    if (coordinate == 0)
        return dot(glx_EyePlaneS[unit], eyePosition);
    if (coordinate == 1)
        return dot(glx_EyePlaneT[unit], eyePosition);
    if (coordinate == 2)
        return dot(glx_EyePlaneR[unit], eyePosition);
    return dot(glx_EyePlaneQ[unit], eyePosition);
}

float generatedCoordinate(int mode, int unit, int coordinate, float original,
                          vec4 eyePosition, vec3 ecPosition, vec3 normal)
{
    if (mode == TG_OBJECT_LINEAR)
        return objectLinear(unit, coordinate);
    if (mode == TG_EYE_LINEAR)
        return eyeLinear(unit, coordinate, eyePosition);
    if (mode == TG_SPHERE_MAP) {
        vec2 st = sphereMap(ecPosition, normal);
        return coordinate == 0 ? st.s : (coordinate == 1 ? st.t : original);
    }
    if (mode == TG_REFLECTION_MAP) {
        vec3 r = reflectionVector(ecPosition, normal);
        return coordinate == 0 ? r.x : (coordinate == 1 ? r.y : (coordinate == 2 ? r.z : original));
    }
    if (mode == TG_NORMAL_MAP)
        return coordinate == 0 ? normal.x : (coordinate == 1 ? normal.y : (coordinate == 2 ? normal.z : original));
    return original;
}

vec4 multiTexCoord(int unit)
{
    if (unit == 0)
        return glx_MultiTexCoord0;
    if (unit == 1)
        return glx_MultiTexCoord1;
    if (unit == 2)
        return glx_MultiTexCoord2;
    return glx_MultiTexCoord3;
}

vec4 textureCoordinate(int unit, vec4 eyePosition, vec3 ecPosition, vec3 normal)
{
    vec4 original = multiTexCoord(unit);
    ivec4 modes = texGenMode[unit];
    vec4 generated;
    generated.s = generatedCoordinate(modes.x, unit, 0, original.s, eyePosition, ecPosition, normal);
    generated.t = generatedCoordinate(modes.y, unit, 1, original.t, eyePosition, ecPosition, normal);
    generated.p = generatedCoordinate(modes.z, unit, 2, original.p, eyePosition, ecPosition, normal);
    generated.q = generatedCoordinate(modes.w, unit, 3, original.q, eyePosition, ecPosition, normal);
    return glx_TextureMatrix[unit] * generated;
}

void generateTextureCoordinates(vec4 eyePosition, vec3 ecPosition, vec3 normal)
{
    for (int unit = 0; unit < TEXTURE_UNITS; ++unit) {
        if (textureUnitEnabled[unit] != 0)
            glx_TexCoord[unit] = textureCoordinate(unit, eyePosition, ecPosition, normal);
        else
            glx_TexCoord[unit] = vec4(0.0, 0.0, 0.0, 1.0);
    }
}

// ---------------------------------------------------------------------
// Fog, points, clipping
// ---------------------------------------------------------------------

float fogCoordinate(vec3 ecPosition)
{
    if (fogCoordinateSource == 1)
        return glx_FogCoord;
    return abs(ecPosition.z);
}

// Point size with distance attenuation (ARB_point_parameters): the size
// divided by the square root of a + b d + c d^2, clamped to the range.
float pointSize(vec3 ecPosition)
{
    float size = glx_Point_size;
    if (pointSizeAttenuation != 0) {
        float d = length(ecPosition);
        float k = glx_Point_distanceConstantAttenuation
                + glx_Point_distanceLinearAttenuation * d
                + glx_Point_distanceQuadraticAttenuation * d * d;
        size *= inversesqrt(max(k, 1e-6));
    }
    return clamp(size, glx_Point_sizeMin, glx_Point_sizeMax);
}

void glx_main()
{
    vec4 eyePosition = glx_ModelViewMatrix * glx_Vertex;
    vec3 ecPosition = eyePosition3(eyePosition);
    vec3 normal = transformedNormal();
    vec3 unitNormal = normalize(normal);

    if (lightingEnabled != 0)
        litColors(unitNormal, viewerDirection(ecPosition), ecPosition);
    else
        unlitColors();

    generateTextureCoordinates(eyePosition, ecPosition, unitNormal);

    glx_FogFragCoord = fogCoordinate(ecPosition);
    gl_PointSize = pointSize(ecPosition);
    glx_ClipVertex = eyePosition;
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}

void main()
{
    glx_main();
    gl_ClipDistance[0] = dot(glx_ClipPlane[0], glx_ClipVertex);
    gl_ClipDistance[1] = dot(glx_ClipPlane[1], glx_ClipVertex);
    gl_ClipDistance[2] = dot(glx_ClipPlane[2], glx_ClipVertex);
    gl_ClipDistance[3] = dot(glx_ClipPlane[3], glx_ClipVertex);
    gl_ClipDistance[4] = dot(glx_ClipPlane[4], glx_ClipVertex);
    gl_ClipDistance[5] = dot(glx_ClipPlane[5], glx_ClipVertex);
    gl_ClipDistance[6] = dot(glx_ClipPlane[6], glx_ClipVertex);
    gl_ClipDistance[7] = dot(glx_ClipPlane[7], glx_ClipVertex);
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
    glx_BackColor = clamp(glx_BackColor, 0.0, 1.0);
    glx_FrontSecondaryColor = clamp(glx_FrontSecondaryColor, 0.0, 1.0);
    glx_BackSecondaryColor = clamp(glx_BackSecondaryColor, 0.0, 1.0);
}
