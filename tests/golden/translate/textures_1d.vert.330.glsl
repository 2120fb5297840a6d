// textures_1d.vert: the explicit-lod 1D lookups (GLSL 1.10: vertex stage only).
#version 330 core
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 8) in vec4 glx_MultiTexCoord0;
vec4 glx_shadow1DLod(sampler1DShadow p0, vec3 p1, float p2)
{
    return vec4(vec3(textureLod(p0, p1, p2)), 1.0);
}
vec4 glx_shadow1DProjLod(sampler1DShadow p0, vec4 p1, float p2)
{
    return vec4(vec3(textureProjLod(p0, p1, p2)), 1.0);
}

uniform sampler1D ramp;
uniform sampler1DShadow depth;
out vec4 coord;

void main()
{
    coord = glx_MultiTexCoord0;
    vec4 height = textureLod(ramp, coord.x, 0.0) + textureProjLod(ramp, coord.xy, 0.0)
                + textureProjLod(ramp, coord, 1.0) + glx_shadow1DLod(depth, coord.xyz, 0.0)
                + glx_shadow1DProjLod(depth, coord, 0.0);
    gl_Position = glx_ModelViewProjectionMatrix * (glx_Vertex + vec4(0.0, height.x, 0.0, 0.0));
}
