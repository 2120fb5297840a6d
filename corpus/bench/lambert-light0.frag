// lambert-light0.frag
// Pass-through: the colour lit at the vertices is the fragment colour.

#version 110

void main()
{
    gl_FragColor = gl_Color;
}
