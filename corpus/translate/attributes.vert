// attributes.vert: several names in one declaration, a matrix attribute.
#version 120

attribute vec3 offset, scale;
attribute mat4 instanceMatrix;

void main()
{
    vec4 p = instanceMatrix * vec4(gl_Vertex.xyz * scale + offset, 1.0);
    gl_FrontColor = gl_Color;
    gl_Position = gl_ModelViewProjectionMatrix * p;
}
