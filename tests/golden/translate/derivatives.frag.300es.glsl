#version 300 es
// derivatives.frag: WebGL 1 with OES_standard_derivatives (core in ES 3.00).

precision highp float;
precision highp int;
layout(location = 0) out mediump vec4 glx_FragColor;

precision mediump float;

in vec2 vUv;

void main()
{
    vec2 grid = abs(fract(vUv * 10.0 - 0.5) - 0.5) / fwidth(vUv * 10.0);
    float line = min(grid.x, grid.y);
    glx_FragColor = vec4(vec3(1.0 - min(line, 1.0)), 1.0);
}
