// secondary.frag: colour sum as in fixed function.
#version 110

void main()
{
    gl_FragColor = vec4(gl_Color.rgb + gl_SecondaryColor.rgb, gl_Color.a);
}
