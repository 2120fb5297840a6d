#version 300 es
precision highp float;
precision highp int;
precision highp sampler2DShadow;
layout(location = 0) out highp vec4 glx_FragColor;
vec4 glx_texture1D(sampler2D p0, float p1)
{
    return texture(p0, vec2(p1, 0.5));
}
vec4 glx_texture1D(sampler2D p0, float p1, float p2)
{
    return texture(p0, vec2(p1, 0.5), p2);
}
vec4 glx_texture1DProj(sampler2D p0, vec2 p1)
{
    return textureProj(p0, vec3(p1.x, 0.5 * p1.y, p1.y));
}
vec4 glx_texture1DProj(sampler2D p0, vec4 p1, float p2)
{
    return textureProj(p0, vec3(p1.x, 0.5 * p1.w, p1.w), p2);
}
vec4 glx_shadow1D(sampler2DShadow p0, vec3 p1)
{
    return vec4(vec3(texture(p0, vec3(p1.x, 0.5, p1.z))), 1.0);
}
vec4 glx_shadow1D(sampler2DShadow p0, vec3 p1, float p2)
{
    return vec4(vec3(texture(p0, vec3(p1.x, 0.5, p1.z), p2)), 1.0);
}
vec4 glx_shadow1DProj(sampler2DShadow p0, vec4 p1)
{
    return vec4(vec3(textureProj(p0, vec4(p1.x, 0.5 * p1.w, p1.z, p1.w))), 1.0);
}
vec4 glx_shadow1DProj(sampler2DShadow p0, vec4 p1, float p2)
{
    return vec4(vec3(textureProj(p0, vec4(p1.x, 0.5 * p1.w, p1.z, p1.w), p2)), 1.0);
}

// textures_1d.frag: the 1D lookups of GLSL 1.10 §8.7, with and without bias.
uniform sampler2D ramp;
uniform sampler2DShadow depth;

struct Palette
{
    sampler2D colours;
    float scale;
};
uniform Palette palette;
in vec4 coord;

vec4 lookup(sampler2D s, float x)
{
    return glx_texture1D(s, x);
}

void main()
{
    vec4 c = lookup(ramp, coord.x) + glx_texture1D(ramp, coord.x, 0.5);
    c += glx_texture1DProj(ramp, coord.xy) + glx_texture1DProj(ramp, coord, -0.5);
    c += glx_texture1D(palette.colours, coord.y) * palette.scale;
    c += glx_shadow1D(depth, coord.xyz) + glx_shadow1D(depth, coord.xyz, 1.0);
    c += glx_shadow1DProj(depth, coord) + glx_shadow1DProj(depth, coord, 1.0);
    glx_FragColor = c;
}
