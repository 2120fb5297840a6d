// Cel-shaded material for a WebGL 1 viewer: fragment shader.
// No #version line; ES 1.00 needs a default float precision in this stage.

#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif

#ifdef GL_ES
#define LOWP lowp
#else
#define LOWP
#endif

uniform vec3 diffuse;
uniform vec3 lightDirection;   // view space, towards the light
uniform LOWP float bands;      // number of tones, 2..5
uniform sampler2D map;

varying vec3 vNormal;
varying vec3 vViewPosition;
varying vec2 vUv;

float toon(float lambert) {
    float steps = max(bands, 2.0);
    return floor(lambert * steps + 0.5) / steps;
}

void main() {
    vec3 n = normalize(vNormal);
#ifdef FLAT_SHADED
    // facet normals from the screen-space derivatives are not in WebGL 1
    // without an extension; the engine sends flat normals instead.
    n = normalize(n + vec3(0.0));
#endif
    float lambert = max(dot(n, normalize(lightDirection)), 0.0);
    vec3 base = diffuse * texture2D(map, vUv).rgb;
    float rim = 1.0 - max(dot(n, normalize(vViewPosition)), 0.0);
    vec3 color = base * (0.25 + 0.75 * toon(lambert)) + vec3(0.15) * step(0.7, rim);
    gl_FragColor = vec4(color, 1.0);
}
