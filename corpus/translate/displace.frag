// displace.frag: texture with a bias.
#version 110

uniform sampler2D colourMap;

void main()
{
    gl_FragColor = texture2D(colourMap, gl_TexCoord[0].st, -0.5);
}
