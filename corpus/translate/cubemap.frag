// cubemap.frag: an environment lookup.
#version 110

uniform samplerCube environment;
varying vec3 reflected;

void main()
{
    gl_FragColor = textureCube(environment, reflected);
}
