// secondary.vert: primary and secondary colours.
#version 110

void main()
{
    gl_FrontColor = gl_Color;
    gl_FrontSecondaryColor = gl_SecondaryColor;
    gl_Position = ftransform();
}
