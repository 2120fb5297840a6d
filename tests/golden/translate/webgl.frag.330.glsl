// webgl.frag: precision, a sampler, gl_FragColor.
#version 330 core
layout(location = 0) out vec4 glx_FragColor;

precision mediump float;

uniform sampler2D uImage;
in vec2 vTexCoord;

void main()
{
    glx_FragColor = texture(uImage, vTexCoord);
}
