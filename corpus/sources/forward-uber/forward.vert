// Forward-lit surface, vertex stage (GLSL 1.20, fixed-function state).
//
// The material system compiles one program per feature set, switching
// these macros on with #define lines it prepends:
//
//   USE_DIFFUSE_MAP   modulate the albedo with texture unit 0
//   USE_SPECULAR      Blinn-Phong highlights from the material's shininess
//   USE_FOG           linear fog from gl_Fog (the fog coordinate is set here)
//   USE_RIM           a view-dependent rim term for silhouettes
//   USE_VERTEX_COLOR  per-vertex tint from glColorPointer
//
// NUM_LIGHTS (default 2) is the number of fixed-function lights the
// renderer enables; it must match between the two stages.
#version 120

#ifndef NUM_LIGHTS
#define NUM_LIGHTS 2
#endif

// Eye-space position and normal for per-fragment lighting.
varying vec3 v_eyePosition;
varying vec3 v_eyeNormal;

#ifdef USE_VERTEX_COLOR
varying vec4 v_tint;
#endif

#ifdef USE_RIM
// The rim term needs the view direction at the vertex, interpolated.
varying vec3 v_toEye;
#endif

// Per-light attenuation is cheap enough to evaluate per vertex: the
// distance term varies slowly over a triangle for the scene scales we use.
varying float v_attenuation[NUM_LIGHTS];

float attenuation(int light, vec3 eyePosition)
{
    vec4 position = gl_LightSource[light].position;
    if (position.w == 0.0) {
        return 1.0;   // directional: no falloff
    }
    float d = length(position.xyz / position.w - eyePosition);
    return 1.0 / (gl_LightSource[light].constantAttenuation
                  + gl_LightSource[light].linearAttenuation * d
                  + gl_LightSource[light].quadraticAttenuation * d * d);
}

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    v_eyePosition = eye.xyz / eye.w;
    v_eyeNormal = gl_NormalMatrix * gl_Normal;

    for (int i = 0; i < NUM_LIGHTS; ++i) {
        v_attenuation[i] = attenuation(i, v_eyePosition);
    }

#ifdef USE_DIFFUSE_MAP
    gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
#endif

#ifdef USE_VERTEX_COLOR
    v_tint = gl_Color;
#endif

#ifdef USE_RIM
    v_toEye = -v_eyePosition;
#endif

#ifdef USE_FOG
    // GL_FOG_COORDINATE_SOURCE is GL_FRAGMENT_DEPTH: the eye distance.
    gl_FogFragCoord = length(v_eyePosition);
#endif

    gl_Position = gl_ProjectionMatrix * eye;
}
