// ambient-clamped.frag
// Ambient plus Lambert diffuse per fragment, the cosine clamped at zero:
// a surface with the light below its horizon shows the ambient colour.

#version 110

varying vec3 myvert;
varying vec3 mynorm;

void main()
{
    vec3 n = normalize(mynorm);
    vec3 lightdir = normalize(gl_LightSource[0].position.xyz - myvert);
    float lambcos = max(0., dot(lightdir, n));
    gl_FragColor = vec4((0.2 + 0.8 * lambcos) * gl_Color.rgb, 1.0);
}
