// Generated: the fixed-function vertex processing the fragment stage reads.
#version 330 core
uniform mat4 glx_TextureMatrix[8];
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 3) in vec4 glx_Color;
layout(location = 8) in vec4 glx_MultiTexCoord0;
layout(location = 9) in vec4 glx_MultiTexCoord1;
layout(location = 10) in vec4 glx_MultiTexCoord2;
layout(location = 11) in vec4 glx_MultiTexCoord3;
layout(location = 12) in vec4 glx_MultiTexCoord4;
layout(location = 13) in vec4 glx_MultiTexCoord5;
layout(location = 14) in vec4 glx_MultiTexCoord6;
layout(location = 15) in vec4 glx_MultiTexCoord7;
out vec4 glx_FrontColor;
out vec4 glx_TexCoord[8];

void glx_main()
{
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
    glx_FrontColor = glx_Color;
    glx_TexCoord[0] = glx_TextureMatrix[0] * glx_MultiTexCoord0;
    glx_TexCoord[1] = glx_TextureMatrix[1] * glx_MultiTexCoord1;
    glx_TexCoord[2] = glx_TextureMatrix[2] * glx_MultiTexCoord2;
    glx_TexCoord[3] = glx_TextureMatrix[3] * glx_MultiTexCoord3;
    glx_TexCoord[4] = glx_TextureMatrix[4] * glx_MultiTexCoord4;
    glx_TexCoord[5] = glx_TextureMatrix[5] * glx_MultiTexCoord5;
    glx_TexCoord[6] = glx_TextureMatrix[6] * glx_MultiTexCoord6;
    glx_TexCoord[7] = glx_TextureMatrix[7] * glx_MultiTexCoord7;
}

void main()
{
    glx_main();
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
}
