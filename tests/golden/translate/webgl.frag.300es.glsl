#version 300 es
// webgl.frag: precision, a sampler, gl_FragColor.

precision highp float;
precision highp int;
layout(location = 0) out mediump vec4 glx_FragColor;

precision mediump float;

uniform sampler2D uImage;
in vec2 vTexCoord;

void main()
{
    glx_FragColor = texture(uImage, vTexCoord);
}
