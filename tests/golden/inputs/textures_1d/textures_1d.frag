// textures_1d.frag: the 1D lookups of GLSL 1.10 §8.7, with and without bias.
uniform sampler1D ramp;
uniform sampler1DShadow depth;

struct Palette
{
    sampler1D colours;
    float scale;
};
uniform Palette palette;
varying vec4 coord;

vec4 lookup(sampler1D s, float x)
{
    return texture1D(s, x);
}

void main()
{
    vec4 c = lookup(ramp, coord.x) + texture1D(ramp, coord.x, 0.5);
    c += texture1DProj(ramp, coord.xy) + texture1DProj(ramp, coord, -0.5);
    c += texture1D(palette.colours, coord.y) * palette.scale;
    c += shadow1D(depth, coord.xyz) + shadow1D(depth, coord.xyz, 1.0);
    c += shadow1DProj(depth, coord) + shadow1DProj(depth, coord, 1.0);
    gl_FragColor = c;
}
