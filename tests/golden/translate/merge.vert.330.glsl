// merge.vert: the vertex stage of a fragment stage given as two shaders.
#version 330 core
uniform mat3 glx_NormalMatrix;
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 2) in vec3 glx_Normal;

out vec3 normal;

void main()
{
    normal = glx_NormalMatrix * glx_Normal;
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}
