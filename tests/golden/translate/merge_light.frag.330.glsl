// merge_light.frag: the lighting of merge.frag.
#version 330 core
#define SCALE 3.0

uniform vec4 tint;              /* the same uniform: declared once when merged */
uniform vec3 lightDir, ambient; // lightDir again, ambient new
in vec3 normal;

vec4 shade(vec3 n);

vec4 shade(vec3 n)
{
    // the built-in abs: the other shader's override does not reach here
    return vec4(ambient + vec3(abs(dot(n, lightDir))) / SCALE, 1.0) * tint.a;
}
