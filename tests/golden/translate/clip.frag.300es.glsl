#version 300 es
// clip.frag

precision highp float;
precision highp int;
in vec4 glx_ClipDistance[2];
in vec4 glx_FrontColor;
layout(location = 0) out highp vec4 glx_FragColor;

void main()
{
    if (any(lessThan(glx_ClipDistance[0], vec4(0.0))) || any(lessThan(glx_ClipDistance[1], vec4(0.0)))) discard;
    glx_FragColor = glx_FrontColor;
}
