// texgen.vert: eye-linear texture generation by hand.
#version 330 core
uniform mat4 glx_ModelViewMatrix;
uniform vec4 glx_EyePlaneS[1];
uniform vec4 glx_EyePlaneT[1];
uniform mat4 glx_ProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
out vec4 glx_TexCoord[1];

void main()
{
    vec4 eye = glx_ModelViewMatrix * glx_Vertex;
    glx_TexCoord[0] = vec4(dot(glx_EyePlaneS[0], eye), dot(glx_EyePlaneT[0], eye), 0.0, 1.0);
    gl_Position = glx_ProjectionMatrix * eye;
}
