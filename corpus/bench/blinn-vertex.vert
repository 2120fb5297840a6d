// blinn-vertex.vert
// The same Blinn-Phong model lit per vertex (Gouraud): the highlight is
// computed at the vertices only and its colour interpolated, so a highlight
// falling between vertices is lost on a coarse mesh.

#version 110

uniform float shininess;

void main()
{
    vec4 myvert4 = gl_ModelViewMatrix * gl_Vertex;
    vec3 myvert = myvert4.xyz / myvert4.w;
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 lightdir = normalize(gl_LightSource[0].position.xyz - myvert);
    vec3 viewdir = normalize(-myvert);
    vec3 halfway = normalize(lightdir + viewdir);

    float lambcos = max(0., dot(lightdir, n));
    float spec = 0.;
    if (lambcos > 0.)
        spec = pow(max(0., dot(n, halfway)), shininess);

    gl_FrontColor = vec4(lambcos * gl_Color.rgb + spec * gl_LightSource[0].specular.rgb * 0.5, 1.0);
    gl_Position = ftransform();
}
