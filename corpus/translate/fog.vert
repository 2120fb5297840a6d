// fog.vert: fog coordinate from the eye-space depth or the attribute.
#version 110

uniform bool useFogCoord;

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    gl_FogFragCoord = useFogCoord ? gl_FogCoord : abs(eye.z);
    gl_FrontColor = gl_Color;
    gl_Position = gl_ProjectionMatrix * eye;
}
