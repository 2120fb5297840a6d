// mrt.frag: a fragment-only program writing three draw buffers.
#version 110

uniform sampler2D albedo;

void main()
{
    vec4 base = texture2D(albedo, gl_TexCoord[0].st);
    gl_FragData[0] = base;
    gl_FragData[1] = vec4(gl_FragCoord.zzz, 1.0);
    gl_FragData[2] = gl_Color;
}
