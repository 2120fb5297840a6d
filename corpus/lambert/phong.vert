// phong.vert
// Per-fragment (Phong-interpolated) Lambertian lighting: the vertex shader
// passes the camera-coordinate position (as a vec3) and the normal; the
// fragment shader lights each fragment.

#version 110

varying vec3 myvert;
varying vec3 mynorm;

void main()
{
    // Vertex position in camera coordinates, out of homogeneous form
    vec4 myvert4 = gl_ModelViewMatrix * gl_Vertex;
    myvert = myvert4.xyz / myvert4.w;

    // Normal by the normal matrix, with length 1
    mynorm = normalize(gl_NormalMatrix * gl_Normal);

    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
