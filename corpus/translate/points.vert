// points.vert: point size from the point parameters.
#version 120

void main()
{
    gl_PointSize = clamp(gl_Point.size, gl_Point.sizeMin, gl_Point.sizeMax);
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
