// merge.vert: the vertex stage of a fragment stage given as two shaders.
varying vec3 normal;

void main()
{
    normal = gl_NormalMatrix * gl_Normal;
    gl_Position = ftransform();
}
