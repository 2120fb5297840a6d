// Generated: the fixed-function vertex processing the fragment stage reads.
#version 330 core
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;

void main()
{
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}
