// lambert.frag
// Pass-through fragment shader for per-vertex Lambertian lighting:
// the interpolated vertex colour is the fragment colour.

#version 110

void main()
{
    gl_FragColor = gl_Color;
}
