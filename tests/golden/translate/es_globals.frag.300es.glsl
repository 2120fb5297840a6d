#version 300 es
precision highp float;
precision highp int;
in vec4 glx_FrontColor;
layout(location = 0) out highp vec4 glx_FragColor;

// es_globals.frag: GLSL 1.10 globals that GLSL ES 3.00 does not take as written.
#define COLOUR glx_FrontColor

uniform vec4 base;
uniform float gain;
vec4 start = vec4(0.25);                  // a constant expression: stays
vec4 lifted;       // uniforms and a varying: assigned first in main
vec4 bright, dim;
float weights[3];                          // sized by its uses: weights[2] is the last

void main()
{
    lifted = base * gain + COLOUR;
    bright = lifted + start;
    dim = lifted * 0.5;
    weights[0] = 0.25;
    weights[2] = 0.75;
    glx_FragColor = (bright + dim) * (weights[0] + weights[2]);
}
