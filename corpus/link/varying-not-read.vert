varying vec3 normal;
varying vec2 uv;
void main() {
    normal = gl_NormalMatrix * gl_Normal;
    uv = gl_MultiTexCoord0.xy;
    gl_Position = ftransform();
}
