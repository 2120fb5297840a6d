#version 300 es
// displace.frag: texture with a bias.

precision highp float;
precision highp int;
in vec4 glx_TexCoord[1];
layout(location = 0) out highp vec4 glx_FragColor;

uniform sampler2D colourMap;

void main()
{
    glx_FragColor = texture(colourMap, glx_TexCoord[0].st, -0.5);
}
