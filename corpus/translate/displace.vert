// displace.vert: a height map read in the vertex stage (explicit Lod).
#version 110

uniform sampler2D heightMap;
uniform float scale;

void main()
{
    vec2 uv = gl_MultiTexCoord0.st;
    float h = texture2DLod(heightMap, uv, 0.0).r;
    vec4 p = gl_Vertex + vec4(gl_Normal * h * scale, 0.0);
    gl_TexCoord[0] = vec4(uv, 0.0, 1.0);
    gl_Position = gl_ModelViewProjectionMatrix * p;
}
