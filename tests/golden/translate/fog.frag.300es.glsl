#version 300 es
// fog.frag: linear fog with the fixed-function fog parameters.

precision highp float;
precision highp int;
uniform highp float glx_Fog_end;
uniform highp float glx_Fog_scale;
uniform highp vec4 glx_Fog_color;
in vec4 glx_FrontColor;
in float glx_FogFragCoord;
layout(location = 0) out highp vec4 glx_FragColor;

void main()
{
    float f = clamp((glx_Fog_end - glx_FogFragCoord) * glx_Fog_scale, 0.0, 1.0);
    glx_FragColor = mix(glx_Fog_color, glx_FrontColor, f);
}
