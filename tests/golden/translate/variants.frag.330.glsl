// variants.frag: the inactive branch uses a lookup that is respelled too.
#version 330 core
layout(location = 0) out vec4 glx_FragColor;

uniform sampler2D map;
in vec3 n;

void main()
{
#ifdef USE_MAP
    glx_FragColor = texture(map, n.xy);
#else
    glx_FragColor = vec4(normalize(n) * 0.5 + 0.5, 1.0);
#endif
}
