uniform vec4 tint;
void main() {
    gl_FrontColor = tint;
    gl_Position = ftransform();
}
