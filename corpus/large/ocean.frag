// Ocean surface, fragment stage (WebGL 1, GLSL ES 1.00).
//
// The look of the water from what the vertex stage sends: the interpolated
// Gerstner normal perturbed by two scrolling detail maps; Fresnel-weighted
// reflection (a planar reflection texture, the sky cube beyond its edge)
// and refraction (the scene behind the water, offset by the normal and
// tinted by the absorption of the water column, read from a depth texture
// packed in RGBA8 because WebGL 1 has no depth-texture sampling without
// an extension); subsurface light through the crests; foam where the
// waves fold, on crests and at the shore; the sun's specular glint; and
// distance fog that matches the sky at the horizon.
#version 100

#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif

const float PI = 3.14159265;
const int FOAM_OCTAVES = 3;
const float WATER_IOR = 1.333;

uniform sampler2D uNormalMap;
uniform sampler2D uReflectionMap;       // the scene mirrored in the sea plane
uniform sampler2D uRefractionMap;       // the scene behind the water
uniform sampler2D uSceneDepth;          // RGBA8-packed linear depth of that scene
uniform sampler2D uFoamMap;
uniform samplerCube uSkyCube;

uniform vec3 uCameraPosition;
uniform vec3 uSunDirection;             // towards the sun
uniform vec3 uSunColor;
uniform float uSunShininess;
uniform vec3 uShallowColor;
uniform vec3 uDeepColor;
uniform vec3 uAbsorption;               // per-metre extinction of red, green, blue
uniform float uNormalStrength;
uniform float uDistortion;
uniform float uFoamThreshold;
uniform vec3 uFogColor;
uniform float uFogDensity;
uniform vec2 uViewportSize;
uniform float uCameraFar;
uniform float uTime;

varying vec3 vWorldPosition;
varying vec3 vNormal;
varying vec2 vDetailUv0;
varying vec2 vDetailUv1;
varying float vFoldFoam;
varying float vCrestHeight;
varying float vViewDistance;
varying float vEdgeFade;

// ---------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------

float saturate(float x)
{
    return clamp(x, 0.0, 1.0);
}

// The depth packed into four 8-bit channels by the depth pre-pass,
// in [0, 1) of the far distance.
float unpackDepth(vec4 rgba)
{
    const vec4 shifts = vec4(1.0, 1.0 / 255.0, 1.0 / 65025.0, 1.0 / 16581375.0);
    return dot(rgba, shifts);
}

vec2 screenUv()
{
    return gl_FragCoord.xy / uViewportSize;
}

// Schlick's approximation of the Fresnel reflectance of water seen from air.
float fresnel(float cosTheta)
{
    float f0 = (WATER_IOR - 1.0) / (WATER_IOR + 1.0);
    f0 *= f0;
    float m = 1.0 - saturate(cosTheta);
    float m2 = m * m;
    return f0 + (1.0 - f0) * m2 * m2 * m;
}

// ---------------------------------------------------------------------
// Normal
// ---------------------------------------------------------------------

vec3 detailNormal(vec2 uv)
{
    vec3 n = texture2D(uNormalMap, uv).xzy * 2.0 - 1.0;
    return n;
}

// The detail maps live in the horizontal plane: their xz tilt the
// geometric normal.  Far away they average out and only add noise.
vec3 waterNormal()
{
    vec3 base = normalize(vNormal);
    vec3 detail = detailNormal(vDetailUv0) + detailNormal(vDetailUv1);
    float strength = uNormalStrength / (1.0 + vViewDistance * 0.01);
    vec3 n = base + vec3(detail.x, 0.0, detail.z) * strength;
    float len = length(n);
    return len > 1e-4 ? n / len : vec3(0.0, 1.0, 0.0);
}

// ---------------------------------------------------------------------
// Reflection and refraction
// ---------------------------------------------------------------------

vec3 skyColor(vec3 direction)
{
    vec3 d = direction;
    d.y = abs(d.y);
    return textureCube(uSkyCube, d).rgb;
}

// The planar reflection, offset by the normal's tilt; where the offset
// leaves the texture the sky cube takes over.
vec3 reflectionColor(vec3 n, vec3 view, vec2 uv)
{
    vec2 offset = n.xz * uDistortion;
    vec2 reflectedUv = vec2(uv.x, 1.0 - uv.y) + offset;
    vec3 reflected = reflect(-view, n);
    vec3 sky = skyColor(reflected);
    vec2 edge = min(reflectedUv, 1.0 - reflectedUv);
    float inside = saturate(min(edge.x, edge.y) * 20.0);
    vec3 planar = texture2D(uReflectionMap, clamp(reflectedUv, 0.0, 1.0)).rgb;
    return mix(sky, planar, inside);
}

float waterColumn(vec2 uv)
{
    float sceneDepth = unpackDepth(texture2D(uSceneDepth, uv)) * uCameraFar;
    return max(sceneDepth - vViewDistance, 0.0);
}

// Light through the water column loses red first, then green: Beer's law.
vec3 absorb(vec3 color, float thickness)
{
    vec3 transmittance = exp(-uAbsorption * thickness);
    vec3 scattered = mix(uDeepColor, uShallowColor, transmittance.g);
    return color * transmittance + scattered * (1.0 - transmittance);
}

vec3 refractionColor(vec3 n, vec2 uv, out float thickness)
{
    // Offset less in shallow water, where the refracted ray is short; the
    // unoffset depth decides how short.
    float column = waterColumn(uv);
    vec2 offset = n.xz * uDistortion * saturate(column * 0.5);
    vec2 refractedUv = clamp(uv + offset, 0.0, 1.0);
    thickness = waterColumn(refractedUv);
    // An offset that lands on geometry in front of the water samples the
    // wrong object: fall back to the straight-through sample.
    if (thickness <= 0.0) {
        refractedUv = uv;
        thickness = column;
    }
    vec3 behind = texture2D(uRefractionMap, refractedUv).rgb;
    return absorb(behind, thickness);
}

// ---------------------------------------------------------------------
// Subsurface light and the sun
// ---------------------------------------------------------------------

// Sun light scattered through thin crests, seen when looking towards the
// sun: strongest on high, steep parts of the wave.
vec3 subsurface(vec3 n, vec3 view)
{
    float towardsSun = saturate(dot(-view, uSunDirection));
    float crest = saturate(vCrestHeight * 0.5 + 0.3);
    float thinness = pow(saturate(1.0 - n.y), 1.5);
    return uShallowColor * uSunColor * towardsSun * towardsSun * crest * (0.4 + thinness);
}

vec3 sunGlint(vec3 n, vec3 view)
{
    vec3 h = normalize(uSunDirection + view);
    float nDotH = saturate(dot(n, h));
    float nDotL = saturate(dot(n, uSunDirection));
    float normalisation = (uSunShininess + 2.0) / (2.0 * PI);
    return uSunColor * normalisation * pow(nDotH, uSunShininess) * nDotL;
}

// ---------------------------------------------------------------------
// Foam
// ---------------------------------------------------------------------

// Foam texture at a few scales, drifting: breaks the repetition of one
// tile and lets the foam seem to dissolve.
float foamPattern(vec2 p)
{
    float value = 0.0;
    float weight = 0.5;
    float scale = 0.08;
    for (int i = 0; i < FOAM_OCTAVES; ++i) {
        vec2 drift = vec2(uTime * 0.02 * float(i + 1), -uTime * 0.015);
        value += weight * texture2D(uFoamMap, p * scale + drift).r;
        weight *= 0.5;
        scale *= 2.3;
    }
    return value / 0.875;
}

float foamAmount(float thickness)
{
    float fold = smoothstep(uFoamThreshold, 1.0, vFoldFoam);
    float crest = smoothstep(0.6, 1.2, vCrestHeight) * 0.5;
    float shore = 1.0 - smoothstep(0.0, 1.5, thickness);
    float coverage = saturate(fold + crest + shore);
    float pattern = foamPattern(vWorldPosition.xz);
    return saturate(coverage * 1.4 - (1.0 - pattern));
}

// ---------------------------------------------------------------------
// Fog
// ---------------------------------------------------------------------

vec3 applyFog(vec3 color, vec3 view)
{
    float f = exp(-uFogDensity * uFogDensity * vViewDistance * vViewDistance);
    vec3 horizon = mix(uFogColor, skyColor(-view), 0.5);
    return mix(horizon, color, saturate(f));
}

void main()
{
    vec3 toCamera = uCameraPosition - vWorldPosition;
    vec3 view = normalize(toCamera);
    vec3 n = waterNormal();
    // At grazing angles the detail maps can tilt the normal away from the
    // viewer: mirror it back about the plane facing the eye.
    if (dot(n, view) < 0.0)
        n = normalize(n - 2.0 * dot(n, view) * view);

    vec2 uv = screenUv();
    float thickness;
    vec3 refracted = refractionColor(n, uv, thickness);
    vec3 reflected = reflectionColor(n, view, uv);
    float f = fresnel(dot(n, view));

    vec3 color = mix(refracted, reflected, f);
    color += subsurface(n, view);
    color += sunGlint(n, view) * (1.0 - f * 0.5);

    float foam = foamAmount(thickness);
    vec3 foamColor = vec3(0.9, 0.95, 1.0) * (0.3 + 0.7 * saturate(dot(n, uSunDirection)));
    color = mix(color, foamColor, foam);

    color = applyFog(color, view);
    float alpha = saturate(thickness * 2.0) * vEdgeFade;
    gl_FragColor = vec4(color, alpha);
}
