#version 300 es
// secondary.vert: primary and secondary colours.

uniform highp mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 3) in vec4 glx_Color;
layout(location = 4) in vec4 glx_SecondaryColor;
out vec4 glx_FrontColor;
out vec4 glx_FrontSecondaryColor;

void glx_main()
{
    glx_FrontColor = glx_Color;
    glx_FrontSecondaryColor = glx_SecondaryColor;
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}

void main()
{
    glx_main();
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
    glx_FrontSecondaryColor = clamp(glx_FrontSecondaryColor, 0.0, 1.0);
}
