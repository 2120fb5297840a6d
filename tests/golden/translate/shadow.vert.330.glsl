// shadow.vert: shadow-map coordinates from the texture matrix.
#version 330 core
uniform mat4 glx_TextureMatrix[2];
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
out vec4 glx_TexCoord[2];

void main()
{
    glx_TexCoord[1] = glx_TextureMatrix[1] * glx_Vertex;
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}
