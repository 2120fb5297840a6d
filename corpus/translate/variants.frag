// variants.frag: the inactive branch uses a lookup that is respelled too.
#version 110

uniform sampler2D map;
varying vec3 n;

void main()
{
#ifdef USE_MAP
    gl_FragColor = texture2D(map, n.xy);
#else
    gl_FragColor = vec4(normalize(n) * 0.5 + 0.5, 1.0);
#endif
}
