// texgen.frag
#version 110

uniform sampler2D map;

void main()
{
    gl_FragColor = texture2D(map, gl_TexCoord[0].st);
}
