#version 120
varying vec2 uv;
invariant varying vec3 normal;
varying vec4 gl_TexCoord[3];
uniform struct { vec4 x; } tint;
uniform sampler2D tex;
void main() {
    gl_FragColor = texture2D(tex, uv) * max(0.0, normal.z) + tint.x + gl_TexCoord[0];
}
