// dynamic_lights.frag
#version 330 core
in vec4 glx_FrontColor;
layout(location = 0) out vec4 glx_FragColor;

void main()
{
    glx_FragColor = glx_FrontColor;
}
