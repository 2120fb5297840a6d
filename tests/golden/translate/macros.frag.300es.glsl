#version 300 es
// macros.frag: a lookup and the output through macros.

precision highp float;
precision highp int;
layout(location = 0) out highp vec4 glx_FragColor;

#define SAMPLE(s, c) texture(s, c)
#define OUTPUT glx_FragColor

uniform sampler2D map;
in vec4 colour;

void main()
{
    OUTPUT = SAMPLE(map, colour.xy) * colour;
}
