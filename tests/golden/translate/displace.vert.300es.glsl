#version 300 es
// displace.vert: a height map read in the vertex stage (explicit Lod).

uniform highp mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 2) in vec3 glx_Normal;
layout(location = 8) in vec4 glx_MultiTexCoord0;
out vec4 glx_TexCoord[1];

uniform sampler2D heightMap;
uniform float scale;

void main()
{
    vec2 uv = glx_MultiTexCoord0.st;
    float h = textureLod(heightMap, uv, 0.0).r;
    vec4 p = glx_Vertex + vec4(glx_Normal * h * scale, 0.0);
    glx_TexCoord[0] = vec4(uv, 0.0, 1.0);
    gl_Position = glx_ModelViewProjectionMatrix * p;
}
