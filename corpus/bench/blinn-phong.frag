// blinn-phong.frag
// Lambert diffuse plus a Blinn-Phong specular highlight, per fragment:
// half vector H = normalize(L + V), specular = pow(max(0., dot(N, H)), shininess),
// and no highlight where the light is below the horizon.

#version 110

uniform float shininess;

varying vec3 myvert;
varying vec3 mynorm;

void main()
{
    vec3 n = normalize(mynorm);
    vec3 lightdir = normalize(gl_LightSource[0].position.xyz - myvert);
    vec3 viewdir = normalize(-myvert);
    vec3 halfway = normalize(lightdir + viewdir);

    float lambcos = max(0., dot(lightdir, n));
    float spec = 0.;
    if (lambcos > 0.)
        spec = pow(max(0., dot(n, halfway)), shininess);

    gl_FragColor = vec4(lambcos * gl_Color.rgb + spec * gl_LightSource[0].specular.rgb * 0.5, 1.0);
}
