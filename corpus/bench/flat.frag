// flat.frag
// Pass-through: the colour lit at the facet's corners is the fragment colour.

#version 110

void main()
{
    gl_FragColor = gl_Color;
}
