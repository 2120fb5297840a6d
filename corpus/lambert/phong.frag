// phong.frag
// Lambertian lighting per fragment.  The interpolated normal is not unit
// length any more, so it is normalized again here.

#version 110

varying vec3 myvert;
varying vec3 mynorm;

vec3 unitNormal()
{
    return normalize(mynorm);
}

float lambert(vec3 lightdir, vec3 normal)
{
    return max(0., dot(lightdir, normal));
}

void main()
{
    vec3 lightpos = vec3(-1., 2., 3.);  // Light position, cam coords
    vec3 lightdir = normalize(lightpos - myvert);
    vec3 n = unitNormal();

    float lambcos = lambert(lightdir, n);
    gl_FragColor = lambcos * gl_Color;
}
