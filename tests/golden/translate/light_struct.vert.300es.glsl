#version 300 es
// Generated: the fixed-function vertex processing the fragment stage reads.

uniform highp mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;

void main()
{
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}
