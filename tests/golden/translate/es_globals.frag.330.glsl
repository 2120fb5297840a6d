// es_globals.frag: GLSL 1.10 globals that GLSL ES 3.00 does not take as written.
#version 330 core
in vec4 glx_FrontColor;
layout(location = 0) out vec4 glx_FragColor;

#define COLOUR glx_FrontColor

uniform vec4 base;
uniform float gain;
vec4 start = vec4(0.25);                  // a constant expression: stays
vec4 lifted = base * gain + COLOUR;       // uniforms and a varying: assigned first in main
vec4 bright = lifted + start, dim = lifted * 0.5;
float weights[];                          // sized by its uses: weights[2] is the last

void main()
{
    weights[0] = 0.25;
    weights[2] = 0.75;
    glx_FragColor = (bright + dim) * (weights[0] + weights[2]);
}
