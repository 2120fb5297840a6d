varying vec3 vUv;
uniform sampler2D tex;
void main() {
    gl_FragColor = texture2D(tex, vUv.xy);
}
