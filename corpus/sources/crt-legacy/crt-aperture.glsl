/*
    CRT aperture grille with bloom and curvature, for RetroArch's GLSL
    shader driver (the older, fixed-function flavour of the convention).

    One file holds both stages: the frontend compiles it with VERTEX
    defined, then with FRAGMENT defined, and defines PARAMETER_UNIFORM when
    it can set the #pragma parameter values as uniforms at run time.
*/

#pragma parameter CURVATURE "Screen curvature" 0.06 0.0 0.25 0.01
#pragma parameter GRILLE_STRENGTH "Aperture grille strength" 0.30 0.0 1.0 0.05
#pragma parameter SCANLINE_HARDNESS "Scanline hardness" 6.0 1.0 16.0 0.5
#pragma parameter BLOOM "Bloom amount" 0.15 0.0 1.0 0.05

#if defined(VERTEX)

uniform vec2 TextureSize;

void main()
{
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
    gl_TexCoord[0] = gl_MultiTexCoord0;
    // texel size in .zw of a second coordinate set, for the blur taps
    gl_TexCoord[1] = vec4(gl_MultiTexCoord0.xy, 1.0 / max(TextureSize, vec2(1.0)));
}

#elif defined(FRAGMENT)

#ifdef GL_ES
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif
#endif

uniform sampler2D Texture;
uniform vec2 TextureSize;
uniform vec2 InputSize;

#ifdef PARAMETER_UNIFORM
uniform float CURVATURE;
uniform float GRILLE_STRENGTH;
uniform float SCANLINE_HARDNESS;
uniform float BLOOM;
#else
#define CURVATURE 0.06
#define GRILLE_STRENGTH 0.30
#define SCANLINE_HARDNESS 6.0
#define BLOOM 0.15
#endif

// Barrel distortion of the screen, in texture coordinates of the input.
vec2 curve(vec2 uv)
{
    vec2 scale = InputSize / max(TextureSize, vec2(1.0));
    vec2 centred = uv / scale * 2.0 - 1.0;
    centred *= 1.0 + CURVATURE * dot(centred, centred);
    return (centred * 0.5 + 0.5) * scale;
}

vec3 bloom(vec2 uv, vec2 texel)
{
    vec3 sum = texture2D(Texture, uv + vec2(texel.x, 0.0)).rgb
             + texture2D(Texture, uv - vec2(texel.x, 0.0)).rgb
             + texture2D(Texture, uv + vec2(0.0, texel.y)).rgb
             + texture2D(Texture, uv - vec2(0.0, texel.y)).rgb;
    return sum * 0.25;
}

void main()
{
    vec2 uv = curve(gl_TexCoord[0].xy);
    vec3 color = texture2D(Texture, uv).rgb;
    color = mix(color, bloom(uv, gl_TexCoord[1].zw), BLOOM);

    // scanlines: a Gaussian across each source line
    float line = fract(uv.y * TextureSize.y) - 0.5;
    color *= exp(-SCANLINE_HARDNESS * line * line);

    // aperture grille: every third output column dims two of the channels
    float column = mod(floor(gl_FragCoord.x), 3.0);
    vec3 grille = vec3(column == 0.0 ? 1.0 : 1.0 - GRILLE_STRENGTH,
                       column == 1.0 ? 1.0 : 1.0 - GRILLE_STRENGTH,
                       column == 2.0 ? 1.0 : 1.0 - GRILLE_STRENGTH);
    gl_FragColor = vec4(clamp(color * grille, 0.0, 1.0), 1.0);
}
#endif
