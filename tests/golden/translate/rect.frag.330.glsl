// rect.frag: a rectangle texture (core from GLSL 1.40).
#version 330 core
in vec4 glx_TexCoord[1];
layout(location = 0) out vec4 glx_FragColor;

uniform sampler2DRect frame;

void main()
{
    glx_FragColor = texture(frame, glx_TexCoord[0].xy);
}
