// lambert.vert
// Per-vertex lighting with the Lambertian illumination model.
// The light sits at (-1, 2, 3) in camera coordinates; the colour computed
// here is interpolated across each polygon (smooth shading).

#version 110

void main()
{
    // Compute vertex position in camera coordinates
    vec4 myvert4 = gl_ModelViewMatrix * gl_Vertex;
    vec3 myvert = myvert4.xyz / myvert4.w;

    // Transform normal vector and ensure it has length 1
    vec3 mynorm = normalize(gl_NormalMatrix * gl_Normal);

    // Compute light-source direction (unit vector)
    vec3 lightpos = vec3(-1., 2., 3.);  // Light position, cam coords
    vec3 lightdir = normalize(lightpos - myvert);

    // Compute Lambert cosine (or 0 if this is negative)
    float lambcos = max(0., dot(lightdir, mynorm));

    // Apply Lambertian illumination model
    gl_FrontColor = lambcos * gl_Color;

    // Do the standard vertex transformation
    gl_Position = ftransform();
}
