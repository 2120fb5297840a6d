#version 300 es
// attributes.vert: several names in one declaration, a matrix attribute.

uniform highp mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 3) in vec4 glx_Color;
out vec4 glx_FrontColor;

layout(location = 1) in vec3 offset; layout(location = 2) in vec3 scale;
layout(location = 4) in mat4 instanceMatrix;

void glx_main()
{
    vec4 p = instanceMatrix * vec4(glx_Vertex.xyz * scale + offset, 1.0);
    glx_FrontColor = glx_Color;
    gl_Position = glx_ModelViewProjectionMatrix * p;
}

void main()
{
    glx_main();
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
}
