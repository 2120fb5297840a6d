// flat.vert
// Flat shading: the lecture's per-vertex Lambert program fed with facet
// normals.  "Compute a normal for each facet (i.e., polygon making up a
// surface) and use these for lighting computations" -- the application
// sends every triangle's own normal with each of its three vertices
// (gl_Normal is the facet normal, duplicated per vertex), so all three
// corners of a facet are lit with one normal.

#version 110

void main()
{
    // Vertex position in camera coordinates, out of homogeneous form
    vec4 myvert4 = gl_ModelViewMatrix * gl_Vertex;
    vec3 myvert = myvert4.xyz / myvert4.w;

    // The facet normal, by the normal matrix, with length 1
    vec3 facetnorm = normalize(gl_NormalMatrix * gl_Normal);

    // Light position in camera coordinates (light 0)
    vec3 lightpos = gl_LightSource[0].position.xyz;
    vec3 lightdir = normalize(lightpos - myvert);

    // Lambert cosine, or 0 if the light is below the horizon
    float lambcos = max(0., dot(lightdir, facetnorm));

    gl_FrontColor = lambcos * gl_Color;
    gl_Position = ftransform();
}
