// normal-by-modelview.vert
// Deliberately wrong (W003): the normal is transformed by the model-view
// matrix instead of the normal matrix.  Under a non-uniform scale the
// result is no longer perpendicular to the surface.

#version 110

varying vec3 myvert;
varying vec3 mynorm;

void main()
{
    vec4 myvert4 = gl_ModelViewMatrix * gl_Vertex;
    myvert = myvert4.xyz / myvert4.w;
    mynorm = normalize(vec3(gl_ModelViewMatrix * vec4(gl_Normal, 0.0)));
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
