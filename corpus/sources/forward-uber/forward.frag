// Forward-lit surface, fragment stage (GLSL 1.20, fixed-function state).
// See forward.vert for the feature macros; both stages get the same set.
#version 120

#ifndef NUM_LIGHTS
#define NUM_LIGHTS 2
#endif

varying vec3 v_eyePosition;
varying vec3 v_eyeNormal;
varying float v_attenuation[NUM_LIGHTS];

#ifdef USE_VERTEX_COLOR
varying vec4 v_tint;
#endif

#ifdef USE_DIFFUSE_MAP
uniform sampler2D diffuseMap;
#endif

#ifdef USE_RIM
varying vec3 v_toEye;
uniform vec3 rimColor;
uniform float rimPower;      // larger: a thinner rim
#endif

// Tone of the unlit side: a little of the material's diffuse colour, so
// that objects never go fully black when a light is behind them.
const float WRAP = 0.1;

struct Surface {
    vec3 normal;
    vec3 toEye;
    vec4 albedo;
};

struct Lighting {
    vec3 diffuse;
    vec3 specular;
};

Surface surface()
{
    Surface s;
    s.normal = normalize(v_eyeNormal);
    s.toEye = normalize(-v_eyePosition);
    if (!gl_FrontFacing) {
        s.normal = -s.normal;   // two-sided lighting for open meshes
    }
    s.albedo = gl_FrontMaterial.diffuse;
#ifdef USE_DIFFUSE_MAP
    s.albedo *= texture2D(diffuseMap, gl_TexCoord[0].st);
#endif
#ifdef USE_VERTEX_COLOR
    s.albedo *= v_tint;
#endif
    return s;
}

vec3 directionTo(int light)
{
    vec4 position = gl_LightSource[light].position;
    if (position.w == 0.0) {
        return normalize(position.xyz);
    }
    return normalize(position.xyz / position.w - v_eyePosition);
}

// The spot factor of GL 2.1 section 2.14.1: 1 outside a spot light, else
// the spot exponent applied to the cosine, 0 outside the cone.
float spotFactor(int light, vec3 toLight)
{
    if (gl_LightSource[light].spotCutoff >= 180.0) {
        return 1.0;
    }
    float cosine = dot(-toLight, normalize(gl_LightSource[light].spotDirection));
    if (cosine < gl_LightSource[light].spotCosCutoff) {
        return 0.0;
    }
    return pow(max(cosine, 0.0), gl_LightSource[light].spotExponent);
}

void accumulate(int light, Surface s, inout Lighting sum)
{
    vec3 l = directionTo(light);
    float lambert = max(0.0, dot(s.normal, l));
    float wrapped = max(0.0, (dot(s.normal, l) + WRAP) / (1.0 + WRAP));
    float factor = v_attenuation[light] * spotFactor(light, l);
    sum.diffuse += factor * gl_LightSource[light].diffuse.rgb * mix(lambert, wrapped, 0.5);
#ifdef USE_SPECULAR
    if (lambert > 0.0) {
        vec3 h = normalize(l + s.toEye);
        float highlight = pow(max(0.0, dot(s.normal, h)), max(gl_FrontMaterial.shininess, 1.0));
        sum.specular += factor * gl_LightSource[light].specular.rgb * highlight;
    }
#endif
}

vec3 ambient(Surface s)
{
    vec3 a = gl_LightModel.ambient.rgb * gl_FrontMaterial.ambient.rgb;
    for (int i = 0; i < NUM_LIGHTS; ++i) {
        a += gl_LightSource[i].ambient.rgb * gl_FrontMaterial.ambient.rgb;
    }
    return a * s.albedo.rgb;
}

#ifdef USE_RIM
vec3 rim(Surface s)
{
    float edge = 1.0 - max(0.0, dot(s.normal, normalize(v_toEye)));
    return rimColor * pow(edge, max(rimPower, 0.5));
}
#endif

#ifdef USE_FOG
vec3 fog(vec3 color)
{
    float f = (gl_Fog.end - gl_FogFragCoord) * gl_Fog.scale;
    return mix(gl_Fog.color.rgb, color, clamp(f, 0.0, 1.0));
}
#endif

void main()
{
    Surface s = surface();
    Lighting sum = Lighting(vec3(0.0), vec3(0.0));
    for (int i = 0; i < NUM_LIGHTS; ++i) {
        accumulate(i, s, sum);
    }

    vec3 color = gl_FrontMaterial.emission.rgb + ambient(s) + sum.diffuse * s.albedo.rgb;
#ifdef USE_SPECULAR
    color += sum.specular * gl_FrontMaterial.specular.rgb;
#endif
#ifdef USE_RIM
    color += rim(s);
#endif
#ifdef USE_FOG
    color = fog(color);
#endif
    gl_FragColor = vec4(clamp(color, 0.0, 1.0), s.albedo.a);
}
