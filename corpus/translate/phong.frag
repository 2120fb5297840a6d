// phong.frag: one light (light 0), front material.
#version 120

varying vec3 normal;
varying vec3 eyePos;

void main()
{
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz - eyePos);
    vec3 v = normalize(-eyePos);
    vec3 h = normalize(l + v);
    float diffuse = max(0.0, dot(n, l));
    float specular = pow(max(0.0, dot(n, h)), gl_FrontMaterial.shininess);
    gl_FragColor = gl_FrontMaterial.ambient * gl_LightSource[0].ambient
                 + gl_FrontMaterial.diffuse * gl_LightSource[0].diffuse * diffuse
                 + gl_FrontMaterial.specular * gl_LightSource[0].specular * specular;
}
