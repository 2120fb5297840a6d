// collisions.frag: a sampler named `texture`.
#version 110

uniform sampler2D texture;
varying vec2 smooth;

void main()
{
    float flat = 0.5;
    gl_FragColor = texture2D(texture, smooth) * flat;
}
