// merge.frag: main; the lighting is in merge_light.frag (GLSL 1.10 links both).
#version 330 core
layout(location = 0) out vec4 glx_FragColor;

#define SCALE 2.0

uniform vec4 tint;
uniform vec3 lightDir;
in vec3 normal;

vec4 shade(vec3 n);

// overrides the built-in in this shader only
float glx_abs(float x)
{
    return x < 0.0 ? -x * SCALE : x * SCALE;
}

void main()
{
    glx_FragColor = shade(normalize(normal)) * tint * glx_abs(-0.5);
}
