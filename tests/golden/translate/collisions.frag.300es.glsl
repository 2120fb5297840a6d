#version 300 es
// collisions.frag: a sampler named `texture`.

precision highp float;
precision highp int;
layout(location = 0) out highp vec4 glx_FragColor;

uniform sampler2D glx_texture;
in vec2 glx_smooth;

void main()
{
    float glx_flat = 0.5;
    glx_FragColor = texture(glx_texture, glx_smooth) * glx_flat;
}
