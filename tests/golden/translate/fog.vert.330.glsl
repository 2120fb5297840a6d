// fog.vert: fog coordinate from the eye-space depth or the attribute.
#version 330 core
uniform mat4 glx_ModelViewMatrix;
uniform mat4 glx_ProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 3) in vec4 glx_Color;
layout(location = 5) in float glx_FogCoord;
out vec4 glx_FrontColor;
out float glx_FogFragCoord;

uniform bool useFogCoord;

void glx_main()
{
    vec4 eye = glx_ModelViewMatrix * glx_Vertex;
    glx_FogFragCoord = useFogCoord ? glx_FogCoord : abs(eye.z);
    glx_FrontColor = glx_Color;
    gl_Position = glx_ProjectionMatrix * eye;
}

void main()
{
    glx_main();
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
}
