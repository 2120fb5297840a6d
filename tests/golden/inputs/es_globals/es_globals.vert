// es_globals.vert
vec4 eye = gl_ModelViewMatrix * gl_Vertex;  // from built-in state: assigned first in main

void main()
{
    gl_FrontColor = gl_Color;
    gl_Position = gl_ProjectionMatrix * eye;
}
