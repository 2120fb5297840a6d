// texgen.vert: eye-linear texture generation by hand.
#version 110

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    gl_TexCoord[0] = vec4(dot(gl_EyePlaneS[0], eye), dot(gl_EyePlaneT[0], eye), 0.0, 1.0);
    gl_Position = gl_ProjectionMatrix * eye;
}
