#version 300 es
// dynamic_lights.frag

precision highp float;
precision highp int;
in vec4 glx_FrontColor;
layout(location = 0) out highp vec4 glx_FragColor;

void main()
{
    glx_FragColor = glx_FrontColor;
}
