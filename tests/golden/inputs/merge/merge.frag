// merge.frag: main; the lighting is in merge_light.frag (GLSL 1.10 links both).
#version 110
#define SCALE 2.0

uniform vec4 tint;
uniform vec3 lightDir;
varying vec3 normal;

vec4 shade(vec3 n);

// overrides the built-in in this shader only
float abs(float x)
{
    return x < 0.0 ? -x * SCALE : x * SCALE;
}

void main()
{
    gl_FragColor = shade(normalize(normal)) * tint * abs(-0.5);
}
