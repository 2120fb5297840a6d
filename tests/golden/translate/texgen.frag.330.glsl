// texgen.frag
#version 330 core
in vec4 glx_TexCoord[1];
layout(location = 0) out vec4 glx_FragColor;

uniform sampler2D map;

void main()
{
    glx_FragColor = texture(map, glx_TexCoord[0].st);
}
