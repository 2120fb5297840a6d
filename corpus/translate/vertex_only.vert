// vertex_only.vert: fixed-function fragment processing follows.
#version 110

void main()
{
    gl_FrontColor = vec4(gl_Normal * 0.5 + 0.5, 1.0);
    gl_Position = ftransform();
}
