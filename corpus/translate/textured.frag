// textured.frag: modulate the texture by a tint.
#version 110

uniform sampler2D diffuseMap;
uniform vec4 tint;
varying vec2 uv;

void main()
{
    /* sample, then tint */
    gl_FragColor = texture2D(diffuseMap, uv) * tint;
}
