struct Light { vec3 position; vec3 color; };
uniform Light light;
void main() {
    gl_FrontColor = vec4(light.color, 1.0);
    gl_Position = ftransform();
}
