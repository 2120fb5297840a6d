// lambert-broken.frag
// The fragment side of lambert-broken.vert.

#version 110

uniform float exposure;     // W006: never read

varying vec4 eyePosition;

void main()
{
    gl_FragColor = gl_Color;
}
