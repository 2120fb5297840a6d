#version 100
uniform highp float scale;
attribute vec4 position;
varying mediump vec2 uv;
void main() {
    uv = position.xy;
    gl_Position = position * scale;
}
