#version 300 es
// shadow.frag: a depth comparison (vec4 result in GLSL 1.10).

precision highp float;
precision highp int;
precision highp sampler2DShadow;
in vec4 glx_TexCoord[2];
layout(location = 0) out highp vec4 glx_FragColor;
vec4 glx_shadow2DProj(sampler2DShadow p0, vec4 p1)
{
    return vec4(vec3(textureProj(p0, p1)), 1.0);
}

uniform sampler2DShadow shadowMap;

void main()
{
    vec4 lit = glx_shadow2DProj(shadowMap, glx_TexCoord[1]);
    glx_FragColor = vec4(lit.rgb, 1.0);
}
