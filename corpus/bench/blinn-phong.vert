// blinn-phong.vert
// Per-fragment Blinn-Phong lighting: the vertex shader passes the
// camera-coordinate position (a vec3, after the homogeneous divide) and the
// normal (by the normal matrix); the fragment shader lights each fragment.

#version 110

varying vec3 myvert;
varying vec3 mynorm;

void main()
{
    vec4 myvert4 = gl_ModelViewMatrix * gl_Vertex;
    myvert = myvert4.xyz / myvert4.w;
    mynorm = normalize(gl_NormalMatrix * gl_Normal);
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
