// light_struct.frag: the built-in struct type passed to a function.
#version 110

vec4 ambientOf(gl_LightSourceParameters light)
{
    return light.ambient * light.constantAttenuation;
}

void main()
{
    gl_FragColor = ambientOf(gl_LightSource[0]) + gl_LightModel.ambient;
}
