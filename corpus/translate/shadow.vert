// shadow.vert: shadow-map coordinates from the texture matrix.
#version 110

void main()
{
    gl_TexCoord[1] = gl_TextureMatrix[1] * gl_Vertex;
    gl_Position = ftransform();
}
