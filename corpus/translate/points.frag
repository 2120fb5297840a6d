// points.frag: round points.
#version 120

void main()
{
    if (length(gl_PointCoord - 0.5) > 0.5)
        discard;
    gl_FragColor = gl_Color;
}
