// cubemap.vert: a reflection vector in world space.
#version 330 core
uniform mat4 glx_ModelViewMatrix;
uniform mat3 glx_NormalMatrix;
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 2) in vec3 glx_Normal;

uniform mat4 viewInverse;
out vec3 reflected;

void main()
{
    vec4 eye = glx_ModelViewMatrix * glx_Vertex;
    vec3 n = normalize(glx_NormalMatrix * glx_Normal);
    vec3 r = reflect(normalize(eye.xyz), n);
    reflected = (viewInverse * vec4(r, 0.0)).xyz;
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}
