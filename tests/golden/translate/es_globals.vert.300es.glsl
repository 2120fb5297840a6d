#version 300 es
uniform highp mat4 glx_ModelViewMatrix;
uniform highp mat4 glx_ProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 3) in vec4 glx_Color;
out vec4 glx_FrontColor;

// es_globals.vert
vec4 eye;  // from built-in state: assigned first in main

void glx_main()
{
    eye = glx_ModelViewMatrix * glx_Vertex;
    glx_FrontColor = glx_Color;
    gl_Position = glx_ProjectionMatrix * eye;
}

void main()
{
    glx_main();
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
}
