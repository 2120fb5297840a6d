// lambert-light0.vert
// The lecture's per-vertex Lambert program with the light read from
// light 0 (gl_LightSource[0].position, camera coordinates) instead of the
// constant (-1, 2, 3), so a scene can move the light.

#version 110

void main()
{
    vec4 myvert4 = gl_ModelViewMatrix * gl_Vertex;
    vec3 myvert = myvert4.xyz / myvert4.w;
    vec3 mynorm = normalize(gl_NormalMatrix * gl_Normal);
    vec3 lightdir = normalize(gl_LightSource[0].position.xyz - myvert);
    float lambcos = max(0., dot(lightdir, mynorm));
    gl_FrontColor = lambcos * gl_Color;
    gl_Position = ftransform();
}
