// Shared BRDF terms (Cook-Torrance with a GGX distribution), included by
// the material shaders.  Pure functions of vectors and numbers only: no
// built-in state, so every stage and every GLSL version can include it.
#ifndef LIB_BRDF_GLSL
#define LIB_BRDF_GLSL

const float PI = 3.14159265;

float distributionGGX(float nDotH, float roughness)
{
    float a = roughness * roughness;
    float a2 = a * a;
    float d = nDotH * nDotH * (a2 - 1.0) + 1.0;
    return a2 / max(PI * d * d, 1e-4);
}

float geometrySchlick(float nDotX, float roughness)
{
    float k = (roughness + 1.0) * (roughness + 1.0) / 8.0;
    return nDotX / (nDotX * (1.0 - k) + k);
}

vec3 fresnelSchlick(float cosTheta, vec3 f0)
{
    return f0 + (1.0 - f0) * pow(1.0 - cosTheta, 5.0);
}

vec3 cookTorrance(vec3 n, vec3 v, vec3 l, vec3 albedo, float roughness, float metallic)
{
    vec3 h = normalize(v + l);
    float nDotL = max(dot(n, l), 0.0);
    float nDotV = max(dot(n, v), 1e-3);
    float nDotH = max(dot(n, h), 0.0);
    vec3 f0 = mix(vec3(0.04), albedo, metallic);
    vec3 f = fresnelSchlick(max(dot(h, v), 0.0), f0);
    float g = geometrySchlick(nDotV, roughness) * geometrySchlick(nDotL, roughness);
    vec3 specular = distributionGGX(nDotH, roughness) * g * f / max(4.0 * nDotV * nDotL, 1e-3);
    vec3 diffuse = (1.0 - f) * (1.0 - metallic) * albedo / PI;
    return (diffuse + specular) * nDotL;
}

#endif
