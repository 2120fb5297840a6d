// two_sided.frag: gl_Color is the front or the back colour by facing.
#version 330 core
in vec4 glx_FrontColor;
in vec4 glx_BackColor;
layout(location = 0) out vec4 glx_FragColor;

void main()
{
    glx_FragColor = (gl_FrontFacing ? glx_FrontColor : glx_BackColor);
}
