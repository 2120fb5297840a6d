// ambient-unclamped.frag
// Deliberately wrong (W005): the Lambert cosine is not clamped, so where
// the light is below the horizon the negative diffuse term cancels the
// ambient one.

#version 110

varying vec3 myvert;
varying vec3 mynorm;

void main()
{
    vec3 n = normalize(mynorm);
    vec3 lightdir = normalize(gl_LightSource[0].position.xyz - myvert);
    float lambcos = dot(lightdir, n);
    gl_FragColor = vec4((0.2 + 0.8 * lambcos) * gl_Color.rgb, 1.0);
}
