#version 300 es
// textured.vert: one texture, coordinates through the texture matrix.

uniform highp mat4 glx_TextureMatrix[1];
uniform highp mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 8) in vec4 glx_MultiTexCoord0;

out vec2 uv;

void main()
{
    uv = (glx_TextureMatrix[0] * glx_MultiTexCoord0).st;
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}
