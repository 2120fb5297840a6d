#version 300 es
// Skinned character, fragment stage.
//
// Per-fragment Blinn-Phong over a uniform array of light structs
// (directional, point and spot lights with a smooth range falloff and an
// inner/outer cone), normal mapping in the tangent frame the vertex stage
// built, parallax occlusion mapping of the height map (a linear search
// refined by a secant step), a wrapped diffuse term for skin, rim light,
// a hemispherical ambient with a reflection cube, the sun's shadow filtered
// by percentage-closer filtering on a Poisson disc, exponential height fog
// and a filmic tone curve.

precision highp float;
precision highp int;
precision highp sampler2DShadow;
layout(location = 0) out highp vec4 glx_FragColor;
vec4 glx_shadow2D(sampler2DShadow p0, vec3 p1)
{
    return vec4(vec3(texture(p0, p1)), 1.0);
}

const int MAX_LIGHTS = 8;
const int LIGHT_DIRECTIONAL = 0;
const int LIGHT_POINT = 1;
const int LIGHT_SPOT = 2;

const int PCF_TAPS = 12;
const int PARALLAX_MAX_STEPS = 24;
const int PARALLAX_MIN_STEPS = 8;

struct Light
{
    int type;
    vec3 position;        // world space; unused for directional lights
    vec3 direction;       // world space, the way the light travels
    vec3 color;
    float intensity;
    float range;
    float innerCone;      // cosines of the cone's half angles
    float outerCone;
    int castsShadow;
};

struct Material
{
    vec3 albedo;
    vec3 specular;
    float glossiness;     // 0..1, mapped to a Blinn-Phong exponent
    float wrap;           // diffuse wrap for skin, 0 for hard surfaces
    float rimStrength;
    float rimPower;
    float parallaxScale;
    float reflectivity;
    vec3 emissive;
};

uniform Light lights[MAX_LIGHTS];
uniform int lightCount;
uniform Material material;

uniform sampler2D albedoMap;
uniform sampler2D normalMap;
uniform sampler2D heightMap;
uniform sampler2D specularMap;          // r: specular, g: gloss, b: cavity
uniform sampler2D emissiveMap;
uniform samplerCube environmentMap;
uniform sampler2DShadow shadowMap;

uniform vec3 cameraPosition;
uniform vec2 shadowTexelSize;
uniform float shadowBias;
uniform vec3 skyColor;
uniform vec3 groundColor;
uniform vec3 fogColor;
uniform float fogDensity;
uniform float fogHeightFalloff;
uniform float exposure;

in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec3 vWorldTangent;
in vec3 vWorldBitangent;
in vec3 vTangentView;
in vec2 vTexCoord;
in vec4 vShadowCoord;
in float vViewDepth;

// The Poisson disc of the shadow filter, in texels.
vec2 poissonTap(int i)
{
    if (i == 0) return vec2(-0.942, -0.399);
    if (i == 1) return vec2(0.946, -0.769);
    if (i == 2) return vec2(-0.094, -0.929);
    if (i == 3) return vec2(0.345, 0.294);
    if (i == 4) return vec2(-0.916, 0.458);
    if (i == 5) return vec2(-0.815, -0.879);
    if (i == 6) return vec2(-0.383, 0.277);
    if (i == 7) return vec2(0.975, 0.756);
    if (i == 8) return vec2(0.443, -0.975);
    if (i == 9) return vec2(0.537, -0.474);
    if (i == 10) return vec2(-0.265, -0.419);
    return vec2(0.792, 0.191);
}

// ---------------------------------------------------------------------
// Surface
// ---------------------------------------------------------------------

struct Surface
{
    vec3 position;
    vec3 normal;
    vec3 view;
    vec3 albedo;
    vec3 specular;
    float shininess;
    float cavity;
    float alpha;
};

float heightAt(vec2 uv)
{
    return texture(heightMap, uv).r;
}

// Parallax occlusion mapping: march the view ray through the height field
// in tangent space, more steps at grazing angles, then intersect the last
// two samples' segment.
vec2 parallaxTexCoord(vec2 uv, vec3 tangentView)
{
    if (material.parallaxScale <= 0.0)
        return uv;
    vec3 v = normalize(tangentView);
    float steps = mix(float(PARALLAX_MAX_STEPS), float(PARALLAX_MIN_STEPS), abs(v.z));
    float layerDepth = 1.0 / steps;
    vec2 shift = v.xy / max(v.z, 0.05) * material.parallaxScale / steps;

    vec2 current = uv;
    float depth = 0.0;
    float surfaceDepth = 1.0 - heightAt(current);
    vec2 previous = current;
    float previousSurface = surfaceDepth;
    float previousDepth = depth;
    for (int i = 0; i < PARALLAX_MAX_STEPS; ++i) {
        if (float(i) >= steps || depth >= surfaceDepth)
            break;
        previous = current;
        previousSurface = surfaceDepth;
        previousDepth = depth;
        current -= shift;
        depth += layerDepth;
        surfaceDepth = 1.0 - heightAt(current);
    }
    // Secant refinement between the step above and the one below.
    float after = surfaceDepth - depth;
    float before = previousSurface - previousDepth;
    float denominator = after - before;
    float t = abs(denominator) > 1e-5 ? after / denominator : 0.0;
    return mix(current, previous, clamp(t, 0.0, 1.0));
}

vec3 mappedNormal(vec2 uv)
{
    vec3 n = normalize(vWorldNormal);
    vec3 t = normalize(vWorldTangent);
    vec3 b = normalize(vWorldBitangent);
    vec3 texel = texture(normalMap, uv).xyz * 2.0 - 1.0;
    // Two-channel compressed maps: rebuild z from x and y.
    texel.z = sqrt(max(1.0 - dot(texel.xy, texel.xy), 0.0));
    vec3 perturbed = texel.x * t + texel.y * b + texel.z * n;
    float len = length(perturbed);
    return len > 1e-4 ? perturbed / len : n;
}

// Glossiness 0..1 to a Blinn-Phong exponent 2..2048.
float shininessFromGloss(float gloss)
{
    return exp2(10.0 * gloss + 1.0);
}

Surface surfaceAt()
{
    vec2 uv = parallaxTexCoord(vTexCoord, vTangentView);
    vec4 albedo = texture(albedoMap, uv);
    vec4 spec = texture(specularMap, uv);

    Surface s;
    s.position = vWorldPosition;
    s.normal = mappedNormal(uv);
    s.view = normalize(cameraPosition - vWorldPosition);
    s.albedo = albedo.rgb * material.albedo;
    s.specular = spec.r * material.specular;
    s.shininess = shininessFromGloss(spec.g * material.glossiness);
    s.cavity = spec.b;
    s.alpha = albedo.a;
    return s;
}

// ---------------------------------------------------------------------
// Shadows
// ---------------------------------------------------------------------

float shadowTap(vec3 coordinate, vec2 offset)
{
    return glx_shadow2D(shadowMap, vec3(coordinate.xy + offset * shadowTexelSize, coordinate.z)).r;
}

// Percentage-closer filtering over a rotated Poisson disc: the rotation
// changes per pixel, trading banding for noise.
float sunShadow(vec3 normal, vec3 toLight)
{
    vec3 projected = vShadowCoord.xyz / vShadowCoord.w;
    vec3 coordinate = projected * 0.5 + 0.5;
    if (coordinate.x <= 0.0 || coordinate.x >= 1.0 || coordinate.y <= 0.0 || coordinate.y >= 1.0)
        return 1.0;
    float slope = 1.0 - max(dot(normal, toLight), 0.0);
    coordinate.z -= shadowBias * (1.0 + 4.0 * slope);

    float angle = fract(sin(dot(gl_FragCoord.xy, vec2(12.9898, 78.233))) * 43758.5453) * 6.2831853;
    float c = cos(angle);
    float s = sin(angle);
    mat2 rotation = mat2(c, s, -s, c);

    float lit = 0.0;
    for (int i = 0; i < PCF_TAPS; ++i)
        lit += shadowTap(coordinate, rotation * poissonTap(i) * 1.5);
    return lit / float(PCF_TAPS);
}

// ---------------------------------------------------------------------
// Lights
// ---------------------------------------------------------------------

// A windowed inverse-square falloff that reaches zero at the range.
float rangeFalloff(float distanceToLight, float range)
{
    float ratio = distanceToLight / max(range, 1e-4);
    float window = clamp(1.0 - ratio * ratio * ratio * ratio, 0.0, 1.0);
    return window * window / (distanceToLight * distanceToLight + 1.0);
}

float coneFalloff(Light light, vec3 toLight)
{
    float cosAngle = dot(-toLight, normalize(light.direction));
    return smoothstep(light.outerCone, light.innerCone, cosAngle);
}

// The unit vector towards the light and its attenuation at the surface.
vec3 lightVector(Light light, vec3 surfacePosition, out float attenuation)
{
    if (light.type == LIGHT_DIRECTIONAL) {
        attenuation = 1.0;
        return -normalize(light.direction);
    }
    vec3 toLight = light.position - surfacePosition;
    float d = length(toLight);
    vec3 l = toLight / max(d, 1e-4);
    attenuation = rangeFalloff(d, light.range);
    if (light.type == LIGHT_SPOT)
        attenuation *= coneFalloff(light, l);
    return l;
}

// Diffuse with wrap lighting: light reaches (wrap) past the terminator,
// the cheap stand-in for subsurface scattering on skin.
float wrappedDiffuse(vec3 n, vec3 l, float wrap)
{
    float nDotL = dot(n, l);
    return max((nDotL + wrap) / (1.0 + wrap), 0.0);
}

// Normalised Blinn-Phong: (n + 8) / 8pi keeps the highlight's energy as
// the exponent grows.
float blinnPhong(vec3 n, vec3 l, vec3 v, float shininess)
{
    vec3 h = normalize(l + v);
    float nDotH = max(dot(n, h), 0.0);
    return (shininess + 8.0) / 25.1327 * pow(nDotH, shininess);
}

vec3 shadeLight(Light light, Surface s, float shadow)
{
    float attenuation;
    vec3 l = lightVector(light, s.position, attenuation);
    if (attenuation <= 0.0)
        return vec3(0.0);
    float diffuse = wrappedDiffuse(s.normal, l, material.wrap);
    float nDotL = max(dot(s.normal, l), 0.0);
    float specular = nDotL > 0.0 ? blinnPhong(s.normal, l, s.view, s.shininess) * nDotL : 0.0;
    vec3 radiance = light.color * light.intensity * attenuation * shadow;
    return radiance * (s.albedo * diffuse + s.specular * specular * s.cavity);
}

vec3 directLighting(Surface s)
{
    vec3 sum = vec3(0.0);
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= lightCount)
            break;
        float shadow = 1.0;
        if (lights[i].castsShadow != 0 && lights[i].type == LIGHT_DIRECTIONAL)
            shadow = sunShadow(s.normal, -normalize(lights[i].direction));
        sum += shadeLight(lights[i], s, shadow);
    }
    return sum;
}

// ---------------------------------------------------------------------
// Ambient, rim, emission
// ---------------------------------------------------------------------

vec3 hemisphereAmbient(vec3 n)
{
    float up = n.y * 0.5 + 0.5;
    return mix(groundColor, skyColor, up);
}

vec3 environmentReflection(Surface s)
{
    vec3 r = reflect(-s.view, s.normal);
    float nDotV = max(dot(s.normal, s.view), 0.0);
    float fresnel = material.reflectivity + (1.0 - material.reflectivity) * pow(1.0 - nDotV, 5.0);
    return texture(environmentMap, r).rgb * s.specular * fresnel;
}

vec3 rimLight(Surface s)
{
    float nDotV = max(dot(s.normal, s.view), 0.0);
    return skyColor * material.rimStrength * pow(1.0 - nDotV, material.rimPower);
}

vec3 emission()
{
    return texture(emissiveMap, vTexCoord).rgb * material.emissive;
}

// ---------------------------------------------------------------------
// Fog and tone mapping
// ---------------------------------------------------------------------

// Exponential fog whose density falls off with height: the integral of
// density * exp(-falloff * y) along the view ray.
vec3 applyHeightFog(vec3 color, vec3 position)
{
    float distanceToCamera = vViewDepth;
    float deltaY = position.y - cameraPosition.y;
    float integral = fogDensity * distanceToCamera;
    if (abs(deltaY) > 1e-3 && fogHeightFalloff > 0.0) {
        float k = fogHeightFalloff * deltaY;
        integral *= (1.0 - exp(-k)) / k;
    }
    integral *= exp(-fogHeightFalloff * cameraPosition.y);
    float transmittance = exp(-max(integral, 0.0));
    return mix(fogColor, color, transmittance);
}

// A filmic curve: a rational fit of the ACES reference tone curve.
vec3 toneMap(vec3 color)
{
    vec3 x = color * exposure;
    vec3 mapped = (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
    return clamp(mapped, 0.0, 1.0);
}

vec3 linearToGamma(vec3 color)
{
    return pow(color, vec3(1.0 / 2.2));
}

void main()
{
    Surface s = surfaceAt();
    if (s.alpha < 0.5)
        discard;

    vec3 color = directLighting(s);
    color += hemisphereAmbient(s.normal) * s.albedo * s.cavity;
    color += environmentReflection(s);
    color += rimLight(s);
    color += emission();

    color = applyHeightFog(color, s.position);
    glx_FragColor = vec4(linearToGamma(toneMap(color)), 1.0);
}
