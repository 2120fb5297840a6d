// textures_1d.frag: the 1D lookups of GLSL 1.10 §8.7, with and without bias.
#version 330 core
layout(location = 0) out vec4 glx_FragColor;
vec4 glx_shadow1D(sampler1DShadow p0, vec3 p1)
{
    return vec4(vec3(texture(p0, p1)), 1.0);
}
vec4 glx_shadow1D(sampler1DShadow p0, vec3 p1, float p2)
{
    return vec4(vec3(texture(p0, p1, p2)), 1.0);
}
vec4 glx_shadow1DProj(sampler1DShadow p0, vec4 p1)
{
    return vec4(vec3(textureProj(p0, p1)), 1.0);
}
vec4 glx_shadow1DProj(sampler1DShadow p0, vec4 p1, float p2)
{
    return vec4(vec3(textureProj(p0, p1, p2)), 1.0);
}

uniform sampler1D ramp;
uniform sampler1DShadow depth;

struct Palette
{
    sampler1D colours;
    float scale;
};
uniform Palette palette;
in vec4 coord;

vec4 lookup(sampler1D s, float x)
{
    return texture(s, x);
}

void main()
{
    vec4 c = lookup(ramp, coord.x) + texture(ramp, coord.x, 0.5);
    c += textureProj(ramp, coord.xy) + textureProj(ramp, coord, -0.5);
    c += texture(palette.colours, coord.y) * palette.scale;
    c += glx_shadow1D(depth, coord.xyz) + glx_shadow1D(depth, coord.xyz, 1.0);
    c += glx_shadow1DProj(depth, coord) + glx_shadow1DProj(depth, coord, 1.0);
    glx_FragColor = c;
}
