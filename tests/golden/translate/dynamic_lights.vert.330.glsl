// dynamic_lights.vert: a loop over the lights (a dynamic index).
#version 330 core
struct glx_LightSourceParameters
{
    vec4 diffuse;
    vec4 position;
};
uniform mat3 glx_NormalMatrix;
uniform glx_LightSourceParameters glx_LightSource[8];
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 2) in vec3 glx_Normal;
out vec4 glx_FrontColor;

uniform int lightCount;

void glx_main()
{
    vec3 n = normalize(glx_NormalMatrix * glx_Normal);
    vec4 colour = vec4(0.0);
    for (int i = 0; i < lightCount; ++i) {
        vec3 l = normalize(glx_LightSource[i].position.xyz);
        colour += glx_LightSource[i].diffuse * max(0.0, dot(n, l));
    }
    glx_FrontColor = colour;
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}

void main()
{
    glx_main();
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
}
