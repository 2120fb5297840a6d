// two_sided.vert: different colours for front and back faces.
#version 110

uniform vec4 backTint;

void main()
{
    gl_FrontColor = gl_Color;
    gl_BackColor = gl_Color * backTint;
    gl_Position = ftransform();
}
