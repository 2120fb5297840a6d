#version 120
#extension GL_GOOGLE_include_directive : require
// Physically based material, vertex stage: positions and normals in eye
// space for the fragment stage's BRDF.

varying vec3 eyePosition;
varying vec3 eyeNormal;

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    eyePosition = eye.xyz / eye.w;
    eyeNormal = gl_NormalMatrix * gl_Normal;
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
