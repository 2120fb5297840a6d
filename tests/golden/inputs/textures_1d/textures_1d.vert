// textures_1d.vert: the explicit-lod 1D lookups (GLSL 1.10: vertex stage only).
uniform sampler1D ramp;
uniform sampler1DShadow depth;
varying vec4 coord;

void main()
{
    coord = gl_MultiTexCoord0;
    vec4 height = texture1DLod(ramp, coord.x, 0.0) + texture1DProjLod(ramp, coord.xy, 0.0)
                + texture1DProjLod(ramp, coord, 1.0) + shadow1DLod(depth, coord.xyz, 0.0)
                + shadow1DProjLod(depth, coord, 0.0);
    gl_Position = gl_ModelViewProjectionMatrix * (gl_Vertex + vec4(0.0, height.x, 0.0, 0.0));
}
