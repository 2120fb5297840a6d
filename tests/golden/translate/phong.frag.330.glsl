// phong.frag: one light (light 0), front material.
#version 330 core
uniform vec4 glx_LightSource0_position;
uniform vec4 glx_LightSource0_ambient;
uniform vec4 glx_LightSource0_diffuse;
uniform vec4 glx_LightSource0_specular;
uniform float glx_FrontMaterial_shininess;
uniform vec4 glx_FrontMaterial_ambient;
uniform vec4 glx_FrontMaterial_diffuse;
uniform vec4 glx_FrontMaterial_specular;
layout(location = 0) out vec4 glx_FragColor;

in vec3 normal;
in vec3 eyePos;

void main()
{
    vec3 n = normalize(normal);
    vec3 l = normalize(glx_LightSource0_position.xyz - eyePos);
    vec3 v = normalize(-eyePos);
    vec3 h = normalize(l + v);
    float diffuse = max(0.0, dot(n, l));
    float specular = pow(max(0.0, dot(n, h)), glx_FrontMaterial_shininess);
    glx_FragColor = glx_FrontMaterial_ambient * glx_LightSource0_ambient
                 + glx_FrontMaterial_diffuse * glx_LightSource0_diffuse * diffuse
                 + glx_FrontMaterial_specular * glx_LightSource0_specular * specular;
}
