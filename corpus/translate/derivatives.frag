// derivatives.frag: WebGL 1 with OES_standard_derivatives (core in ES 3.00).
#version 100
#extension GL_OES_standard_derivatives : enable
precision mediump float;

varying vec2 vUv;

void main()
{
    vec2 grid = abs(fract(vUv * 10.0 - 0.5) - 0.5) / fwidth(vUv * 10.0);
    float line = min(grid.x, grid.y);
    gl_FragColor = vec4(vec3(1.0 - min(line, 1.0)), 1.0);
}
