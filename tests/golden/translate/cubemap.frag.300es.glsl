#version 300 es
// cubemap.frag: an environment lookup.

precision highp float;
precision highp int;
layout(location = 0) out highp vec4 glx_FragColor;

uniform samplerCube environment;
in vec3 reflected;

void main()
{
    glx_FragColor = texture(environment, reflected);
}
