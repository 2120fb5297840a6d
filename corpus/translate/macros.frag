// macros.frag: a lookup and the output through macros.
#version 110

#define SAMPLE(s, c) texture2D(s, c)
#define OUTPUT gl_FragColor

uniform sampler2D map;
varying vec4 colour;

void main()
{
    OUTPUT = SAMPLE(map, colour.xy) * colour;
}
