// phong-light0.frag
// Lambert per fragment with light 0: the interpolated normal is normalized
// again, the Lambert cosine clamped at zero.

#version 110

varying vec3 myvert;
varying vec3 mynorm;

void main()
{
    vec3 n = normalize(mynorm);
    vec3 lightdir = normalize(gl_LightSource[0].position.xyz - myvert);
    float lambcos = max(0., dot(lightdir, n));
    gl_FragColor = lambcos * gl_Color;
}
