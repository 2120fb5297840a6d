// cubemap.vert: a reflection vector in world space.
#version 110

uniform mat4 viewInverse;
varying vec3 reflected;

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 r = reflect(normalize(eye.xyz), n);
    reflected = (viewInverse * vec4(r, 0.0)).xyz;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
