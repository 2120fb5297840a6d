#version 120
varying vec2 uv;
invariant varying vec3 normal;
varying vec4 gl_TexCoord[2];
uniform struct { vec4 x; } tint;
uniform mat4 model;
void main() {
    uv = gl_MultiTexCoord0.xy;
    normal = gl_NormalMatrix * gl_Normal;
    gl_TexCoord[0] = tint.x;
    gl_Position = gl_ProjectionMatrix * model * gl_Vertex;
}
