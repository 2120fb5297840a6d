struct Light { vec4 position; vec3 color; };
uniform Light light;
void main() {
    gl_FragColor = vec4(light.color, 1.0) * gl_Color;
}
