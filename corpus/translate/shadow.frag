// shadow.frag: a depth comparison (vec4 result in GLSL 1.10).
#version 110

uniform sampler2DShadow shadowMap;

void main()
{
    vec4 lit = shadow2DProj(shadowMap, gl_TexCoord[1]);
    gl_FragColor = vec4(lit.rgb, 1.0);
}
