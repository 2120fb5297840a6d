#version 300 es
// variants.vert: an #if-selected code path.

uniform highp mat3 glx_NormalMatrix;
uniform highp mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 2) in vec3 glx_Normal;

#define USE_NORMALS 1

out vec3 n;

void main()
{
#if USE_NORMALS
    n = glx_NormalMatrix * glx_Normal;
#else
    n = vec3(0.0, 0.0, 1.0);
#endif
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}
