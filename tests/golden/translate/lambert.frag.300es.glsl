#version 300 es
// lambert.frag
// Pass-through fragment shader for per-vertex Lambertian lighting:
// the interpolated vertex colour is the fragment colour.


precision highp float;
precision highp int;
in vec4 glx_FrontColor;
layout(location = 0) out highp vec4 glx_FragColor;

void main()
{
    glx_FragColor = glx_FrontColor;
}
