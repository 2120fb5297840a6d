#version 300 es
// points.frag: round points.

precision highp float;
precision highp int;
in vec4 glx_FrontColor;
layout(location = 0) out highp vec4 glx_FragColor;

void main()
{
    if (length(gl_PointCoord - 0.5) > 0.5)
        discard;
    glx_FragColor = glx_FrontColor;
}
