// webgl.frag: precision, a sampler, gl_FragColor.
#version 100
precision mediump float;

uniform sampler2D uImage;
varying vec2 vTexCoord;

void main()
{
    gl_FragColor = texture2D(uImage, vTexCoord);
}
