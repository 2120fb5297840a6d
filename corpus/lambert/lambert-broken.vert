// lambert-broken.vert
// A deliberately broken copy of lambert.vert: each lecture mistake the
// lecture rules know, once.  Do not use it as an example.

#version 110

uniform float ambient;      // W006: never read
uniform vec3 lightColor;    // W006: read only by a function main never calls
uniform bool twoSided;      // W007: set with glUniform1i

varying vec4 eyePosition;   // W001: a position passed as a vec4

vec3 tint(vec3 c)
{
    return c * lightColor;
}

void main()
{
    // W002: the homogeneous position's .xyz without dividing by .w
    vec4 myvert4 = gl_ModelViewMatrix * gl_Vertex;
    vec3 myvert = myvert4.xyz;
    eyePosition = myvert4;

    // W003: the normal transformed by the model-view matrix
    vec3 mynorm = vec3(gl_ModelViewMatrix * vec4(gl_Normal, 0.0));

    vec3 lightpos = vec3(-1., 2., 3.);
    vec3 lightdir = lightpos - myvert;

    // W004 (both operands) and W005: not normalized, not clamped
    float lambcos = dot(lightdir, mynorm);
    if (twoSided)
        lambcos = -lambcos;

    gl_FrontColor = lambcos * gl_Color;
    gl_Position = ftransform();
}
