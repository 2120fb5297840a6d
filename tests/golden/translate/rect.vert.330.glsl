// rect.vert
#version 330 core
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 8) in vec4 glx_MultiTexCoord0;
out vec4 glx_TexCoord[1];

void main()
{
    glx_TexCoord[0] = glx_MultiTexCoord0;
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}
