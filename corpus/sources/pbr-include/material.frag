#version 120
#extension GL_GOOGLE_include_directive : require
// Physically based material, fragment stage.  The BRDF and the tone
// mapping are shared with the other materials through includes.
#include "lib/brdf.glsl"
#include "lib/tonemap.glsl"

uniform float roughness;    // 0.05 .. 1
uniform float metallic;     // 0 .. 1
uniform float exposure;
#ifdef USE_OCCLUSION_MAP
uniform sampler2D occlusionMap;   // baked ambient occlusion, screen space
uniform vec2 viewportSize;
#endif

varying vec3 eyePosition;
varying vec3 eyeNormal;

void main()
{
    vec3 n = normalize(eyeNormal);
    vec3 v = normalize(-eyePosition);
    vec4 light = gl_LightSource[0].position;
    vec3 l = normalize(light.w == 0.0 ? light.xyz : light.xyz / light.w - eyePosition);
    vec3 albedo = gl_Color.rgb;  // the vertex colour, as the material system binds it
    vec3 radiance = gl_LightSource[0].diffuse.rgb * PI;
    vec3 color = cookTorrance(n, v, l, albedo, clamp(roughness, 0.05, 1.0), clamp(metallic, 0.0, 1.0)) * radiance;
    vec3 ambient = gl_LightModel.ambient.rgb * albedo;
#ifdef USE_OCCLUSION_MAP
    ambient *= texture2D(occlusionMap, gl_FragCoord.xy / viewportSize).r;
#endif
    color = tonemapReinhard(color + ambient, max(exposure, 0.0));
    gl_FragColor = vec4(linearToSrgb(color), 1.0);
}
