// collisions.vert: names that are keywords or built-ins in GLSL 3.30.
#version 330 core

layout(location = 0) in vec4 position;
layout(location = 1) in vec2 sample;
out vec2 glx_smooth;

float glx_round(float x)
{
    return floor(x + 0.5);
}

void main()
{
    glx_smooth = vec2(glx_round(sample.x), sample.y);
    gl_Position = position;
}
