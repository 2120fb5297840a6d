#version 300 es
// light_struct.frag: the built-in struct type passed to a function.

precision highp float;
precision highp int;
struct glx_LightSourceParameters
{
    highp vec4 ambient;
    highp vec4 diffuse;
    highp vec4 specular;
    highp vec4 position;
    highp vec4 halfVector;
    highp vec3 spotDirection;
    highp float spotExponent;
    highp float spotCutoff;
    highp float spotCosCutoff;
    highp float constantAttenuation;
    highp float linearAttenuation;
    highp float quadraticAttenuation;
};
uniform glx_LightSourceParameters glx_LightSource[8];
uniform highp vec4 glx_LightModel_ambient;
layout(location = 0) out highp vec4 glx_FragColor;

vec4 ambientOf(glx_LightSourceParameters light)
{
    return light.ambient * light.constantAttenuation;
}

void main()
{
    glx_FragColor = ambientOf(glx_LightSource[0]) + glx_LightModel_ambient;
}
