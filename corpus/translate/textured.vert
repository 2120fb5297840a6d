// textured.vert: one texture, coordinates through the texture matrix.
#version 110

varying vec2 uv;

void main()
{
    uv = (gl_TextureMatrix[0] * gl_MultiTexCoord0).st;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
