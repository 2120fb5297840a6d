#version 300 es
// texgen.frag

precision highp float;
precision highp int;
in vec4 glx_TexCoord[1];
layout(location = 0) out highp vec4 glx_FragColor;

uniform sampler2D map;

void main()
{
    glx_FragColor = texture(map, glx_TexCoord[0].st);
}
