// dynamic_lights.vert: a loop over the lights (a dynamic index).
#version 120

uniform int lightCount;

void main()
{
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec4 colour = vec4(0.0);
    for (int i = 0; i < lightCount; ++i) {
        vec3 l = normalize(gl_LightSource[i].position.xyz);
        colour += gl_LightSource[i].diffuse * max(0.0, dot(n, l));
    }
    gl_FrontColor = colour;
    gl_Position = ftransform();
}
