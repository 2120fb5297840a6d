// vertex_only.vert: fixed-function fragment processing follows.
#version 330 core
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 2) in vec3 glx_Normal;
out vec4 glx_FrontColor;

void glx_main()
{
    glx_FrontColor = vec4(glx_Normal * 0.5 + 0.5, 1.0);
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}

void main()
{
    glx_main();
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
}
