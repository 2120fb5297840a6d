// macros.vert: legacy built-ins reached through macros.
#version 110

#define MVP gl_ModelViewProjectionMatrix
#define POSITION(v) (MVP * (v))

varying vec4 colour;

void main()
{
    colour = gl_Color;
    gl_Position = POSITION(gl_Vertex);
}
