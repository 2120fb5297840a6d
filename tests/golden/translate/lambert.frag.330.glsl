// lambert.frag
// Pass-through fragment shader for per-vertex Lambertian lighting:
// the interpolated vertex colour is the fragment colour.

#version 330 core
in vec4 glx_FrontColor;
layout(location = 0) out vec4 glx_FragColor;

void main()
{
    glx_FragColor = glx_FrontColor;
}
