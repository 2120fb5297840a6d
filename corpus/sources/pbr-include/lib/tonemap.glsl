// Tone mapping and output encoding shared by every material.
#ifndef LIB_TONEMAP_GLSL
#define LIB_TONEMAP_GLSL

// Reinhard on luminance keeps the hue of bright highlights.
vec3 tonemapReinhard(vec3 color, float exposure)
{
    vec3 c = color * exposure;
    float luminance = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    return c / (1.0 + luminance);
}

vec3 linearToSrgb(vec3 c)
{
    return pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2));
}

#endif
