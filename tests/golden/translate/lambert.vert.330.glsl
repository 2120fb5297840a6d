// lambert.vert
// Per-vertex lighting with the Lambertian illumination model.
// The light sits at (-1, 2, 3) in camera coordinates; the colour computed
// here is interpolated across each polygon (smooth shading).

#version 330 core
uniform mat4 glx_ModelViewMatrix;
uniform mat3 glx_NormalMatrix;
uniform mat4 glx_ModelViewProjectionMatrix;
layout(location = 0) in vec4 glx_Vertex;
layout(location = 2) in vec3 glx_Normal;
layout(location = 3) in vec4 glx_Color;
out vec4 glx_FrontColor;

void glx_main()
{
    // Compute vertex position in camera coordinates
    vec4 myvert4 = glx_ModelViewMatrix * glx_Vertex;
    vec3 myvert = myvert4.xyz / myvert4.w;

    // Transform normal vector and ensure it has length 1
    vec3 mynorm = normalize(glx_NormalMatrix * glx_Normal);

    // Compute light-source direction (unit vector)
    vec3 lightpos = vec3(-1., 2., 3.);  // Light position, cam coords
    vec3 lightdir = normalize(lightpos - myvert);

    // Compute Lambert cosine (or 0 if this is negative)
    float lambcos = max(0., dot(lightdir, mynorm));

    // Apply Lambertian illumination model
    glx_FrontColor = lambcos * glx_Color;

    // Do the standard vertex transformation
    gl_Position = glx_ModelViewProjectionMatrix * glx_Vertex;
}

void main()
{
    glx_main();
    glx_FrontColor = clamp(glx_FrontColor, 0.0, 1.0);
}
