// points.vert: point size from the point parameters.
#version 330 core
uniform float glx_Point_size;
uniform float glx_Point_sizeMin;
uniform float glx_Point_sizeMax;
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 3) in vec4 glx_Color;
out vec4 glx_FrontColor;

void glx_main()
{
    gl_PointSize = clamp(glx_Point_size, glx_Point_sizeMin, glx_Point_sizeMax);
    glx_FrontColor = glx_Color;
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}

void main()
{
    glx_main();
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
}
