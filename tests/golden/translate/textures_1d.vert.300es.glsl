#version 300 es
precision highp sampler2DShadow;
uniform highp mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 8) in vec4 glx_MultiTexCoord0;
vec4 glx_texture1DLod(sampler2D p0, float p1, float p2)
{
    return textureLod(p0, vec2(p1, 0.5), p2);
}
vec4 glx_texture1DProjLod(sampler2D p0, vec2 p1, float p2)
{
    return textureProjLod(p0, vec3(p1.x, 0.5 * p1.y, p1.y), p2);
}
vec4 glx_texture1DProjLod(sampler2D p0, vec4 p1, float p2)
{
    return textureProjLod(p0, vec3(p1.x, 0.5 * p1.w, p1.w), p2);
}
vec4 glx_shadow1DLod(sampler2DShadow p0, vec3 p1, float p2)
{
    return vec4(vec3(textureLod(p0, vec3(p1.x, 0.5, p1.z), p2)), 1.0);
}
vec4 glx_shadow1DProjLod(sampler2DShadow p0, vec4 p1, float p2)
{
    return vec4(vec3(textureProjLod(p0, vec4(p1.x, 0.5 * p1.w, p1.z, p1.w), p2)), 1.0);
}

// textures_1d.vert: the explicit-lod 1D lookups (GLSL 1.10: vertex stage only).
uniform sampler2D ramp;
uniform sampler2DShadow depth;
out vec4 coord;

void main()
{
    coord = glx_MultiTexCoord0;
    vec4 height = glx_texture1DLod(ramp, coord.x, 0.0) + glx_texture1DProjLod(ramp, coord.xy, 0.0)
                + glx_texture1DProjLod(ramp, coord, 1.0) + glx_shadow1DLod(depth, coord.xyz, 0.0)
                + glx_shadow1DProjLod(depth, coord, 0.0);
    gl_Position = glx_ModelViewProjectionMatrix * (glx_Vertex + vec4(0.0, height.x, 0.0, 0.0));
}
