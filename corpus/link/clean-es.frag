#version 100
precision mediump float;
uniform highp float scale;
varying highp vec2 uv;
void main() {
    gl_FragColor = vec4(uv, scale, 1.0);
}
