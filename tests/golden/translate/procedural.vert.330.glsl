// Procedural materials, vertex stage.
//
// The solid-texturing set-up of a course's procedural-shading assignment,
// grown into a small material library: the fragment stage evaluates its
// noise functions on the object-space position (so the pattern sticks to
// the object as it moves), lights per fragment in eye space with the
// fixed-function light sources, and bumps the normal with the gradient of
// the same noise.  This stage provides the three coordinate frames and a
// cheap value-noise displacement along the normal for the rough materials.
#version 330 core
uniform mat4 glx_ModelViewMatrix;
uniform mat3 glx_NormalMatrix;
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 2) in vec3 glx_Normal;
layout(location = 3) in vec4 glx_Color;
layout(location = 8) in vec4 glx_MultiTexCoord0;
out vec4 glx_FrontColor;
out vec4 glx_TexCoord[1];

uniform float patternScale;
uniform vec3 patternOffset;
uniform float displacement;         // metres of noise displacement along the normal
uniform float displacementFrequency;

out vec3 objectPosition;        // scaled, for the solid textures
out vec3 objectNormal;
out vec3 eyePosition;
out vec3 eyeNormal;
out float distanceToEye;

// A small hash and value noise, enough for a vertex displacement; the
// fragment stage has the full library.
float hash13(vec3 p)
{
    p = fract(p * vec3(0.1137, 0.1279, 0.0931));
    p += dot(p, p.yzx + 19.19);
    return fract((p.x + p.z) * p.y);
}

float fade(float t)
{
    return t * t * (3.0 - 2.0 * t);
}

float valueNoise(vec3 p)
{
    vec3 cell = floor(p);
    vec3 f = fract(p);
    vec3 u = vec3(fade(f.x), fade(f.y), fade(f.z));

    float n000 = hash13(cell);
    float n100 = hash13(cell + vec3(1.0, 0.0, 0.0));
    float n010 = hash13(cell + vec3(0.0, 1.0, 0.0));
    float n110 = hash13(cell + vec3(1.0, 1.0, 0.0));
    float n001 = hash13(cell + vec3(0.0, 0.0, 1.0));
    float n101 = hash13(cell + vec3(1.0, 0.0, 1.0));
    float n011 = hash13(cell + vec3(0.0, 1.0, 1.0));
    float n111 = hash13(cell + vec3(1.0, 1.0, 1.0));

    float x00 = mix(n000, n100, u.x);
    float x10 = mix(n010, n110, u.x);
    float x01 = mix(n001, n101, u.x);
    float x11 = mix(n011, n111, u.x);
    return mix(mix(x00, x10, u.y), mix(x01, x11, u.y), u.z);
}

float displacementNoise(vec3 p)
{
    float sum = 0.0;
    float amplitude = 0.5;
    for (int i = 0; i < 3; ++i) {
        sum += amplitude * (valueNoise(p) * 2.0 - 1.0);
        p *= 2.03;
        amplitude *= 0.5;
    }
    return sum;
}

void glx_main()
{
    vec3 n = normalize(glx_Normal);
    vec4 vertex = glx_Vertex;
    if (displacement != 0.0) {
        float h = displacementNoise(vertex.xyz * displacementFrequency);
        vertex.xyz += n * h * displacement;
    }

    objectPosition = vertex.xyz * patternScale + patternOffset;
    objectNormal = n;

    vec4 eye = glx_ModelViewMatrix * vertex;
    eyePosition = eye.xyz / eye.w;
    eyeNormal = normalize(glx_NormalMatrix * glx_Normal);
    distanceToEye = length(eyePosition);

    glx_FrontColor = glx_Color;
    glx_TexCoord[0] = glx_MultiTexCoord0;
    gl_Position = glx_ModelViewProjectionMatrix * vertex;
}

void main()
{
    glx_main();
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
}
