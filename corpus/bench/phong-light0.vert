// phong-light0.vert
// Per-fragment (Phong-interpolated) lighting: position in camera
// coordinates as a vec3 after the homogeneous divide, normal by the normal
// matrix.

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
