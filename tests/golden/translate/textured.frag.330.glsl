// textured.frag: modulate the texture by a tint.
#version 330 core
layout(location = 0) out vec4 glx_FragColor;

uniform sampler2D diffuseMap;
uniform vec4 tint;
in vec2 uv;

void main()
{
    /* sample, then tint */
    glx_FragColor = texture(diffuseMap, uv) * tint;
}
