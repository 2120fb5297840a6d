// phong.vert: per-fragment lighting, eye-space varyings.
#version 120

varying vec3 normal;
varying vec3 eyePos;

void main()
{
    vec4 p = gl_ModelViewMatrix * gl_Vertex;
    eyePos = p.xyz / p.w;
    normal = normalize(gl_NormalMatrix * gl_Normal);
    gl_Position = gl_ProjectionMatrix * p;
}
