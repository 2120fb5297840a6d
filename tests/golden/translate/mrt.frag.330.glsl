// mrt.frag: a fragment-only program writing three draw buffers.
#version 330 core
in vec4 glx_FrontColor;
in vec4 glx_TexCoord[8];
layout(location = 0) out vec4 glx_FragData0;
layout(location = 1) out vec4 glx_FragData1;
layout(location = 2) out vec4 glx_FragData2;

uniform sampler2D albedo;

void main()
{
    vec4 base = texture(albedo, glx_TexCoord[0].st);
    glx_FragData0 = base;
    glx_FragData1 = vec4(gl_FragCoord.zzz, 1.0);
    glx_FragData2 = glx_FrontColor;
}
