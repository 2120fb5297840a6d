// variants.vert: an #if-selected code path.
#version 110

#define USE_NORMALS 1

varying vec3 n;

void main()
{
#if USE_NORMALS
    n = gl_NormalMatrix * gl_Normal;
#else
    n = vec3(0.0, 0.0, 1.0);
#endif
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
