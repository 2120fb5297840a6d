// rect.frag: a rectangle texture (core from GLSL 1.40).
#version 110
#extension GL_ARB_texture_rectangle : enable

uniform sampler2DRect frame;

void main()
{
    gl_FragColor = texture2DRect(frame, gl_TexCoord[0].xy);
}
