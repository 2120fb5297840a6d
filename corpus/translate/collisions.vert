// collisions.vert: names that are keywords or built-ins in GLSL 3.30.
#version 110

attribute vec4 position;
attribute vec2 sample;
varying vec2 smooth;

float round(float x)
{
    return floor(x + 0.5);
}

void main()
{
    smooth = vec2(round(sample.x), sample.y);
    gl_Position = position;
}
