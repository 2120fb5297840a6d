#version 100
precision mediump float;
uniform float scale;
void main() {
    gl_FragColor = vec4(scale);
}
