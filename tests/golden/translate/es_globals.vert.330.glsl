// es_globals.vert
#version 330 core
uniform mat4 glx_ModelViewMatrix;
uniform mat4 glx_ProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 3) in vec4 glx_Color;
out vec4 glx_FrontColor;

vec4 eye = glx_ModelViewMatrix * glx_Vertex;  // from built-in state: assigned first in main

void glx_main()
{
    glx_FrontColor = glx_Color;
    gl_Position = glx_ProjectionMatrix * eye;
}

void main()
{
    glx_main();
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
}
