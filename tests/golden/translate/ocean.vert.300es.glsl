#version 300 es
// Ocean surface, vertex stage (WebGL 1, GLSL ES 1.00).
//
// A projected grid displaced by a sum of Gerstner (trochoidal) waves: each
// wave moves the vertex horizontally towards its crest as well as up, so
// crests sharpen and troughs flatten.  The analytic partial derivatives of
// the same sum give the surface normal and the Jacobian of the horizontal
// displacement, whose determinant drops below one where the waves fold:
// the fragment stage turns that into foam.  A second, swell band of long
// waves is evaluated with fewer terms far from the camera.
//
// GLSL ES 1.00 (Appendix A of its specification) only guarantees loops
// with constant bounds, so the loops run to MAX_WAVES and stop early at
// the wave count the application sets.


precision highp float;

const int MAX_WAVES = 12;
const int SWELL_WAVES = 4;
const float PI = 3.14159265;
const float GRAVITY = 9.81;

struct Wave
{
    vec2 direction;     // unit vector, the way the wave travels
    float amplitude;
    float wavelength;
    float steepness;    // Q of the Gerstner formula, 0..1
    float phase;
};

layout(location = 0) in vec2 aGridPosition;       // the grid in world xz, camera-relative
layout(location = 1) in float aEdgeFade;          // 0 at the grid's skirt, 1 inside

uniform mat4 uViewProjection;
uniform vec3 uCameraPosition;
uniform float uTime;
uniform Wave uWaves[MAX_WAVES];
uniform int uWaveCount;
uniform vec2 uSwellDirection;
uniform float uSwellAmplitude;
uniform float uSwellWavelength;
uniform float uLodDistance;         // beyond it the short waves fade out
uniform float uSeaLevel;
uniform vec2 uDetailScroll;

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vDetailUv0;
out vec2 vDetailUv1;
out float vFoldFoam;
out float vCrestHeight;
out float vViewDistance;
out float vEdgeFade;

// Sum of the displacement and its derivatives over every wave.
struct WaveSum
{
    vec3 offset;        // horizontal (xz) and vertical (y) displacement
    vec3 tangentX;      // d position / dx
    vec3 tangentZ;      // d position / dz
};

WaveSum emptySum()
{
    WaveSum sum;
    sum.offset = vec3(0.0);
    sum.tangentX = vec3(1.0, 0.0, 0.0);
    sum.tangentZ = vec3(0.0, 0.0, 1.0);
    return sum;
}

// The dispersion relation of deep water: omega = sqrt(g k).
float angularFrequency(float wavenumber)
{
    return sqrt(GRAVITY * wavenumber);
}

// One Gerstner wave added to the sum at horizontal position p, its
// amplitude scaled by lod (0 removes it, 1 keeps it whole).
WaveSum addGerstnerWave(WaveSum sum, vec2 p, vec2 direction, float amplitude, float wavelength,
                        float steepness, float phase, int waveCount, float lod)
{
    float k = 2.0 * PI / max(wavelength, 0.01);
    float omega = angularFrequency(k);
    float a = amplitude * lod;
    // Q / (k A n) keeps the loops of the sum from overlapping.
    float q = steepness / max(k * a * float(waveCount), 1e-4);
    q = min(q, 1.0 / max(k * a, 1e-4));

    float theta = k * dot(direction, p) - omega * uTime + phase;
    float c = cos(theta);
    float s = sin(theta);

    sum.offset.x += q * a * direction.x * c;
    sum.offset.z += q * a * direction.y * c;
    sum.offset.y += a * s;

    float wa = k * a;
    sum.tangentX.x -= q * direction.x * direction.x * wa * s;
    sum.tangentX.z -= q * direction.x * direction.y * wa * s;
    sum.tangentX.y += direction.x * wa * c;
    sum.tangentZ.x -= q * direction.x * direction.y * wa * s;
    sum.tangentZ.z -= q * direction.y * direction.y * wa * s;
    sum.tangentZ.y += direction.y * wa * c;
    return sum;
}

// Rotate a unit vector by a fixed angle: the swell's extra directions.
vec2 rotateDirection(vec2 d, float angle)
{
    float c = cos(angle);
    float s = sin(angle);
    return vec2(c * d.x - s * d.y, s * d.x + c * d.y);
}

// How much of a wave of this wavelength survives at this distance: short
// waves are smaller than a grid cell far away and only alias there.
float waveLod(float wavelength, float distanceToCamera)
{
    float cutoff = uLodDistance * wavelength / 8.0;
    return 1.0 - smoothstep(cutoff * 0.5, cutoff, distanceToCamera);
}

WaveSum windWaves(WaveSum sum, vec2 p, float distanceToCamera)
{
    int count = uWaveCount;
    if (count > MAX_WAVES)
        count = MAX_WAVES;
    for (int i = 0; i < MAX_WAVES; ++i) {
        if (i >= count)
            break;
        Wave w = uWaves[i];
        float lod = waveLod(w.wavelength, distanceToCamera);
        if (lod <= 0.0)
            continue;
        sum = addGerstnerWave(sum, p, w.direction, w.amplitude, w.wavelength, w.steepness, w.phase,
                              count, lod);
    }
    return sum;
}

// The swell: long waves from a distant storm, a fan of directions around
// the main one, each shorter and smaller than the previous.
WaveSum swell(WaveSum sum, vec2 p)
{
    float amplitude = uSwellAmplitude;
    float wavelength = uSwellWavelength;
    for (int i = 0; i < SWELL_WAVES; ++i) {
        float spread = (float(i) - 1.5) * 0.35;
        vec2 direction = rotateDirection(uSwellDirection, spread);
        sum = addGerstnerWave(sum, p, direction, amplitude, wavelength, 0.3, float(i) * 1.7,
                              SWELL_WAVES, 1.0);
        amplitude *= 0.6;
        wavelength *= 0.7;
    }
    return sum;
}

// The determinant of the Jacobian of the horizontal mapping p -> p + D(p):
// below one the surface compresses, below zero it folds over itself.
float jacobianDeterminant(WaveSum sum)
{
    float jxx = sum.tangentX.x;
    float jzz = sum.tangentZ.z;
    float jxz = sum.tangentX.z;
    float jzx = sum.tangentZ.x;
    return jxx * jzz - jxz * jzx;
}

vec3 surfaceNormal(WaveSum sum)
{
    vec3 n = cross(sum.tangentZ, sum.tangentX);
    float len = length(n);
    return len > 1e-5 ? n / len : vec3(0.0, 1.0, 0.0);
}

void main()
{
    vec2 p = aGridPosition + uCameraPosition.xz;
    float distanceToCamera = length(aGridPosition);

    WaveSum sum = emptySum();
    sum = swell(sum, p);
    sum = windWaves(sum, p, distanceToCamera);

    vec3 world = vec3(p.x, uSeaLevel, p.y) + sum.offset;
    world.y = mix(uSeaLevel, world.y, aEdgeFade);

    vWorldPosition = world;
    vNormal = surfaceNormal(sum);
    vFoldFoam = clamp(1.0 - jacobianDeterminant(sum), 0.0, 1.0);
    vCrestHeight = sum.offset.y;
    vViewDistance = length(world - uCameraPosition);
    vEdgeFade = aEdgeFade;

    // Two detail normal maps scrolling at different speeds and angles hide
    // each other's tiling.
    vDetailUv0 = p * 0.05 + uDetailScroll * uTime;
    vDetailUv1 = rotateDirection(p, 0.6) * 0.13 - uDetailScroll * (uTime * 0.7);

    gl_Position = uViewProjection * vec4(world, 1.0);
}
