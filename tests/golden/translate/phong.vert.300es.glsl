#version 300 es
// phong.vert: per-fragment lighting, eye-space varyings.

uniform highp mat4 glx_ModelViewMatrix;
uniform highp mat3 glx_NormalMatrix;
uniform highp mat4 glx_ProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 2) in vec3 glx_Normal;

out vec3 normal;
out vec3 eyePos;

void main()
{
    vec4 p = glx_ModelViewMatrix * glx_Vertex;
    eyePos = p.xyz / p.w;
    normal = normalize(glx_NormalMatrix * glx_Normal);
    gl_Position = glx_ProjectionMatrix * p;
}
