// cubemap.frag: an environment lookup.
#version 330 core
layout(location = 0) out vec4 glx_FragColor;

uniform samplerCube environment;
in vec3 reflected;

void main()
{
    glx_FragColor = texture(environment, reflected);
}
