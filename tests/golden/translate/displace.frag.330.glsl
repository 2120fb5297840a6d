// displace.frag: texture with a bias.
#version 330 core
in vec4 glx_TexCoord[1];
layout(location = 0) out vec4 glx_FragColor;

uniform sampler2D colourMap;

void main()
{
    glx_FragColor = texture(colourMap, glx_TexCoord[0].st, -0.5);
}
