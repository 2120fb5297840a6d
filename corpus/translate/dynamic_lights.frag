// dynamic_lights.frag
#version 120

void main()
{
    gl_FragColor = gl_Color;
}
