// light_struct.frag: the built-in struct type passed to a function.
#version 330 core
struct glx_LightSourceParameters
{
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 position;
    vec4 halfVector;
    vec3 spotDirection;
    float spotExponent;
    float spotCutoff;
    float spotCosCutoff;
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
};
uniform glx_LightSourceParameters glx_LightSource[8];
uniform vec4 glx_LightModel_ambient;
layout(location = 0) out vec4 glx_FragColor;

vec4 ambientOf(glx_LightSourceParameters light)
{
    return light.ambient * light.constantAttenuation;
}

void main()
{
    glx_FragColor = ambientOf(glx_LightSource[0]) + glx_LightModel_ambient;
}
