// Procedural materials, fragment stage.
//
// A small noise library and the solid textures built on it:
//
//   * hashes without sin() (stable across drivers' precision of sin at
//     large arguments);
//   * value noise, gradient (Perlin-style) noise with a quintic fade,
//     simplex noise on the skewed tetrahedral lattice, and cellular
//     (Worley) noise returning the two nearest feature distances;
//   * fractal sums: fbm, turbulence, ridged multifractal, and domain
//     warping of one fbm by another;
//   * materials: marble, wood, brick with mortar, granite, cellular stone
//     tiles, and corroded metal;
//   * a bump from the gradient of each material's height, by central
//     differences in object space, carried into eye space by the normal
//     matrix;
//   * per-fragment Phong lighting with the first three fixed-function
//     light sources, and linear fog.
#version 110

const int NUM_LIGHTS = 3;
const int MAX_OCTAVES = 8;

const int MATERIAL_MARBLE = 0;
const int MATERIAL_WOOD = 1;
const int MATERIAL_BRICK = 2;
const int MATERIAL_GRANITE = 3;
const int MATERIAL_TILES = 4;
const int MATERIAL_RUST = 5;

uniform int materialType;
uniform int octaves;
uniform float lacunarity;
uniform float gain;
uniform float bumpStrength;
uniform float specularStrength;

uniform vec3 marbleVein;
uniform vec3 marbleBase;
uniform vec3 woodLight;
uniform vec3 woodDark;
uniform float ringFrequency;
uniform vec3 brickColor;
uniform vec3 mortarColor;
uniform vec3 brickSize;             // brick length, height and depth, in pattern units
uniform float mortarWidth;
uniform vec3 metalColor;
uniform vec3 rustColor;
uniform float rustCoverage;
uniform int fogEnabled;

varying vec3 objectPosition;
varying vec3 objectNormal;
varying vec3 eyePosition;
varying vec3 eyeNormal;
varying float distanceToEye;

// =====================================================================
// Hashes
// =====================================================================

// Fold the lattice coordinate into [0, 1), mix its components with a dot
// product against a shifted copy, and keep the fraction of a product: only
// multiplications, fract and dot, so every driver gives the same bits.
float hash13(vec3 p)
{
    p = fract(p * vec3(0.1137, 0.1279, 0.0931));
    p += dot(p, p.yzx + 19.19);
    return fract((p.x + p.z) * p.y);
}

vec3 hash33(vec3 p)
{
    p = fract(p * vec3(0.1137, 0.1279, 0.0931));
    p += dot(p, p.zxy + 23.71);
    return fract(vec3(p.x * p.y, p.y * p.z, p.z * p.x) + (p.zxy + p.yzx) * p.xyz);
}

// A pseudo-random unit-ish gradient for a lattice point, in [-1, 1]^3.
vec3 latticeGradient(vec3 cell)
{
    return hash33(cell) * 2.0 - 1.0;
}

// =====================================================================
// Interpolants
// =====================================================================

vec3 smoothFade(vec3 t)
{
    return t * t * (3.0 - 2.0 * t);
}

// 6t^5 - 15t^4 + 10t^3: its second derivative vanishes at the lattice,
// so the noise's normals do not crease there.
vec3 quinticFade(vec3 t)
{
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

float trilinear(float c000, float c100, float c010, float c110,
                float c001, float c101, float c011, float c111, vec3 u)
{
    float x00 = mix(c000, c100, u.x);
    float x10 = mix(c010, c110, u.x);
    float x01 = mix(c001, c101, u.x);
    float x11 = mix(c011, c111, u.x);
    return mix(mix(x00, x10, u.y), mix(x01, x11, u.y), u.z);
}

// =====================================================================
// Value noise, in [0, 1]
// =====================================================================

float valueNoise(vec3 p)
{
    vec3 cell = floor(p);
    vec3 u = smoothFade(fract(p));
    return trilinear(hash13(cell),
                     hash13(cell + vec3(1.0, 0.0, 0.0)),
                     hash13(cell + vec3(0.0, 1.0, 0.0)),
                     hash13(cell + vec3(1.0, 1.0, 0.0)),
                     hash13(cell + vec3(0.0, 0.0, 1.0)),
                     hash13(cell + vec3(1.0, 0.0, 1.0)),
                     hash13(cell + vec3(0.0, 1.0, 1.0)),
                     hash13(cell + vec3(1.0, 1.0, 1.0)), u);
}

// =====================================================================
// Gradient noise, about [-1, 1]
// =====================================================================

float gradientAt(vec3 cell, vec3 corner, vec3 f)
{
    return dot(latticeGradient(cell + corner), f - corner);
}

float gradientNoise(vec3 p)
{
    vec3 cell = floor(p);
    vec3 f = fract(p);
    vec3 u = quinticFade(f);
    float n = trilinear(gradientAt(cell, vec3(0.0, 0.0, 0.0), f),
                        gradientAt(cell, vec3(1.0, 0.0, 0.0), f),
                        gradientAt(cell, vec3(0.0, 1.0, 0.0), f),
                        gradientAt(cell, vec3(1.0, 1.0, 0.0), f),
                        gradientAt(cell, vec3(0.0, 0.0, 1.0), f),
                        gradientAt(cell, vec3(1.0, 0.0, 1.0), f),
                        gradientAt(cell, vec3(0.0, 1.0, 1.0), f),
                        gradientAt(cell, vec3(1.0, 1.0, 1.0), f), u);
    return n * 1.15;
}

// =====================================================================
// Simplex noise, about [-1, 1]
// =====================================================================

// The contribution of one simplex corner: a radial kernel (0.6 - r^2)^4
// times the corner's gradient ramp.
float simplexCorner(vec3 cell, vec3 offset)
{
    float t = 0.6 - dot(offset, offset);
    if (t <= 0.0)
        return 0.0;
    t *= t;
    return t * t * dot(latticeGradient(cell), offset);
}

float simplexNoise(vec3 p)
{
    // Skew into the lattice of cubes that each hold six tetrahedra, and
    // back: F3 = 1/3, G3 = 1/6.
    const float F3 = 1.0 / 3.0;
    const float G3 = 1.0 / 6.0;
    vec3 cell = floor(p + dot(p, vec3(F3)));
    vec3 x0 = p - cell + dot(cell, vec3(G3));

    // Which of the six tetrahedra: rank the coordinates.
    vec3 e = step(x0.yzx, x0.xyz);
    vec3 i1 = e * (1.0 - e.zxy);
    vec3 i2 = 1.0 - e.zxy * (1.0 - e);

    vec3 x1 = x0 - i1 + G3;
    vec3 x2 = x0 - i2 + 2.0 * G3;
    vec3 x3 = x0 - 1.0 + 3.0 * G3;

    float n = simplexCorner(cell, x0)
            + simplexCorner(cell + i1, x1)
            + simplexCorner(cell + i2, x2)
            + simplexCorner(cell + 1.0, x3);
    return 32.0 * n;
}

// =====================================================================
// Cellular noise: distances to the nearest and second-nearest feature
// point, one jittered point per cell, over the 27 cells around p
// =====================================================================

vec2 cellularNoise(vec3 p, float jitter, out vec3 nearestCell)
{
    vec3 cell = floor(p);
    vec3 f = fract(p);
    float f1 = 8.0;
    float f2 = 8.0;
    nearestCell = cell;
    for (int z = -1; z <= 1; ++z) {
        for (int y = -1; y <= 1; ++y) {
            for (int x = -1; x <= 1; ++x) {
                vec3 neighbour = vec3(float(x), float(y), float(z));
                vec3 feature = neighbour + hash33(cell + neighbour) * jitter;
                vec3 d = feature - f;
                float distanceSquared = dot(d, d);
                if (distanceSquared < f1) {
                    f2 = f1;
                    f1 = distanceSquared;
                    nearestCell = cell + neighbour;
                } else if (distanceSquared < f2) {
                    f2 = distanceSquared;
                }
            }
        }
    }
    return sqrt(vec2(f1, f2));
}

// =====================================================================
// Fractal sums
// =====================================================================

// Rotating each octave (1.1 radians about the axis (1, 2, 2) / 3) breaks
// up the alignment of the lattices, which would otherwise stack their
// artefacts along the same planes.
vec3 octaveRotation(vec3 p)
{
    return mat3(0.5143, 0.7156, -0.4727,
               -0.4727, 0.6964, 0.5399,
                0.7156, -0.0542, 0.6964) * p;
}

float fbm(vec3 p)
{
    float sum = 0.0;
    float amplitude = 0.5;
    float norm = 0.0;
    for (int i = 0; i < MAX_OCTAVES; ++i) {
        if (i >= octaves)
            break;
        sum += amplitude * gradientNoise(p);
        norm += amplitude;
        p = octaveRotation(p) * lacunarity;
        amplitude *= gain;
    }
    return norm > 0.0 ? sum / norm : 0.0;
}

// The sum of |noise|: creases at the zero crossings, the look of fire and
// of marble's veins.
float turbulence(vec3 p)
{
    float sum = 0.0;
    float amplitude = 0.5;
    for (int i = 0; i < MAX_OCTAVES; ++i) {
        if (i >= octaves)
            break;
        sum += amplitude * abs(simplexNoise(p));
        p = octaveRotation(p) * lacunarity;
        amplitude *= gain;
    }
    return sum;
}

// Ridged multifractal: sharp ridges, each octave weighted by the previous
// one so detail gathers on the ridges.
float ridgedMultifractal(vec3 p, float offset)
{
    float sum = 0.0;
    float amplitude = 0.5;
    float weight = 1.0;
    for (int i = 0; i < MAX_OCTAVES; ++i) {
        if (i >= octaves)
            break;
        float ridge = offset - abs(gradientNoise(p));
        ridge *= ridge;
        ridge *= weight;
        weight = clamp(ridge * 2.0, 0.0, 1.0);
        sum += ridge * amplitude;
        p = octaveRotation(p) * lacunarity;
        amplitude *= gain;
    }
    return sum;
}

// fbm of a position displaced by two other fbms.
float warpedFbm(vec3 p, float amount)
{
    vec3 q = vec3(fbm(p), fbm(p + vec3(5.2, 1.3, 2.8)), fbm(p + vec3(1.7, 9.2, 4.1)));
    return fbm(p + amount * q);
}

// =====================================================================
// Materials: each returns a colour and a height for the bump
// =====================================================================

struct Sample
{
    vec3 color;
    float height;
    float specular;
    float shininess;
};

Sample marble(vec3 p)
{
    float t = p.x * 2.0 + turbulence(p * 1.5) * 5.0;
    float vein = 0.5 + 0.5 * sin(t);
    vein = pow(vein, 0.3);
    Sample s;
    s.color = mix(marbleVein, marbleBase, vein);
    s.height = vein * 0.2;
    s.specular = 0.8;
    s.shininess = 80.0;
    return s;
}

Sample wood(vec3 p)
{
    // Rings around the y axis, their radius wobbled by low-frequency noise
    // and the grain stretched along the trunk.
    vec3 q = p + 0.15 * vec3(gradientNoise(p * 0.8), 0.0, gradientNoise(p * 0.8 + 7.1));
    float radius = length(q.xz) * ringFrequency;
    float ring = fract(radius + 0.3 * valueNoise(vec3(q.x, q.y * 0.1, q.z) * 4.0));
    ring = smoothstep(0.0, 0.8, ring) - smoothstep(0.8, 1.0, ring);
    float grain = valueNoise(vec3(p.x * 40.0, p.y * 2.0, p.z * 40.0));
    Sample s;
    s.color = mix(woodDark, woodLight, ring) * (0.85 + 0.15 * grain);
    s.height = ring * 0.05 + grain * 0.02;
    s.specular = 0.3;
    s.shininess = 20.0;
    return s;
}

// Running bond: every other row shifted by half a brick; mortar where the
// position within the brick is close to an edge.
Sample brick(vec3 p)
{
    vec3 size = brickSize;
    vec3 q = p / size;
    if (fract(q.y * 0.5) > 0.5)
        q.x += 0.5;
    if (fract(q.y * 0.5 + 0.25) > 0.5)
        q.z += 0.5;
    vec3 index = floor(q);
    vec3 local = fract(q);
    vec3 mortar = vec3(mortarWidth) / size;
    vec3 inBrick = step(mortar, local) * step(local, 1.0 - mortar);
    float isBrick = inBrick.x * inBrick.y * inBrick.z;

    float variation = hash13(index);
    float dirt = fbm(p * 3.0) * 0.5 + 0.5;
    vec3 body = brickColor * (0.75 + 0.4 * variation) * (0.8 + 0.3 * dirt);
    vec3 edge = min(local, 1.0 - local) / max(mortar, vec3(1e-4));
    float bevel = clamp(min(edge.x, edge.y) * 0.5, 0.0, 1.0);

    Sample s;
    s.color = mix(mortarColor * (0.8 + 0.2 * dirt), body, isBrick);
    s.height = isBrick * (0.6 + 0.4 * bevel) + 0.05 * dirt;
    s.specular = mix(0.05, 0.2, isBrick);
    s.shininess = 10.0;
    return s;
}

Sample granite(vec3 p)
{
    float speckle = valueNoise(p * 60.0);
    vec3 grainCell;
    float grains = cellularNoise(p * 25.0, 1.0, grainCell).x;
    float base = fbm(p * 4.0) * 0.5 + 0.5;
    vec3 color = vec3(0.55, 0.5, 0.5) * (0.6 + 0.5 * base);
    color = mix(color, vec3(0.1), smoothstep(0.75, 0.9, speckle));
    color = mix(color, vec3(0.9, 0.85, 0.85), smoothstep(0.15, 0.05, grains));
    Sample s;
    s.color = color;
    s.height = speckle * 0.02;
    s.specular = 0.6;
    s.shininess = 60.0;
    return s;
}

// Irregular stone tiles: cellular cells with grout along the F2 - F1
// border, each tile a colour of its own.
Sample tiles(vec3 p)
{
    vec3 cell;
    vec2 f = cellularNoise(p * 3.0, 0.9, cell);
    float border = f.y - f.x;
    float grout = 1.0 - smoothstep(0.05, 0.12, border);
    float tone = hash13(cell);
    vec3 stone = mix(vec3(0.45, 0.4, 0.35), vec3(0.7, 0.65, 0.55), tone);
    stone *= 0.85 + 0.3 * warpedFbm(p * 2.0, 1.5);
    Sample s;
    s.color = mix(stone, mortarColor, grout);
    s.height = (1.0 - grout) * (0.5 + 0.1 * tone);
    s.specular = (1.0 - grout) * 0.4;
    s.shininess = 30.0;
    return s;
}

// Corroded metal: rust grows in patches from a ridged pattern, where it
// is rough and dull; the bare metal is brushed along x.
Sample rust(vec3 p)
{
    float patches = ridgedMultifractal(p * 2.0, 1.0);
    float coverage = smoothstep(1.0 - rustCoverage, 1.0 - rustCoverage + 0.15, patches);
    float pits = valueNoise(p * 30.0);
    float brushed = valueNoise(vec3(p.x * 2.0, p.y * 80.0, p.z * 80.0));
    vec3 metal = metalColor * (0.9 + 0.1 * brushed);
    vec3 corroded = rustColor * (0.6 + 0.6 * pits);
    Sample s;
    s.color = mix(metal, corroded, coverage);
    s.height = coverage * (0.3 + 0.2 * pits);
    s.specular = mix(1.0, 0.05, coverage);
    s.shininess = mix(120.0, 5.0, coverage);
    return s;
}

Sample evaluateMaterial(vec3 p)
{
    if (materialType == MATERIAL_WOOD)
        return wood(p);
    if (materialType == MATERIAL_BRICK)
        return brick(p);
    if (materialType == MATERIAL_GRANITE)
        return granite(p);
    if (materialType == MATERIAL_TILES)
        return tiles(p);
    if (materialType == MATERIAL_RUST)
        return rust(p);
    return marble(p);
}

float materialHeight(vec3 p)
{
    return evaluateMaterial(p).height;
}

// =====================================================================
// Bump mapping from the height's gradient
// =====================================================================

// The gradient by central differences; the step follows the pattern's
// screen-space footprint so the bump does not alias far away.
vec3 heightGradient(vec3 p, float h)
{
    vec3 dx = vec3(h, 0.0, 0.0);
    vec3 dy = vec3(0.0, h, 0.0);
    vec3 dz = vec3(0.0, 0.0, h);
    return vec3(materialHeight(p + dx) - materialHeight(p - dx),
                materialHeight(p + dy) - materialHeight(p - dy),
                materialHeight(p + dz) - materialHeight(p - dz)) / (2.0 * h);
}

// Remove the gradient's component along the normal, tilt the normal away
// from the rest: Blinn's bump in object space, then into eye space.
vec3 bumpedEyeNormal(vec3 p)
{
    vec3 fallback = normalize(eyeNormal);
    if (bumpStrength <= 0.0)
        return fallback;
    vec3 n = normalize(objectNormal);
    float footprint = max(length(fwidth(p)), 1e-3);
    vec3 g = heightGradient(p, footprint);
    vec3 surfaceGradient = g - dot(g, n) * n;
    vec3 perturbed = n - bumpStrength * surfaceGradient;
    vec3 eye = gl_NormalMatrix * perturbed;
    float len = length(eye);
    return len > 1e-5 ? eye / len : fallback;
}

// =====================================================================
// Lighting and fog
// =====================================================================

vec3 phongLight(int i, vec3 n, vec3 v, Sample s)
{
    vec4 lightPosition = gl_LightSource[i].position;
    vec3 toLight;
    float attenuation = 1.0;
    if (lightPosition.w == 0.0) {
        toLight = normalize(lightPosition.xyz);
    } else {
        vec3 d = lightPosition.xyz / lightPosition.w - eyePosition;
        float len = length(d);
        toLight = d / max(len, 1e-4);
        attenuation = 1.0 / (gl_LightSource[i].constantAttenuation
                             + gl_LightSource[i].linearAttenuation * len
                             + gl_LightSource[i].quadraticAttenuation * len * len);
    }
    float nDotL = max(dot(n, toLight), 0.0);
    vec3 r = reflect(-toLight, n);
    float rDotV = max(dot(r, v), 0.0);
    float specular = nDotL > 0.0 ? pow(rDotV, s.shininess) * s.specular * specularStrength : 0.0;
    vec3 ambient = gl_LightSource[i].ambient.rgb * s.color;
    vec3 diffuse = gl_LightSource[i].diffuse.rgb * s.color * nDotL;
    vec3 highlight = gl_LightSource[i].specular.rgb * specular;
    return ambient + attenuation * (diffuse + highlight);
}

vec3 applyFog(vec3 color)
{
    if (fogEnabled == 0)
        return color;
    float f = clamp((gl_Fog.end - distanceToEye) * gl_Fog.scale, 0.0, 1.0);
    return mix(gl_Fog.color.rgb, color, f);
}

void main()
{
    Sample s = evaluateMaterial(objectPosition);
    vec3 n = bumpedEyeNormal(objectPosition);
    vec3 v = normalize(-eyePosition);

    vec3 color = gl_LightModel.ambient.rgb * s.color;
    for (int i = 0; i < NUM_LIGHTS; ++i)
        color += phongLight(i, n, v, s);
    color *= gl_Color.rgb;

    gl_FragColor = vec4(applyFog(color), gl_Color.a);
}
