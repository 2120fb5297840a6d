// two_sided.vert: different colours for front and back faces.
#version 330 core
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 3) in vec4 glx_Color;
out vec4 glx_FrontColor;
out vec4 glx_BackColor;

uniform vec4 backTint;

void glx_main()
{
    glx_FrontColor = glx_Color;
    glx_BackColor = glx_Color * backTint;
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}

void main()
{
    glx_main();
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
    glx_BackColor = clamp(glx_BackColor, 0.0, 1.0);
}
