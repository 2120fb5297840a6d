// Skinned character, vertex stage.
//
// The character path of a forward renderer: up to four bone influences a
// vertex, the bones sent as 3x4 matrices (three vec4 rows each, the
// translation in the fourth column) for linear blend skinning and as unit
// dual quaternions for the volume-preserving path; two blend shapes (facial
// morph targets) applied before skinning; a world-space tangent frame for
// normal and parallax mapping; the shadow-map coordinate of the sun's
// cascade and the view depth for fog.
//
// The skinning path is chosen per draw call: rigid attachments (weapons,
// props) skip the bone palette entirely, cloth and face meshes take linear
// blending, limbs the dual-quaternion path, whose joints do not collapse
// under twist.
#version 330 core

const int MAX_BONES = 40;
const int MAX_INFLUENCES = 4;

const int SKIN_RIGID = 0;
const int SKIN_LINEAR = 1;
const int SKIN_DUAL_QUATERNION = 2;

uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;
uniform mat4 shadowViewProjection;
uniform vec3 cameraPosition;

// Bone palette: rows of the 3x4 skinning matrices, and the dual quaternions
// of the same bones (real part, then dual part).
uniform vec4 boneRows[MAX_BONES * 3];
uniform vec4 boneDualQuaternions[MAX_BONES * 2];
uniform int skinningMode;
uniform int rigidBone;

// Blend shapes.
uniform vec2 morphWeights;

// Texture-coordinate animation (blinking, mouth atlas).
uniform vec4 uvTransform;           // scale in xy, offset in zw

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 tangent;             // w: handedness of the bitangent
layout(location = 3) in vec2 texCoord;
layout(location = 4) in vec4 boneIndices;
layout(location = 5) in vec4 boneWeights;
layout(location = 6) in vec3 morphPosition0;
layout(location = 7) in vec3 morphPosition1;
layout(location = 8) in vec3 morphNormal0;
layout(location = 9) in vec3 morphNormal1;

out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec3 vWorldTangent;
out vec3 vWorldBitangent;
out vec3 vTangentView;          // the view vector in tangent space, for parallax
out vec2 vTexCoord;
out vec4 vShadowCoord;
out float vViewDepth;

// ---------------------------------------------------------------------
// The skinned frame of one vertex
// ---------------------------------------------------------------------

struct Frame
{
    vec3 position;
    vec3 normal;
    vec3 tangent;
};

// ---------------------------------------------------------------------
// Bone palette access
// ---------------------------------------------------------------------

int boneIndex(int influence)
{
    float index = boneIndices.x;
    if (influence == 1)
        index = boneIndices.y;
    else if (influence == 2)
        index = boneIndices.z;
    else if (influence == 3)
        index = boneIndices.w;
    return int(clamp(index, 0.0, float(MAX_BONES - 1)) + 0.5);
}

float boneWeight(int influence)
{
    if (influence == 0)
        return boneWeights.x;
    if (influence == 1)
        return boneWeights.y;
    if (influence == 2)
        return boneWeights.z;
    return boneWeights.w;
}

// The three rows of a bone's matrix, scaled by its weight, summed over
// the influences: a 3x4 matrix whose rows are returned through the out
// parameters.
void blendedRows(out vec4 row0, out vec4 row1, out vec4 row2)
{
    row0 = vec4(0.0);
    row1 = vec4(0.0);
    row2 = vec4(0.0);
    float total = 0.0;
    for (int k = 0; k < MAX_INFLUENCES; ++k) {
        float w = boneWeight(k);
        if (w <= 0.0)
            continue;
        int base = boneIndex(k) * 3;
        row0 += w * boneRows[base];
        row1 += w * boneRows[base + 1];
        row2 += w * boneRows[base + 2];
        total += w;
    }
    // Weights exported in 8 bits rarely sum to one exactly.
    if (total > 0.0) {
        float scale = 1.0 / total;
        row0 *= scale;
        row1 *= scale;
        row2 *= scale;
    } else {
        row0 = vec4(1.0, 0.0, 0.0, 0.0);
        row1 = vec4(0.0, 1.0, 0.0, 0.0);
        row2 = vec4(0.0, 0.0, 1.0, 0.0);
    }
}

vec3 transformPoint(vec4 row0, vec4 row1, vec4 row2, vec3 p)
{
    vec4 h = vec4(p, 1.0);
    return vec3(dot(row0, h), dot(row1, h), dot(row2, h));
}

vec3 transformDirection(vec4 row0, vec4 row1, vec4 row2, vec3 d)
{
    return vec3(dot(row0.xyz, d), dot(row1.xyz, d), dot(row2.xyz, d));
}

Frame linearBlendSkinning(Frame bind)
{
    vec4 row0;
    vec4 row1;
    vec4 row2;
    blendedRows(row0, row1, row2);
    Frame skinned;
    skinned.position = transformPoint(row0, row1, row2, bind.position);
    // The blended matrix is not orthogonal in general; with uniform-scale
    // bones its upper 3x3 still carries normals correctly up to length,
    // which the fragment stage restores.
    skinned.normal = transformDirection(row0, row1, row2, bind.normal);
    skinned.tangent = transformDirection(row0, row1, row2, bind.tangent);
    return skinned;
}

Frame rigidSkinning(Frame bind)
{
    int base = int(clamp(float(rigidBone), 0.0, float(MAX_BONES - 1))) * 3;
    vec4 row0 = boneRows[base];
    vec4 row1 = boneRows[base + 1];
    vec4 row2 = boneRows[base + 2];
    Frame skinned;
    skinned.position = transformPoint(row0, row1, row2, bind.position);
    skinned.normal = transformDirection(row0, row1, row2, bind.normal);
    skinned.tangent = transformDirection(row0, row1, row2, bind.tangent);
    return skinned;
}

// ---------------------------------------------------------------------
// Dual quaternions
// ---------------------------------------------------------------------

// Rotate v by the unit quaternion q (xyz vector part, w scalar part).
vec3 rotateByQuaternion(vec4 q, vec3 v)
{
    vec3 t = 2.0 * cross(q.xyz, v);
    return v + q.w * t + cross(q.xyz, t);
}

// The translation of a unit dual quaternion (real part r, dual part d):
// 2 d r*, written out.
vec3 dualQuaternionTranslation(vec4 r, vec4 d)
{
    return 2.0 * (r.w * d.xyz - d.w * r.xyz + cross(r.xyz, d.xyz));
}

Frame dualQuaternionSkinning(Frame bind)
{
    int first = boneIndex(0) * 2;
    vec4 pivot = boneDualQuaternions[first];
    vec4 real = vec4(0.0);
    vec4 dual = vec4(0.0);
    for (int k = 0; k < MAX_INFLUENCES; ++k) {
        float w = boneWeight(k);
        if (w <= 0.0)
            continue;
        int base = boneIndex(k) * 2;
        vec4 r = boneDualQuaternions[base];
        vec4 d = boneDualQuaternions[base + 1];
        // q and -q are the same rotation: blend in the pivot's hemisphere.
        if (dot(r, pivot) < 0.0)
            w = -w;
        real += w * r;
        dual += w * d;
    }
    float len = length(real);
    if (len < 1e-6) {
        real = vec4(0.0, 0.0, 0.0, 1.0);
        dual = vec4(0.0);
    } else {
        real /= len;
        dual /= len;
    }
    Frame skinned;
    skinned.position = rotateByQuaternion(real, bind.position) + dualQuaternionTranslation(real, dual);
    skinned.normal = rotateByQuaternion(real, bind.normal);
    skinned.tangent = rotateByQuaternion(real, bind.tangent);
    return skinned;
}

// ---------------------------------------------------------------------
// Blend shapes
// ---------------------------------------------------------------------

Frame applyMorphTargets()
{
    Frame bind;
    bind.position = position + morphWeights.x * morphPosition0 + morphWeights.y * morphPosition1;
    bind.normal = normal + morphWeights.x * morphNormal0 + morphWeights.y * morphNormal1;
    bind.tangent = tangent.xyz;
    return bind;
}

Frame skinnedFrame()
{
    Frame bind = applyMorphTargets();
    if (skinningMode == SKIN_LINEAR)
        return linearBlendSkinning(bind);
    if (skinningMode == SKIN_DUAL_QUATERNION)
        return dualQuaternionSkinning(bind);
    return rigidSkinning(bind);
}

// ---------------------------------------------------------------------
// World-space frame
// ---------------------------------------------------------------------

// The model matrix of a character carries no shear or non-uniform scale,
// so its upper 3x3 transforms normals as well as tangents.
mat3 modelRotation()
{
    return mat3(modelMatrix[0].xyz, modelMatrix[1].xyz, modelMatrix[2].xyz);
}

// Gram-Schmidt: the tangent made orthogonal to the normal again after
// skinning and blend shapes, falling back to any perpendicular when the
// two have become parallel.
vec3 orthogonalTangent(vec3 n, vec3 t)
{
    vec3 projected = t - n * dot(n, t);
    if (dot(projected, projected) < 1e-8) {
        vec3 axis = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
        projected = cross(n, axis);
    }
    return normalize(projected);
}

vec2 animatedTexCoord()
{
    return texCoord * uvTransform.xy + uvTransform.zw;
}

void main()
{
    Frame object = skinnedFrame();

    vec4 world = modelMatrix * vec4(object.position, 1.0);
    vec3 worldPosition = world.xyz / world.w;
    mat3 rotation = modelRotation();
    vec3 n = normalize(rotation * object.normal);
    vec3 t = orthogonalTangent(n, rotation * object.tangent);
    vec3 b = cross(n, t) * (tangent.w < 0.0 ? -1.0 : 1.0);

    vWorldPosition = worldPosition;
    vWorldNormal = n;
    vWorldTangent = t;
    vWorldBitangent = b;

    // The view vector in tangent space: the transpose of the orthonormal
    // TBN basis is its inverse.
    vec3 toCamera = cameraPosition - worldPosition;
    vTangentView = vec3(dot(toCamera, t), dot(toCamera, b), dot(toCamera, n));

    vTexCoord = animatedTexCoord();
    vShadowCoord = shadowViewProjection * world;

    vec4 eye = viewMatrix * world;
    vViewDepth = -eye.z / eye.w;
    gl_Position = projectionMatrix * eye;
}
