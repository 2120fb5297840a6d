#version 300 es
// Generated: fixed-function fragment processing (the primary colour).

precision highp float;
precision highp int;
in vec4 glx_FrontColor;
layout(location = 0) out highp vec4 glx_FragColor;

void main()
{
    glx_FragColor = glx_FrontColor;
}
