// two_sided.frag: gl_Color is the front or the back colour by facing.
#version 110

void main()
{
    gl_FragColor = gl_Color;
}
