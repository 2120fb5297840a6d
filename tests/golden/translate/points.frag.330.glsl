// points.frag: round points.
#version 330 core
in vec4 glx_FrontColor;
layout(location = 0) out vec4 glx_FragColor;

void main()
{
    if (length(gl_PointCoord - 0.5) > 0.5)
        discard;
    glx_FragColor = glx_FrontColor;
}
