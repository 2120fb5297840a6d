#version 300 es
// merge.frag: main; the lighting is in merge_light.frag (GLSL 1.10 links both).

precision highp float;
precision highp int;
layout(location = 0) out highp vec4 glx_FragColor;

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
#undef SCALE

// merged from merge_light.frag
// merge_light.frag: the lighting of merge.frag.

#define SCALE 3.0

/* the same uniform: declared once when merged */
uniform vec3 ambient; // lightDir again, ambient new


vec4 shade(vec3 n)
{
    // the built-in abs: the other shader's override does not reach here
    return vec4(ambient + vec3(abs(dot(n, lightDir))) / SCALE, 1.0) * tint.a;
}
