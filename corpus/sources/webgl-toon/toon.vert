// Cel-shaded material for a WebGL 1 viewer: vertex shader.
// No #version line: WebGL 1 compiles this as GLSL ES 1.00.

#ifdef GL_ES
precision highp float;
#endif

attribute vec3 position;
attribute vec3 normal;
attribute vec2 uv;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;

varying vec3 vNormal;
varying vec3 vViewPosition;
varying vec2 vUv;

void main() {
    vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
    vViewPosition = -mvPosition.xyz / mvPosition.w;
    vNormal = normalize(normalMatrix * normal);
    vUv = uv;
    gl_Position = projectionMatrix * mvPosition;
}
