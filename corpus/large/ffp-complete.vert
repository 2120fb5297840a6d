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
#version 120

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
varying vec4 gl_TexCoord[TEXTURE_UNITS];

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
    vec3 n = gl_NormalMatrix * gl_Normal;
    if (normalizeMode == 1)
        n = n * gl_NormalScale;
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
        m.ambient = gl_Color;
    if (colorMaterialMode == CM_DIFFUSE || colorMaterialMode == CM_AMBIENT_AND_DIFFUSE)
        m.diffuse = gl_Color;
    if (colorMaterialMode == CM_SPECULAR)
        m.specular = gl_Color;
    if (colorMaterialMode == CM_EMISSION)
        m.emission = gl_Color;
    return m;
}

FaceMaterial frontMaterial()
{
    FaceMaterial m;
    m.emission = gl_FrontMaterial.emission;
    m.ambient = gl_FrontMaterial.ambient;
    m.diffuse = gl_FrontMaterial.diffuse;
    m.specular = gl_FrontMaterial.specular;
    m.shininess = gl_FrontMaterial.shininess;
    return applyColorMaterial(m, 0);
}

FaceMaterial backMaterial()
{
    FaceMaterial m;
    m.emission = gl_BackMaterial.emission;
    m.ambient = gl_BackMaterial.ambient;
    m.diffuse = gl_BackMaterial.diffuse;
    m.specular = gl_BackMaterial.specular;
    m.shininess = gl_BackMaterial.shininess;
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
    if (gl_LightSource[i].position.w == 0.0)
        return 1.0;
    float k = gl_LightSource[i].constantAttenuation
            + gl_LightSource[i].linearAttenuation * d
            + gl_LightSource[i].quadraticAttenuation * d * d;
    return 1.0 / max(k, 1e-6);
}

// The spotlight effect: zero outside the cone, the cosine raised to the
// spot exponent inside it, one for a light that is no spot.
float spotEffect(int i, vec3 lightToVertex)
{
    if (gl_LightSource[i].spotCutoff == 180.0)
        return 1.0;
    float cosAngle = dot(normalize(lightToVertex), normalize(gl_LightSource[i].spotDirection));
    if (cosAngle < gl_LightSource[i].spotCosCutoff)
        return 0.0;
    return pow(max(cosAngle, 0.0), gl_LightSource[i].spotExponent);
}

// The unit vector from the vertex towards light i and the distance to it
// (zero for a directional light).
vec3 directionToLight(int i, vec3 ecPosition, out float distanceToLight)
{
    vec4 lightPosition = gl_LightSource[i].position;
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
    if (localViewer == 0 && gl_LightSource[i].position.w == 0.0)
        return normalize(gl_LightSource[i].halfVector.xyz);
    return normalize(toLight + eye);
}

LightSums addLight(LightSums sums, int i, vec3 normal, vec3 eye, vec3 ecPosition, float shininess)
{
    float d;
    vec3 toLight = directionToLight(i, ecPosition, d);
    float attenuation = distanceAttenuation(i, d);
    if (gl_LightSource[i].position.w != 0.0)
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

    sums.ambient += attenuation * gl_LightSource[i].ambient;
    sums.diffuse += attenuation * nDotL * gl_LightSource[i].diffuse;
    sums.specular += attenuation * specularFactor * gl_LightSource[i].specular;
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
    vec4 color = m.emission + gl_LightModel.ambient * m.ambient;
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
    gl_FrontColor = gl_Color;
    gl_BackColor = gl_Color;
    gl_FrontSecondaryColor = gl_SecondaryColor;
    gl_BackSecondaryColor = gl_SecondaryColor;
}

void litColors(vec3 normal, vec3 eye, vec3 ecPosition)
{
    vec4 secondary;

    FaceMaterial front = frontMaterial();
    LightSums frontSums = lightVertex(normal, eye, ecPosition, front.shininess);
    gl_FrontColor = shadeFace(front, frontSums, secondary);
    gl_FrontSecondaryColor = secondary;

    if (twoSided != 0) {
        FaceMaterial back = backMaterial();
        LightSums backSums = lightVertex(-normal, eye, ecPosition, back.shininess);
        gl_BackColor = shadeFace(back, backSums, secondary);
        gl_BackSecondaryColor = secondary;
    } else {
        gl_BackColor = gl_FrontColor;
        gl_BackSecondaryColor = gl_FrontSecondaryColor;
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
        return dot(gl_ObjectPlaneS[unit], gl_Vertex);
    if (coordinate == 1)
        return dot(gl_ObjectPlaneT[unit], gl_Vertex);
    if (coordinate == 2)
        return dot(gl_ObjectPlaneR[unit], gl_Vertex);
    return dot(gl_ObjectPlaneQ[unit], gl_Vertex);
}

// Eye-linear planes are stored already multiplied by the inverse of the
// model-view matrix in force when they were specified.
float eyeLinear(int unit, int coordinate, vec4 eyePosition)
{
    if (coordinate == 0)
        return dot(gl_EyePlaneS[unit], eyePosition);
    if (coordinate == 1)
        return dot(gl_EyePlaneT[unit], eyePosition);
    if (coordinate == 2)
        return dot(gl_EyePlaneR[unit], eyePosition);
    return dot(gl_EyePlaneQ[unit], eyePosition);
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
        return gl_MultiTexCoord0;
    if (unit == 1)
        return gl_MultiTexCoord1;
    if (unit == 2)
        return gl_MultiTexCoord2;
    return gl_MultiTexCoord3;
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
    return gl_TextureMatrix[unit] * generated;
}

void generateTextureCoordinates(vec4 eyePosition, vec3 ecPosition, vec3 normal)
{
    for (int unit = 0; unit < TEXTURE_UNITS; ++unit) {
        if (textureUnitEnabled[unit] != 0)
            gl_TexCoord[unit] = textureCoordinate(unit, eyePosition, ecPosition, normal);
        else
            gl_TexCoord[unit] = vec4(0.0, 0.0, 0.0, 1.0);
    }
}

// ---------------------------------------------------------------------
// Fog, points, clipping
// ---------------------------------------------------------------------

float fogCoordinate(vec3 ecPosition)
{
    if (fogCoordinateSource == 1)
        return gl_FogCoord;
    return abs(ecPosition.z);
}

// Point size with distance attenuation (ARB_point_parameters): the size
// divided by the square root of a + b d + c d^2, clamped to the range.
float pointSize(vec3 ecPosition)
{
    float size = gl_Point.size;
    if (pointSizeAttenuation != 0) {
        float d = length(ecPosition);
        float k = gl_Point.distanceConstantAttenuation
                + gl_Point.distanceLinearAttenuation * d
                + gl_Point.distanceQuadraticAttenuation * d * d;
        size *= inversesqrt(max(k, 1e-6));
    }
    return clamp(size, gl_Point.sizeMin, gl_Point.sizeMax);
}

void main()
{
    vec4 eyePosition = gl_ModelViewMatrix * gl_Vertex;
    vec3 ecPosition = eyePosition3(eyePosition);
    vec3 normal = transformedNormal();
    vec3 unitNormal = normalize(normal);

    if (lightingEnabled != 0)
        litColors(unitNormal, viewerDirection(ecPosition), ecPosition);
    else
        unlitColors();

    generateTextureCoordinates(eyePosition, ecPosition, unitNormal);

    gl_FogFragCoord = fogCoordinate(ecPosition);
    gl_PointSize = pointSize(ecPosition);
    gl_ClipVertex = eyePosition;
    gl_Position = ftransform();
}
