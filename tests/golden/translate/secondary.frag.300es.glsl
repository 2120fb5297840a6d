#version 300 es
// secondary.frag: colour sum as in fixed function.

precision highp float;
precision highp int;
in vec4 glx_FrontColor;
in vec4 glx_FrontSecondaryColor;
layout(location = 0) out highp vec4 glx_FragColor;

void main()
{
    glx_FragColor = vec4(glx_FrontColor.rgb + glx_FrontSecondaryColor.rgb, glx_FrontColor.a);
}
