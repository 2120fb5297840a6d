#version 300 es
// macros.vert: legacy built-ins reached through macros.

uniform highp mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 3) in vec4 glx_Color;

#define MVP glx_ModelViewProjectionMatrix
#define POSITION(v) (MVP * (v))

out vec4 colour;

void main()
{
    colour = glx_Color;
    gl_Position = POSITION(glx_Vertex);
}
