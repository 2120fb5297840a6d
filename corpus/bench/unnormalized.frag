// unnormalized.frag
// Deliberately wrong (W004): the interpolated normal is used without
// normalizing it again; between the vertices it is shorter than 1.

#version 110

varying vec3 myvert;
varying vec3 mynorm;

void main()
{
    vec3 lightdir = normalize(gl_LightSource[0].position.xyz - myvert);
    float lambcos = max(0., dot(lightdir, mynorm));
    gl_FragColor = lambcos * gl_Color;
}
