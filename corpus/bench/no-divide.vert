// no-divide.vert
// Deliberately wrong (W002): the camera-coordinate position is taken as
// myvert4.xyz without dividing by myvert4.w.  Right only while w is 1.

#version 110

varying vec3 myvert;
varying vec3 mynorm;

void main()
{
    vec4 myvert4 = gl_ModelViewMatrix * gl_Vertex;
    myvert = myvert4.xyz;
    mynorm = normalize(gl_NormalMatrix * gl_Normal);
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
