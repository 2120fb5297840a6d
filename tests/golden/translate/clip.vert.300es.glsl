#version 300 es
// clip.vert: user clip planes through gl_ClipVertex.

uniform highp mat4 glx_ModelViewMatrix;
uniform highp mat4 glx_ProjectionMatrix;
uniform highp vec4 glx_ClipPlane[8];
layout(location = 0) in vec4 glx_Vertex;
layout(location = 3) in vec4 glx_Color;
out vec4 glx_ClipDistance[2];
out vec4 glx_FrontColor;
vec4 glx_ClipVertex;

void glx_main()
{
    vec4 eye = glx_ModelViewMatrix * glx_Vertex;
    glx_ClipVertex = eye;
    glx_FrontColor = glx_Color;
    gl_Position = glx_ProjectionMatrix * eye;
}

void main()
{
    glx_main();
    glx_ClipDistance[0].x = dot(glx_ClipPlane[0], glx_ClipVertex);
    glx_ClipDistance[0].y = dot(glx_ClipPlane[1], glx_ClipVertex);
    glx_ClipDistance[0].z = dot(glx_ClipPlane[2], glx_ClipVertex);
    glx_ClipDistance[0].w = dot(glx_ClipPlane[3], glx_ClipVertex);
    glx_ClipDistance[1].x = dot(glx_ClipPlane[4], glx_ClipVertex);
    glx_ClipDistance[1].y = dot(glx_ClipPlane[5], glx_ClipVertex);
    glx_ClipDistance[1].z = dot(glx_ClipPlane[6], glx_ClipVertex);
    glx_ClipDistance[1].w = dot(glx_ClipPlane[7], glx_ClipVertex);
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
}
